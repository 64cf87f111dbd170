// Wavefront OBJ: read and written by fcdeform itself (tests check the reading with tinyobjloader).
#pragma once

#include <functional>
#include <string_view>

#include "io/format.h"

namespace fcd {

FormatDescriptor objFormat();

Mesh readObj(const std::string& bytes, const std::string& label, Diagnostics& diag);

// Called with each piece of the text the reader is done with (a mapped file gives its pages
// back), so that the whole text is never resident next to the whole mesh.
using ReleaseText = std::function<void(std::string_view)>;

// readObj of bytes anywhere (a mapped file), handing |release| the parts it is done with.
Mesh readObjText(std::string_view bytes, const std::string& label, Diagnostics& diag,
                 const ReleaseText& release);

// OBJ has no signature: a text whose first statement, past blank and '#' lines, is an OBJ
// keyword counts as OBJ.
bool looksLikeObj(std::string_view bytes);

}  // namespace fcd
