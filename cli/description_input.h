// The description argument of validate, plot and preview: a file, or "-" for standard input.
#pragma once

#include <istream>
#include <string>

#include "anim/animation.h"

namespace fcd::cli {

// Loads the description at |path|, or reads it from |in| when |path| is "-" (its messages
// then name <stdin>).
Animation loadDescription(const std::string& path, std::istream& in);

}  // namespace fcd::cli
