// Where a deformer's axes are (description version 2). A world point p has local coordinates
// q = Rᵀ (p − origin); everything a deformer does happens in local coordinates, and its result
// is mapped back, p' = origin + R q'. The columns of R are the local axes.
#pragma once

#include <array>

#include "core/vec.h"

namespace fcd {

struct Space {
  Vec3 origin{0, 0, 0};
  Mat3 rotation = Mat3::identity();
  bool identity = true;  // origin 0 and R = I exactly: nothing is mapped at all

  Vec3 toLocal(Vec3 p) const {
    const Vec3 d = p - origin;
    const auto& m = rotation.m;
    return {m[0][0] * d.x + m[1][0] * d.y + m[2][0] * d.z,
            m[0][1] * d.x + m[1][1] * d.y + m[2][1] * d.z,
            m[0][2] * d.x + m[1][2] * d.y + m[2][2] * d.z};
  }
  Vec3 toWorld(Vec3 q) const { return origin + rotation * q; }
};

// The space at |origin| turned by |angles| about x, y and z, applied in |order| (first axis
// first, as rotation_order: {0, 1, 2} gives R = Rz Ry Rx), in degrees unless |radians|.
// Multiples of 90 degrees give exact matrices, so "up" shorthands map axes onto axes exactly.
Space makeSpace(Vec3 origin, Vec3 angles, const std::array<int, 3>& order, bool radians);

}  // namespace fcd
