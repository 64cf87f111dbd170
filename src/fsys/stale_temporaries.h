// A run killed with SIGKILL (or a machine that lost power) leaves its temporaries behind; the
// next run into the folder removes those whose owner has ended (temp_name.h says how that is
// told), whatever name they were for: frames, manifests, journals.
#pragma once

namespace fcd {

class Dir;

// Never throws: a temporary that cannot be removed is left.
void removeStaleTemporaries(const Dir& dir) noexcept;

}  // namespace fcd
