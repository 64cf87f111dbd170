#include "io/formats/ply/ply_fans.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <atomic>
#include <memory>
#include <utility>

#include "core/memory_pages.h"

namespace fcd {

namespace {

// A corner seen from its vertex: the previous corner's vertex (a) and the next one's (b).
struct Wedge {
  std::uint32_t a, b;
};

// The wedges around one vertex make one chain: every b distinct (each outgoing edge used
// once), and following b to the wedge whose a it is visits them all.
bool oneFan(Wedge* w, std::size_t k) {
  if (k <= 1) return true;
  if (k <= 16) {  // the usual vertex: pairwise, no allocation, each wedge's successor found once
    std::uint8_t next[16] = {};
    bool follows[16] = {};  // some wedge's b is its a
    for (std::size_t i = 0; i < k; ++i) {
      next[i] = static_cast<std::uint8_t>(k);
      for (std::size_t j = 0; j < k; ++j) {
        if (j > i && w[i].b == w[j].b) return false;
        if (w[j].a == w[i].b) next[i] = static_cast<std::uint8_t>(j), follows[j] = true;
      }
    }
    std::size_t first = 0;
    int starts = 0;
    for (std::size_t i = 0; i < k; ++i)
      if (!follows[i]) first = i, ++starts;
    if (starts > 1) return false;
    std::size_t at = first, seen = 1;
    while (next[at] != k && next[at] != first) {
      at = next[at];
      if (++seen > k) return false;
    }
    return seen == k;
  }
  // A vertex of many faces: sorted by a, found by binary search.
  std::sort(w, w + k, [](const Wedge& x, const Wedge& y) { return x.a < y.a; });
  for (std::size_t i = 1; i < k; ++i)
    if (w[i].a == w[i - 1].a) return false;  // an incoming edge used twice
  std::vector<std::uint32_t> bs(k);
  for (std::size_t i = 0; i < k; ++i) bs[i] = w[i].b;
  std::sort(bs.begin(), bs.end());
  if (std::adjacent_find(bs.begin(), bs.end()) != bs.end()) return false;
  const auto find = [&](std::uint32_t a) {
    const Wedge* it =
        std::lower_bound(w, w + k, a, [](const Wedge& x, std::uint32_t v) { return x.a < v; });
    return it != w + k && it->a == a ? static_cast<std::size_t>(it - w) : k;
  };
  std::size_t first = 0;
  int starts = 0;
  for (std::size_t i = 0; i < k; ++i)
    if (!std::binary_search(bs.begin(), bs.end(), w[i].a)) first = i, ++starts;
  if (starts > 1) return false;
  std::size_t at = first, seen = 1;
  for (;;) {
    const std::size_t next = find(w[at].b);
    if (next == k || next == first) break;
    at = next;
    if (++seen > k) return false;
  }
  return seen == k;
}

}  // namespace

bool facesJoinAsGiven(const std::vector<std::uint32_t>& offsets,
                      const std::vector<std::uint32_t>& corners, std::size_t vertices) {
  const std::size_t faces = offsets.size() - 1;
  // The wedges grouped by vertex (a counting sort), in two ranges of vertices side by side:
  // each pass reads every corner and writes only its range's wedges. The answer is the same
  // for any number of ranges.
  constexpr std::size_t kParts = 2;
  const auto range = [&](std::size_t part) {
    return std::pair<std::uint32_t, std::uint32_t>(
        static_cast<std::uint32_t>(vertices * part / kParts),
        static_cast<std::uint32_t>(vertices * (part + 1) / kParts));
  };
  std::vector<std::uint32_t> start;
  reserveOnHugePages(start, vertices + 1);
  start.resize(vertices + 1, 0);
  tbb::parallel_for(std::size_t{0}, kParts, [&](std::size_t part) {
    const auto [lo, hi] = range(part);
    for (const std::uint32_t v : corners)
      if (v - lo < hi - lo) ++start[v + 1];
  });
  for (std::size_t v = 0; v < vertices; ++v) start[v + 1] += start[v];
  // Every wedge is written before it is read: no need to clear them first.
  std::unique_ptr<Wedge[]> wedges(new Wedge[corners.size()]);
  prepareForWriting(wedges.get(), corners.size() * sizeof(Wedge));
  std::atomic<bool> simple{true};  // every face of 3 or more distinct corners
  tbb::parallel_for(std::size_t{0}, kParts, [&](std::size_t part) {
    const auto [lo, hi] = range(part);
    for (std::size_t f = 0; f < faces; ++f) {
      const std::uint32_t b = offsets[f], e = offsets[f + 1];
      if (part == 0) {
        bool distinct = e - b >= 3;
        for (std::uint32_t i = b; i < e && distinct; ++i)
          for (std::uint32_t j = i + 1; j < e; ++j) distinct = distinct && corners[i] != corners[j];
        if (!distinct) simple = false;
      }
      for (std::uint32_t i = b; i < e; ++i) {
        const std::uint32_t v = corners[i];
        if (v - lo >= hi - lo) continue;
        const std::uint32_t prev = i == b ? e - 1 : i - 1, next = i + 1 == e ? b : i + 1;
        wedges[start[v]++] = {corners[prev], corners[next]};
      }
    }
  });
  if (!simple) return false;
  // start[v] is now the end of v's wedges, the start of v + 1's.
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, vertices, 4096), true,
      [&](const tbb::blocked_range<std::size_t>& r, bool ok) {
        for (std::size_t v = r.begin(); ok && v < r.end(); ++v) {
          const std::uint32_t b = v == 0 ? 0 : start[v - 1];
          ok = oneFan(wedges.get() + b, start[v] - b);
        }
        return ok;
      },
      [](bool x, bool y) { return x && y; });
}

}  // namespace fcd
