#include "core/frame_number.h"

#include <cmath>
#include <cstdlib>

namespace fcd {

std::size_t frameCountOf(double start, double end, double step) {
  if (!(step > 0) || !(end >= start)) return 0;
  return static_cast<std::size_t>(std::floor((end - start) / step + 1e-9)) + 1;
}

long long frameMillis(double frame) {
  return std::llround(frame * 1000.0);
}

bool onMilliGrid(double frame) {
  return std::fabs(frame - static_cast<double>(frameMillis(frame)) / 1000.0) <= 1e-9;
}

bool isWholeFrame(double frame) {
  return frameMillis(frame) % 1000 == 0;
}

bool anySubframe(const std::vector<double>& frames) {
  for (double f : frames)
    if (!isWholeFrame(f)) return true;
  return false;
}

namespace {

std::string padded(long long n, int width) {
  std::string digits = std::to_string(n);
  if (static_cast<int>(digits.size()) < width)
    digits.insert(0, static_cast<std::size_t>(width) - digits.size(), '0');
  return digits;
}

}  // namespace

std::string frameText(double frame) {
  const long long m = frameMillis(frame);
  const long long a = std::llabs(m);
  std::string out = (m < 0 ? "-" : "") + std::to_string(a / 1000);
  if (a % 1000 == 0) return out;
  std::string frac = padded(a % 1000, 3);
  while (frac.back() == '0') frac.pop_back();
  return out + "." + frac;
}

std::string frameName(double frame, int width, bool decimals) {
  const long long m = frameMillis(frame);
  const long long a = std::llabs(m);
  std::string out = (m < 0 ? "-" : "") + padded(a / 1000, width);
  return decimals ? out + "." + padded(a % 1000, 3) : out;
}

}  // namespace fcd
