// `fcdeform deform` as a library call: read and check everything, then write every frame.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "anim/animation.h"
#include "core/diagnostics.h"
#include "deform/normals.h"
#include "io/format.h"

namespace fcd {

struct DeformOptions {
  std::string animation_path;
  std::string mesh_path;
  std::string out_dir;
  std::optional<FrameRange> frames;  // overrides the description's range
  NormalsMode normals = NormalsMode::Analytic;
  WriteOptions write;
  std::string name_pattern;  // empty: defaultNamePattern()
  std::string format;        // writer; empty: the name pattern's extension, else "obj"
  std::string input_format;  // reader; empty: the mesh's extension
  bool overwrite = false;    // replace existing outputs instead of refusing
};

struct FrameWritten {
  int frame = 0;
  std::string path;
  std::size_t bytes = 0;
  double seconds = 0;
};

struct DeformResult {
  std::vector<std::string> files;
  std::size_t vertices = 0, faces = 0, frames = 0;
};

using FrameCallback = std::function<void(const FrameWritten&)>;

// Throws fcd::Error. Everything is checked before the first frame is written; a failure
// leaves no partial file behind.
DeformResult runDeform(const DeformOptions& options, const FormatRegistry& registry,
                       Diagnostics& diag, const FrameCallback& on_frame = {});

}  // namespace fcd
