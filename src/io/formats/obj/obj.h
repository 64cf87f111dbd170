// Wavefront OBJ: read and written by fcdeform itself (tests check the reading with tinyobjloader).
#pragma once

#include <functional>
#include <string_view>

#include "io/format.h"

namespace fcd {

FormatDescriptor objFormat();

// Reads the OBJ text |bytes|, chunk by chunk from copies and giving each back when |mapped| is
// set.
Mesh readObj(std::string_view bytes, const std::string& label, Diagnostics& diag,
             const MappedBytes& mapped = {});

// OBJ has no signature: a text whose first statement, past blank and '#' lines, is an OBJ
// keyword counts as OBJ.
bool looksLikeObj(std::string_view bytes);

}  // namespace fcd
