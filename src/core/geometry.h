// Axis-aligned boxes: a mesh's bounds, and the description's domain.
#pragma once

#include <span>

#include "core/vec.h"

namespace fcd {

struct Box {
  Vec3 min, max;
};

// The axis-aligned bounding box of |points| (all zero when empty).
Box boundingBox(std::span<const Vec3> points);

}  // namespace fcd
