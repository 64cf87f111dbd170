// Checks on where a run writes, made before the first frame (docs/robustness.md):
// the output folder must be a usable folder, and every output must land directly in it,
// never on an input, never through a symlink, never over something that is not a file.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "anim/animation.h"
#include "core/vec.h"

namespace fcd {

// Throws fcd::Error (CannotCreate) when |dir| is missing, not a folder (after following a
// symlink: a symlinked output folder is the user's choice), not writable, or on a read-only
// file system.
void checkOutputFolder(const std::string& dir);

// Throws fcd::Error for the first output in |paths| that would leave |out_dir| once resolved
// (CannotCreate), repeat another output's name (Usage), be one of |inputs| (CannotCreate), or
// replace something that is not a regular file or a symlink (CannotCreate); without
// |overwrite|, also for one that exists. An existing symlink is replaced, never written
// through (see writeFileAtomic).
void checkOutputPaths(const std::vector<std::string>& paths, const std::string& out_dir,
                      const std::vector<std::string>& inputs, bool overwrite);

// Throws fcd::Error (DataInvalid) when |range| is empty or has more than kMaxFramesPerRun
// frames: counted before anything is written.
void checkFrameCount(const FrameRange& range);

// Throws fcd::Error (DataInvalid) naming |frame| and the vertex when a deformed position or
// normal is not finite. The limits on descriptions and meshes are meant to make this
// unreachable; it stops a frame from being written should they miss a case.
void checkFrameFinite(int frame, std::span<const Vec3> positions, std::span<const Vec3> normals);

// Removes |files| (the outputs a failed run had written), ignoring errors.
void removeOutputs(const std::vector<std::string>& files);

}  // namespace fcd
