#include "core/geometry.h"

#include <algorithm>

namespace fcd {

Box boundingBox(std::span<const Vec3> points) {
  if (points.empty()) return {};
  Box b{points[0], points[0]};
  for (const Vec3& p : points) {
    for (int a = 0; a < 3; ++a) {
      b.min[a] = std::min(b.min[a], p[a]);
      b.max[a] = std::max(b.max[a], p[a]);
    }
  }
  return b;
}

}  // namespace fcd
