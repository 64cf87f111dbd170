// OFF (Object File Format): read through OpenMesh (OFF, NOFF, COFF, ... and binary OFF), written
// by fcdeform as ASCII OFF, or NOFF when the frame has normals.
#pragma once

#include <string>

#include "io/format.h"

namespace fcd {

FormatDescriptor offFormat();

}  // namespace fcd
