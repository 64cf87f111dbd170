#include "description_input.h"

#include "core/file_read.h"

namespace fcd::cli {

Animation loadDescription(const std::string& path, std::istream& in) {
  if (path != "-") return loadAnimation(path);
  return parseAnimation(readStream(in, kStdinLabel, kMaxDescriptionBytes), kStdinLabel);
}

}  // namespace fcd::cli
