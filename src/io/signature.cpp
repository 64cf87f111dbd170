#include "io/signature.h"

namespace fcd {

std::string_view firstLine(std::string_view bytes) {
  return bytes.substr(0, bytes.find_first_of("\r\n"));
}

bool firstLineEnds(std::string_view bytes) {
  return firstLine(bytes).size() < bytes.size();
}

}  // namespace fcd
