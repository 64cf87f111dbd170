// Output files appear whole or not at all: bytes go to a temporary name in the same folder
// (".<name>.tmp-<pid>"), which is renamed over the final name once complete.
#pragma once

#include <string>
#include <string_view>

namespace fcd {

// The temporary name used for |final_path|.
std::string temporaryPathFor(const std::string& final_path);

// Writes |bytes| to |final_path| atomically. Throws fcd::Error: CannotCreate (73) when the
// temporary cannot be created, IoError (74) when writing or renaming fails (disk full, ...);
// the temporary is removed in both cases.
void writeFileAtomic(const std::string& final_path, std::string_view bytes);

}  // namespace fcd
