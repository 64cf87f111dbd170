// Wavefront OBJ: read through tinyobjloader (double build), written by fcdeform itself.
#pragma once

#include "io/format.h"

namespace fcd {

FormatDescriptor objFormat();

Mesh readObj(const std::string& bytes, const std::string& label, Diagnostics& diag);

}  // namespace fcd
