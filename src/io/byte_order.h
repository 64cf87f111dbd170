// Fixed-endian binary numbers for the binary formats (PLY, STL, PC2, MDD), independent of the
// machine's byte order.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <string>

namespace fcd {

// One 4-byte store (a point cache writes 12 bytes a vertex a frame), swapped when the byte
// order asked for is not the machine's.
inline void writeU32(char* b, std::uint32_t v, bool big_endian = false) {
  if (big_endian != (std::endian::native == std::endian::big)) v = __builtin_bswap32(v);
  std::memcpy(b, &v, 4);
}
inline void writeF32(char* b, float v, bool big_endian = false) {
  writeU32(b, std::bit_cast<std::uint32_t>(v), big_endian);
}
inline void appendU32(std::string& out, std::uint32_t v, bool big_endian = false) {
  char b[4];
  writeU32(b, v, big_endian);
  out.append(b, 4);
}
inline void appendI32(std::string& out, std::int32_t v, bool big_endian = false) {
  appendU32(out, static_cast<std::uint32_t>(v), big_endian);
}
inline void appendF32(std::string& out, float v, bool big_endian = false) {
  appendU32(out, std::bit_cast<std::uint32_t>(v), big_endian);
}

inline std::uint32_t readU32(const char* p, bool big_endian = false) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) {
    const int shift = big_endian ? 8 * (3 - i) : 8 * i;
    v |= static_cast<std::uint32_t>(static_cast<unsigned char>(p[i])) << shift;
  }
  return v;
}
inline float readF32(const char* p, bool big_endian = false) {
  return std::bit_cast<float>(readU32(p, big_endian));
}

}  // namespace fcd
