// Locale-independent, exact number formatting for text formats (std::to_chars): the same
// bytes on every machine.
#pragma once

#include <charconv>
#include <cmath>
#include <string>

namespace fcd {

// Appends |v| with |precision| digits after the point; "-0.000" becomes "0.000".
inline void appendFixed(std::string& out, double v, int precision) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, precision);
  if (r.ec != std::errc()) {  // |v| too large for the buffer: fall back to scientific
    r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific, precision);
  }
  const char* begin = buf;
  if (buf[0] == '-') {
    bool zero = true;
    for (const char* p = buf + 1; p < r.ptr; ++p)
      if (*p >= '1' && *p <= '9') zero = false;
    if (zero) begin = buf + 1;
  }
  out.append(begin, static_cast<size_t>(r.ptr - begin));
}

// Appends the shortest text that reads back as exactly |v|.
inline void appendShortest(std::string& out, double v) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, static_cast<size_t>(r.ptr - buf));
}

inline void appendInt(std::string& out, long long v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, static_cast<size_t>(r.ptr - buf));
}

}  // namespace fcd
