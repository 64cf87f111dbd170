#include "compare/point_cache_reader.h"

#include <bit>
#include <cstdint>
#include <cstring>

#include "core/error.h"

namespace fcd {

namespace {

template <typename T>
T load(const std::string& b, std::size_t at, bool big_endian) {
  std::uint32_t u;
  std::memcpy(&u, b.data() + at, 4);
  if (big_endian == (std::endian::native == std::endian::little)) u = __builtin_bswap32(u);
  T v;
  std::memcpy(&v, &u, 4);
  return v;
}

void requireSize(const std::string& b, std::uint64_t need, const std::string& label) {
  if (b.size() != need)
    fail(ErrorKind::DataInvalid, label,
         "point cache is " + std::to_string(b.size()) + " bytes, its header says " +
             std::to_string(need));
}

void readFrames(PointCache& pc, const std::string& b, std::size_t at, bool big_endian) {
  pc.frames.resize(pc.times.size());
  for (auto& f : pc.frames) {
    f.resize(pc.points);
    for (Vec3& p : f) {
      p = {load<float>(b, at, big_endian), load<float>(b, at + 4, big_endian),
           load<float>(b, at + 8, big_endian)};
      at += 12;
    }
  }
}

}  // namespace

PointCache readPc2(const std::string& b, const std::string& label) {
  if (b.size() < 32 || std::memcmp(b.data(), "POINTCACHE2\0", 12) != 0)
    fail(ErrorKind::DataInvalid, label, "not a PC2 point cache (no POINTCACHE2 header)");
  const auto points = load<std::int32_t>(b, 16, false);
  const float start = load<float>(b, 20, false), rate = load<float>(b, 24, false);
  const auto samples = load<std::int32_t>(b, 28, false);
  if (points < 0 || samples < 0)
    fail(ErrorKind::DataInvalid, label, "negative counts in PC2 header");
  requireSize(b,
              32 + 12ull * static_cast<std::uint64_t>(points) * static_cast<std::uint64_t>(samples),
              label);
  PointCache pc;
  pc.points = static_cast<std::size_t>(points);
  for (std::int32_t i = 0; i < samples; ++i)
    pc.times.push_back(start + i * static_cast<double>(rate));
  readFrames(pc, b, 32, false);
  return pc;
}

PointCache readMdd(const std::string& b, const std::string& label) {
  if (b.size() < 8) fail(ErrorKind::DataInvalid, label, "not an MDD point cache (too short)");
  const auto frames = load<std::int32_t>(b, 0, true), points = load<std::int32_t>(b, 4, true);
  if (frames < 0 || points < 0)
    fail(ErrorKind::DataInvalid, label, "negative counts in MDD header");
  const std::uint64_t f = static_cast<std::uint64_t>(frames),
                      p = static_cast<std::uint64_t>(points);
  requireSize(b, 8 + 4 * f + 12 * f * p, label);
  PointCache pc;
  pc.points = static_cast<std::size_t>(points);
  for (std::uint64_t i = 0; i < f; ++i) pc.times.push_back(load<float>(b, 8 + 4 * i, true));
  readFrames(pc, b, 8 + 4 * f, true);
  return pc;
}

}  // namespace fcd
