// Why a description is not JSON, in the words of the usual causes: a trailing comma, a
// comment, single quotes, or a file that is no JSON at all (often the mesh, given first).
#pragma once

#include <string>
#include <string_view>

namespace fcd {

// The hint for a JSON syntax error at byte |at| of |text| (the offending character), or ""
// when none of the usual causes fits. |file| is the description's name, for its extension.
std::string jsonSyntaxHint(std::string_view text, std::size_t at, const std::string& file);

}  // namespace fcd
