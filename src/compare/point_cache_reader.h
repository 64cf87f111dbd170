// Readers for the point caches fcdeform writes (PC2, MDD), for `compare`.
#pragma once

#include <string>
#include <vector>

#include "core/vec.h"

namespace fcd {

struct PointCache {
  std::size_t points = 0;
  std::vector<double> times;  // per frame: PC2 start + i / rate, MDD seconds
  std::vector<std::vector<Vec3>> frames;
};

// Throws fcd::Error (DataInvalid) when the header and the size disagree.
PointCache readPc2(const std::string& bytes, const std::string& label);
PointCache readMdd(const std::string& bytes, const std::string& label);

}  // namespace fcd
