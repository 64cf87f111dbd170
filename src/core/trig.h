// sin and cos of the rotation angles, with the same bits on every machine.
//
// glibc chooses its sin/cos at run time by CPU (an FMA build on newer x86-64), and other C
// libraries differ again, so the last bit of a rotation, and now and then a printed digit,
// could differ between two farm nodes. This uses only IEEE +, − and × (the build has
// -ffp-contract=off): a three-part Cody–Waite reduction by π/2, then the Taylor series to r^17
// (sin) and r^18 (cos) on |r| ≤ π/4, whose truncation is below 1e-19. Results are within
// 1.5 ulp of the exact values within four turns and 2.5 ulp out to 800,000 radians
// (tests/core/trig_test.cpp). Inline, it also saves the library call in the kernel.
#pragma once

#include <cmath>

namespace fcd {

struct SinCos {
  double sin, cos;
};

// The constants of sinCos, shared with the vector kernels (deform/kernel_lanes.h), which apply
// the same operations lane by lane.
namespace trig {
// k·kP1 is exact while |k| < 2^20 (kP1 has 33 bits); beyond 2^19 quarter turns (over
// 800,000 radians) the C library takes over.
constexpr double kMaxReduced = 823549.0;
constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
// π/2 = kP1 + kP2 + kP3 to about 2^-120: 33, 33 and 53 significant bits.
constexpr double kP1 = 0x1.921fb544p+0, kP2 = 0x1.0b4611a6p-34, kP3 = 0x1.3198a2e037073p-69;
// Round to the nearest integer by adding and removing 1.5·2^52 (exact for |v| < 2^51).
constexpr double kRound = 0x1.8p52;
// Taylor coefficients 1/n!; n! is exact in a double up to 18!.
constexpr double s3 = 1.0 / 6, s5 = 1.0 / 120, s7 = 1.0 / 5040, s9 = 1.0 / 362880,
                 s11 = 1.0 / 39916800, s13 = 1.0 / 6227020800, s15 = 1.0 / 1307674368000,
                 s17 = 1.0 / 355687428096000;
constexpr double c4 = 1.0 / 24, c6 = 1.0 / 720, c8 = 1.0 / 40320, c10 = 1.0 / 3628800,
                 c12 = 1.0 / 479001600, c14 = 1.0 / 87178291200, c16 = 1.0 / 20922789888000,
                 c18 = 1.0 / 6402373705728000;
}  // namespace trig

inline SinCos sinCos(double x) {
  using namespace trig;
  if (x == 0.0) return {x, 1.0};  // sin(±0) = ±0
  if (!(std::fabs(x) <= kMaxReduced)) return {std::sin(x), std::cos(x)};
  const double k = (x * kTwoOverPi + kRound) - kRound;
  const double r = ((x - k * kP1) - k * kP2) - k * kP3;
  const double z = r * r;
  const double sin_r =
      r +
      (r * z) *
          (-s3 + z * (s5 + z * (-s7 + z * (s9 + z * (-s11 + z * (s13 + z * (-s15 + z * s17)))))));
  // 1 − z/2 loses the low bits of z/2; (1 − w) − z/2 gets them back exactly.
  const double hz = 0.5 * z, w = 1.0 - hz;
  const double cos_r =
      w +
      (((1.0 - w) - hz) +
       (z * z) *
           (c4 + z * (-c6 + z * (c8 + z * (-c10 + z * (c12 + z * (-c14 + z * (c16 - z * c18))))))));
  switch (static_cast<long long>(k) & 3) {
    case 0:
      return {sin_r, cos_r};
    case 1:
      return {cos_r, -sin_r};
    case 2:
      return {-sin_r, -cos_r};
    default:
      return {-cos_r, sin_r};
  }
}

}  // namespace fcd
