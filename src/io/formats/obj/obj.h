// Wavefront OBJ: read and written by fcdeform itself (tests check the reading with tinyobjloader).
#pragma once

#include "io/format.h"

namespace fcd {

FormatDescriptor objFormat();

Mesh readObj(const std::string& bytes, const std::string& label, Diagnostics& diag);

// OBJ has no signature: a text whose first statement, past blank and '#' lines, is an OBJ
// keyword counts as OBJ.
bool looksLikeObj(std::string_view bytes);

}  // namespace fcd
