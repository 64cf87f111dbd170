// Locale-independent, exact number formatting for text formats: the same bytes on every
// machine. Fixed notation has a fast path for the usual magnitudes (exact integer arithmetic,
// several times faster than std::to_chars) that writes exactly what std::to_chars would.
#pragma once

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

namespace fcd {

// Room writeFixed needs. Numbers whose fixed form does not fit are written in scientific form.
inline constexpr int kFixedMax = 64;
inline constexpr int kShortestMax = 32;

namespace detail {

__extension__ typedef unsigned __int128 Uint128;  // GCC and Clang on 64-bit targets

inline constexpr char kDigitPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

// Writes the |width| lowest decimal digits of |v| (zero-padded) ending at |end|.
inline void writeDigitsBackwards(char* end, std::uint64_t v, int width) {
  while (width >= 2) {
    std::memcpy(end -= 2, kDigitPairs + 2 * (v % 100), 2);
    v /= 100;
    width -= 2;
  }
  if (width) *--end = static_cast<char>('0' + v % 10);
}

// The decimal digits of |v|: log10 from the bit width (1233 / 4096 ~ log10(2)), corrected by one
// comparison, instead of a division a digit.
inline int digitCount(std::uint64_t v) {
  static constexpr std::uint64_t kPow10[20] = {1,
                                               10,
                                               100,
                                               1000,
                                               10000,
                                               100000,
                                               1000000,
                                               10000000,
                                               100000000,
                                               1000000000,
                                               10000000000,
                                               100000000000,
                                               1000000000000,
                                               10000000000000,
                                               100000000000000,
                                               1000000000000000,
                                               10000000000000000,
                                               100000000000000000,
                                               1000000000000000000,
                                               10000000000000000000u};
  const int t = ((64 - __builtin_clzll(v | 1)) * 1233) >> 12;
  return v == 0 ? 1 : t + (v >= kPow10[t]);
}

// |v| rounded to |precision| decimals, as an integer count of 10^-precision, rounding half to
// even on exact ties (as std::to_chars does); false when out of the fast path's range.
[[gnu::always_inline]] inline bool scaledRound(double v, int precision, std::uint64_t& q) {
  static constexpr std::uint64_t kPow10[] = {1,      10,      100,      1000,     10000,
                                             100000, 1000000, 10000000, 100000000};
  const double a = std::fabs(v);
  if (!(a < 1e10) || precision > 8) return false;  // also NaN
  if (a == 0) {
    q = 0;
    return true;
  }
  // a = m * 2^-shift exactly, from the bits (frexp and ldexp are library calls).
  std::uint64_t bits = 0;
  std::memcpy(&bits, &a, sizeof bits);
  const int biased = static_cast<int>(bits >> 52);  // sign is clear
  const std::uint64_t m =
      (bits & ((std::uint64_t{1} << 52) - 1)) | (biased ? std::uint64_t{1} << 52 : 0);
  const int shift = 1075 - (biased ? biased : 1);                 // > 0 since a < 2^34
  const Uint128 n = static_cast<Uint128>(m) * kPow10[precision];  // < 2^80
  if (shift >= 100) {  // n / 2^shift < 2^-20: rounds to 0
    q = 0;
    return true;
  }
  const Uint128 one = 1;
  const Uint128 rem = n & ((one << shift) - 1), half = one << (shift - 1);
  q = static_cast<std::uint64_t>(n >> shift);
  // Without branches: which way a coordinate rounds is a coin toss, and so is its sign.
  q += static_cast<std::uint64_t>((rem > half) | ((rem == half) & (q & 1)));
  return true;
}

}  // namespace detail

namespace detail {

// The digits of |q| (in units of 10^-kPrecision) with the point; the divisions by a constant
// compile to multiplications.
template <int kPrecision>
char* writeScaled(char* p, std::uint64_t q) {
  constexpr std::uint64_t kScale = [] {
    std::uint64_t s = 1;
    for (int i = 0; i < kPrecision; ++i) s *= 10;
    return s;
  }();
  const std::uint64_t whole = q / kScale, part = q % kScale;
  const int n = digitCount(whole);
  writeDigitsBackwards(p + n, whole, n);
  p += n;
  if constexpr (kPrecision > 0) {
    *p++ = '.';
    writeDigitsBackwards(p + kPrecision, part, kPrecision);
    p += kPrecision;
  }
  return p;
}

inline char* writeScaled(char* p, std::uint64_t q, int precision) {
  switch (precision) {
    case 0:
      return writeScaled<0>(p, q);
    case 1:
      return writeScaled<1>(p, q);
    case 2:
      return writeScaled<2>(p, q);
    case 3:
      return writeScaled<3>(p, q);
    case 4:
      return writeScaled<4>(p, q);
    case 5:
      return writeScaled<5>(p, q);
    case 6:
      return writeScaled<6>(p, q);
    case 7:
      return writeScaled<7>(p, q);
    default:
      return writeScaled<8>(p, q);
  }
}

}  // namespace detail

namespace detail {

// writeFixed outside the fast path's range.
inline char* writeFixedChars(char* p, double v, int precision) {
  auto r = std::to_chars(p, p + kFixedMax, v, std::chars_format::fixed, precision);
  if (r.ec != std::errc())  // |v| too large for the room: fall back to scientific
    r = std::to_chars(p, p + kFixedMax, v, std::chars_format::scientific, precision);
  if (*p == '-') {
    bool zero = true;
    for (const char* c = p + 1; c < r.ptr; ++c)
      if (*c >= '1' && *c <= '9') zero = false;
    if (zero) {
      std::memmove(p, p + 1, static_cast<size_t>(r.ptr - p - 1));
      return r.ptr - 1;
    }
  }
  return r.ptr;
}

}  // namespace detail

// Writes |v| with |precision| digits after the point at |p| (room for kFixedMax) and returns
// the end; "-0.000" becomes "0.000".
inline char* writeFixed(char* p, double v, int precision) {
  std::uint64_t q = 0;
  if (detail::scaledRound(v, precision, q)) {
    *p = '-';
    p += (q != 0) & std::signbit(v);
    return detail::writeScaled(p, q, precision);
  }
  return detail::writeFixedChars(p, v, precision);
}

// writeFixed with a precision known when compiling (0 to 8), for loops over many numbers:
// the same bytes, with the powers of ten folded into the code.
template <int kPrecision>
inline char* writeFixed(char* p, double v) {
  static_assert(kPrecision >= 0 && kPrecision <= 8);
  std::uint64_t q = 0;
  if (detail::scaledRound(v, kPrecision, q)) [[likely]] {
    *p = '-';
    p += (q != 0) & std::signbit(v);
    return detail::writeScaled<kPrecision>(p, q);
  }
  return detail::writeFixedChars(p, v, kPrecision);
}

// Writes the shortest text that reads back as exactly |v| (room for kShortestMax).
inline char* writeShortest(char* p, double v) {
  return std::to_chars(p, p + kShortestMax, v).ptr;
}

// Writes |v| in decimal, as std::to_chars does (room for 20 digits).
inline char* writeUint(char* p, std::uint64_t v) {
  const int n = detail::digitCount(v);
  detail::writeDigitsBackwards(p + n, v, n);
  return p + n;
}

// Appends |v| with |precision| digits after the point; "-0.000" becomes "0.000".
inline void appendFixed(std::string& out, double v, int precision) {
  char buf[kFixedMax];
  out.append(buf, static_cast<size_t>(writeFixed(buf, v, precision) - buf));
}

// Appends the shortest text that reads back as exactly |v|.
inline void appendShortest(std::string& out, double v) {
  char buf[kShortestMax];
  out.append(buf, static_cast<size_t>(writeShortest(buf, v) - buf));
}

inline void appendInt(std::string& out, long long v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, static_cast<size_t>(r.ptr - buf));
}

}  // namespace fcd
