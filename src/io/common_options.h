// Options that several formats declare alike.
#pragma once

#include "io/format_option.h"

namespace fcd {

// Digits after the decimal point of text formats' coordinates.
inline FormatOption precisionOption() {
  return {.name = "precision",
          .default_value = 6,
          .min = 0,
          .max = 17,
          .help = "Digits after the decimal point in text formats (PLY: with --ascii)"};
}

}  // namespace fcd
