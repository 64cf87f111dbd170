// `fcdeform compare A B`: golden-file comparison of two meshes, two folders of frames, two
// manifests or two point caches. Deviation is the Euclidean distance between corresponding
// vertices (same index); topology (counts, face corners) is compared separately.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "io/format.h"

namespace fcd {

struct CompareOptions {
  double tolerance = 0.0;
  bool relative = false;     // tolerance as a fraction of A's bounding-box diagonal, per frame
  std::string input_format;  // for meshes whose extension does not say
};

struct FrameComparison {
  std::string label;  // file name, or "frame N" of a point cache
  std::size_t vertices = 0;
  double max_deviation = 0;  // over all vertices
  std::size_t worst_vertex = 0;
  double tolerance = 0;  // absolute, after --relative
  std::size_t over = 0;  // vertices over the tolerance
  std::size_t first_over = 0;
  std::vector<std::string>
      topology;  // differences of counts and corners; positions not compared then
};

struct CompareReport {
  std::string kind;  // "mesh", "folder", "manifest", "point cache"
  std::vector<FrameComparison> frames;
  std::vector<std::string> missing;  // frames present on one side only
  bool within() const;
  // The first frame with a vertex over the tolerance, if any.
  const FrameComparison* firstOver() const;
};

// Throws fcd::Error: Usage when A and B are not of one kind, InputMissing / DataInvalid for
// unreadable inputs.
CompareReport compareInputs(const std::string& a, const std::string& b,
                            const CompareOptions& options, const FormatRegistry& registry,
                            Diagnostics& diag);

}  // namespace fcd
