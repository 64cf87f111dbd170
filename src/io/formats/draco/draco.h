// Draco (.drc): read and written through Google's Draco library.
//
// The writer uses Draco's sequential mesh encoding, which keeps the vertex order (Draco's
// default edgebreaker encoding renumbers vertices, and a point cache would no longer line up).
// Positions are quantised to --draco-bits bits over the frame's bounding cube, so a written
// coordinate is within half a quantisation step, extent / (2^bits - 1) / 2, of the original.
// Polygons are split into triangle fans.
#pragma once

#include "io/format.h"

namespace fcd {

FormatDescriptor dracoFormat();

}  // namespace fcd
