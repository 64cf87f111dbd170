#include "deform/domain.h"

#include <algorithm>
#include <numbers>

namespace fcd {

DomainMap makeDomainMap(const DeformerSpec& spec, const Box& box, Diagnostics* diag) {
  DomainMap m;
  m.origin = box.min;
  m.extent = box.max - box.min;
  for (int a = 0; a < 3; ++a) {
    if (m.extent[a] > 0) {
      m.inv_extent[a] = 1.0 / m.extent[a];
    } else {
      m.inv_extent[a] = 0.0;
      if (diag)
        diag->warn(std::string("the domain has zero extent along ") + "xyz"[a] + ": coordinate " +
                   "uvw"[a] + " is 0 for every vertex");
    }
    m.pivot[a] = m.origin[a] + spec.pivot[a] * m.extent[a];
  }
  m.angle_scale = spec.radians ? 1.0 : std::numbers::pi / 180.0;
  m.rotation_order = spec.rotation_order;
  return m;
}

}  // namespace fcd
