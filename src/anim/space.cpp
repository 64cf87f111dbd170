#include "anim/space.h"

#include <cmath>
#include <numbers>

#include "core/trig.h"

namespace fcd {

namespace {

SinCos angleSinCos(double angle, bool radians) {
  if (radians) return sinCos(angle);
  const double turns = std::fmod(angle, 360.0);
  if (std::fmod(turns, 90.0) == 0.0) {
    switch (static_cast<int>((turns < 0 ? turns + 360.0 : turns) / 90.0) % 4) {
      case 0:
        return {0.0, 1.0};
      case 1:
        return {1.0, 0.0};
      case 2:
        return {0.0, -1.0};
      default:
        return {-1.0, 0.0};
    }
  }
  return sinCos(angle * (std::numbers::pi / 180.0));
}

Mat3 axisRotation(int axis, SinCos sc) {
  Mat3 r = Mat3::identity();
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  r.m[i][i] = sc.cos;
  r.m[i][j] = -sc.sin;
  r.m[j][i] = sc.sin;
  r.m[j][j] = sc.cos;
  return r;
}

}  // namespace

Space makeSpace(Vec3 origin, Vec3 angles, const std::array<int, 3>& order, bool radians) {
  Space s;
  s.origin = origin;
  Mat3 r = Mat3::identity();
  for (int k = 0; k < 3; ++k)
    r = axisRotation(order[k], angleSinCos(angles[order[k]], radians)) * r;
  s.rotation = r;
  s.identity = origin.x == 0 && origin.y == 0 && origin.z == 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s.identity = s.identity && r.m[i][j] == (i == j ? 1.0 : 0.0);
  return s;
}

}  // namespace fcd
