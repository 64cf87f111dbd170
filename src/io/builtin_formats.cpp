// The one list of formats. Adding a format is one new file and one line here.
#include "io/draco_format.h"
#include "io/format.h"
#include "io/glb_writer.h"
#include "io/obj_format.h"
#include "io/off_format.h"
#include "io/ply_format.h"
#include "io/point_cache_format.h"
#include "io/stl_format.h"

namespace fcd {

FormatRegistry builtinFormats() {
  FormatRegistry registry;
  registry.add(objFormat());
  registry.add(plyFormat());
  registry.add(offFormat());
  registry.add(stlFormat());
  registry.add(dracoFormat());
  registry.add(pc2Format());
  registry.add(mddFormat());
  registry.add(glbFormat());
  return registry;
}

}  // namespace fcd
