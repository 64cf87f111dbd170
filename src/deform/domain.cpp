#include "deform/domain.h"

#include <algorithm>
#include <numbers>

namespace fcd {

DomainMap makeDomainMap(const Animation& anim, const Box& rest_box, Diagnostics& diag) {
  DomainMap m;
  const Box box = anim.domain ? *anim.domain : rest_box;
  m.origin = box.min;
  m.extent = box.max - box.min;
  for (int a = 0; a < 3; ++a) {
    if (m.extent[a] > 0) {
      m.inv_extent[a] = 1.0 / m.extent[a];
    } else {
      m.inv_extent[a] = 0.0;
      diag.warn(std::string("the domain has zero extent along ") + "xyz"[a] + ": coordinate " +
                "uvw"[a] + " is 0 for every vertex");
    }
    m.pivot[a] = m.origin[a] + anim.pivot[a] * m.extent[a];
  }
  m.angle_scale = anim.radians ? 1.0 : std::numbers::pi / 180.0;
  m.rotation_order = anim.rotation_order;
  return m;
}

}  // namespace fcd
