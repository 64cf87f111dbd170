// The one list of formats. Adding a format is one new file and one line here.
#include "io/format.h"
#include "io/formats/draco/draco.h"
#include "io/formats/glb/glb.h"
#include "io/formats/mdd/mdd.h"
#include "io/formats/obj/obj.h"
#include "io/formats/off/off.h"
#include "io/formats/pc2/pc2.h"
#include "io/formats/ply/ply.h"
#include "io/formats/stl/stl.h"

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
