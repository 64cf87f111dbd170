// The normalised domain: a rest vertex p maps to q = (p - min) / (max - min) per axis
// (Jin, Bao & Peng 1996, §2). An axis of zero extent maps to 0 and has no derivative.
#pragma once

#include "anim/animation.h"
#include "core/diagnostics.h"
#include "core/geometry.h"
#include "core/vec.h"

namespace fcd {

struct DomainMap {
  Vec3 origin;               // domain min
  Vec3 extent;               // max - min
  Vec3 inv_extent;           // 1 / extent, 0 on a flat axis
  Vec3 pivot;                // world position of the pivot
  double angle_scale = 1.0;  // description angle unit to radians
  std::array<int, 3> rotation_order{0, 1, 2};

  Vec3 normalise(Vec3 p) const {
    return {(p.x - origin.x) * inv_extent.x, (p.y - origin.y) * inv_extent.y,
            (p.z - origin.z) * inv_extent.z};
  }
};

// The map of |spec| on |box| (its explicit domain, or the box of its rest or input positions in
// its local coordinates). Warns through |diag|, when given, about each axis of zero extent.
DomainMap makeDomainMap(const DeformerSpec& spec, const Box& box, Diagnostics* diag);

}  // namespace fcd
