// The one list of formats. Adding a format is one new file and one line here.
#include "io/format.h"
#include "io/obj_format.h"

namespace fcd {

FormatRegistry builtinFormats() {
  FormatRegistry registry;
  registry.add(objFormat());
  return registry;
}

}  // namespace fcd
