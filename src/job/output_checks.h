// Checks on what a run writes, made before the first frame (docs/robustness.md): every output
// is a plain name in the output folder (fsys/dir.h), never an input, never over something that
// is not a file; the frame range is bounded; every frame is finite.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "anim/animation.h"
#include "core/vec.h"

namespace fcd {

class Dir;

// Throws fcd::Error for the first name in |names| that repeats another (Usage), is one of
// |inputs| (CannotCreate: a symlink or hard link to an input in the folder), or is taken by
// something other than a regular file or a symlink (CannotCreate). Whether an existing file
// may be replaced is the output target's decision.
void checkOutputNames(const Dir& dir, const std::vector<std::string>& names,
                      const std::vector<std::string>& inputs);

// Throws fcd::Error (DataInvalid) when |range| is empty or has more than kMaxFramesPerRun
// frames: counted before anything is written.
void checkFrameCount(const FrameRange& range);

// Throws fcd::Error (DataInvalid) naming |frame| and the vertex when a deformed position or
// normal is not finite. The limits on descriptions and meshes are meant to make this
// unreachable; it stops a frame from being written should they miss a case. |positions| may be
// a run of the frame's, from vertex |first_vertex| on (the message numbers vertices from 1).
void checkFrameFinite(double frame, std::span<const Vec3> positions, std::span<const Vec3> normals,
                      std::size_t first_vertex = 0);

}  // namespace fcd
