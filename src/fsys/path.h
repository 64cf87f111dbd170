// Names of files, apart from any folder.
#pragma once

#include <string>

namespace fcd {

// The lower-case extension of |path| without the dot ("" when none).
std::string extensionOf(const std::string& path);

}  // namespace fcd
