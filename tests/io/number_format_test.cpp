// writeFixed's fast path must write exactly what std::to_chars writes (the reference here),
// including exact ties, which both round half to even.
#include "io/number_format.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace fcd {
namespace {

// The documented behaviour, from std::to_chars alone.
std::string reference(double v, int precision) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, precision);
  if (r.ec != std::errc())
    r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific, precision);
  std::string s(buf, r.ptr);
  if (s[0] == '-' && s.find_first_of("123456789") == std::string::npos) s.erase(0, 1);
  return s;
}

std::string fast(double v, int precision) {
  std::string s;
  appendFixed(s, v, precision);
  return s;
}

TEST(NumberFormat, FixedEqualsToCharsOnRandomValuesOfEveryMagnitude) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-40, 40), prec(0, 17);
  for (int i = 0; i < 400000; ++i) {
    const double v = std::ldexp(mantissa(rng), exponent(rng));
    const int p = i % 3 == 0 ? 6 : prec(rng);
    ASSERT_EQ(fast(v, p), reference(v, p)) << v << " precision " << p;
  }
}

TEST(NumberFormat, FixedEqualsToCharsOnTiesAndEdges) {
  // k / 2^n are exact ties at some precision (1/128 = 0.0078125 at 6 digits).
  for (int n = 0; n <= 30; ++n)
    for (int k = -300; k <= 300; ++k)
      for (int p = 0; p <= 9; ++p) {
        const double v = std::ldexp(static_cast<double>(k), -n);
        ASSERT_EQ(fast(v, p), reference(v, p)) << v << " precision " << p;
      }
  const double edges[] = {0.0,
                          -0.0,
                          1e10,
                          -1e10,
                          9999999999.9999995,
                          1e10 - 1e-6,
                          5e-7,
                          -5e-7,
                          4e-7,
                          1e300,
                          -1e300,
                          1e-310,
                          std::numeric_limits<double>::max(),
                          std::numeric_limits<double>::denorm_min(),
                          std::numeric_limits<double>::infinity(),
                          std::nan("")};
  for (double v : edges)
    for (int p = 0; p <= 17; ++p) ASSERT_EQ(fast(v, p), reference(v, p)) << v << " precision " << p;
  EXPECT_EQ(fast(-0.0000001, 6), "0.000000");
  EXPECT_EQ(fast(0.0078125, 6), "0.007812");
  EXPECT_EQ(fast(0.0234375, 6), "0.023438");
  EXPECT_EQ(fast(-2.5, 0), "-2");
}

}  // namespace
}  // namespace fcd

namespace fcd {
namespace {

// writeUint (face indices, counts) writes what std::to_chars writes: every power of ten and of
// two and their neighbours, the extremes, and random values of every width.
TEST(NumberFormat, UintEqualsToChars) {
  std::vector<std::uint64_t> values{0, 1, 9, std::numeric_limits<std::uint64_t>::max()};
  std::uint64_t p10 = 1;
  for (int i = 0; i < 20; ++i, p10 *= 10)
    for (std::uint64_t d : {0, 1, 2}) values.insert(values.end(), {p10 - d, p10 + d});
  for (int b = 0; b < 64; ++b)
    for (std::uint64_t d : {0, 1}) {
      const std::uint64_t x = std::uint64_t{1} << b;
      values.insert(values.end(), {x - d, x + d});
    }
  std::mt19937_64 rng(7);
  for (int i = 0; i < 100000; ++i) values.push_back(rng() >> (rng() % 64));
  for (std::uint64_t v : values) {
    char want[32], got[32];
    const std::string expected(want, std::to_chars(want, want + sizeof want, v).ptr);
    ASSERT_EQ(std::string(got, writeUint(got, v)), expected) << v;
  }
}

}  // namespace
}  // namespace fcd
