// Helpers for the signatures formats declare (FormatDescriptor::looks_like), by which a file
// named for one format and holding another is told what it looks like.
#pragma once

#include <string_view>

namespace fcd {

// |bytes| up to the first CR or LF.
std::string_view firstLine(std::string_view bytes);

// Whether a CR or LF follows firstLine(|bytes|).
bool firstLineEnds(std::string_view bytes);

}  // namespace fcd
