#include "io/formats/ply/ply_fans.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <memory>
#include <new>
#include <utility>

#include "core/memory_pages.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace fcd {

namespace {

// A corner seen from its vertex: the previous corner's vertex (a) and the next one's (b).
using Wedge = WedgeTable::Wedge;

constexpr std::size_t kSlack = 16;

#if defined(__SSE2__)
// oneFan's pairwise pass for up to 16 wedges, four wedges a compare (SSE2 is part of x86-64):
// for each wedge, the bit masks of the wedges whose a, and whose b, equal its b; the same
// answer. |w| is followed by at least 16 readable wedges (the table's slack), so loads may run
// past k; kGroups fours of wedges (a fixed number, so that the loops unroll) hold the k.
template <std::size_t kGroups>
bool smallFan(const Wedge* w, std::size_t k) {
  constexpr std::size_t groups = kGroups;
  __m128i as[kGroups], bs[kGroups];
  for (std::size_t g = 0; g < groups; ++g) {
    const __m128 lo =
        _mm_castsi128_ps(_mm_loadu_si128(reinterpret_cast<const __m128i*>(w + 4 * g)));
    const __m128 hi =
        _mm_castsi128_ps(_mm_loadu_si128(reinterpret_cast<const __m128i*>(w + 4 * g + 2)));
    as[g] = _mm_castps_si128(_mm_shuffle_ps(lo, hi, _MM_SHUFFLE(2, 0, 2, 0)));
    bs[g] = _mm_castps_si128(_mm_shuffle_ps(lo, hi, _MM_SHUFFLE(3, 1, 3, 1)));
  }
  const unsigned all = (1u << k) - 1;
  unsigned follows = 0;  // wedges whose a is some wedge's b
  std::uint8_t next[16];
  for (std::size_t i = 0; i < k; ++i) {
    const __m128i b = _mm_set1_epi32(static_cast<int>(w[i].b));
    unsigned ma = 0, mb = 0;
    for (std::size_t g = 0; g < groups; ++g) {
      ma |= static_cast<unsigned>(_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(as[g], b))))
            << (4 * g);
      mb |= static_cast<unsigned>(_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(bs[g], b))))
            << (4 * g);
    }
    ma &= all;
    if ((mb & all) != 1u << i) return false;  // an outgoing edge used twice
    next[i] = static_cast<std::uint8_t>(ma ? 31 - __builtin_clz(ma) : k);  // the last such
    follows |= ma;
  }
  const unsigned unfollowed = ~follows & all;
  if (unfollowed & (unfollowed - 1)) return false;  // more than one start
  const std::size_t first =
      unfollowed ? 31 - static_cast<std::size_t>(__builtin_clz(unfollowed)) : 0;
  std::size_t at = first, seen = 1;
  while (next[at] != k && next[at] != first) {
    at = next[at];
    if (++seen > k) return false;
  }
  return seen == k;
}
#endif

// The wedges around one vertex make one chain: every b distinct (each outgoing edge used
// once), and following b to the wedge whose a it is visits them all.
bool oneFan(Wedge* w, std::size_t k) {
  if (k <= 1) return true;
#if defined(__SSE2__)
  if (k <= 8) return smallFan<2>(w, k);
  if (k <= 16) return smallFan<4>(w, k);
#endif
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

void WedgeTable::Free::operator()(void* p) const {
  std::free(p);
}

// calloc: fresh pages from the kernel are zero already, so a large table is not cleared twice.
WedgeTable::WedgeTable(std::size_t vertices, std::size_t parts)
    : vertices_(vertices),
      parts_(parts),
      counts_(static_cast<std::uint32_t*>(std::calloc(vertices * parts + 1, 4))) {
  if (!counts_) throw std::bad_alloc();
  prepareForWriting(counts_.get(), vertices * parts * sizeof(std::uint32_t));
}

void WedgeTable::reserve(std::size_t wedges) {
  if (!start_) {
    start_.reset(new std::uint32_t[vertices_ + 1]);
    prepareForWriting(start_.get(), (vertices_ + 1) * sizeof(std::uint32_t));
  }
  // Every wedge is written before it is read: no need to clear them first. The slack after
  // them, for smallFan's loads, is set.
  wedges_.reset(new Wedge[wedges + kSlack]);
  prepareForWriting(wedges_.get(), (wedges + kSlack) * sizeof(Wedge));
  std::fill_n(wedges_.get() + wedges, kSlack, Wedge{0, 0});
  room_ = wedges;
}

void WedgeTable::place() {
  if (!start_) reserve(0);  // start_, and no room yet
  // A prefix sum in blocks of vertices side by side: each block's total, the blocks' starts,
  // then each block's places from its start.
  constexpr std::size_t kBlock = 1 << 14;
  const std::size_t blocks = (vertices_ + kBlock - 1) / kBlock;
  std::vector<std::uint32_t> from(blocks + 1, 0);
  const auto each = [&](const auto& body) {
    tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t block) {
      body(block, block * kBlock, std::min(vertices_, (block + 1) * kBlock));
    });
  };
  each([&](std::size_t block, std::size_t lo, std::size_t hi) {
    std::uint32_t sum = 0;
    for (std::size_t part = 0; part < parts_; ++part)
      for (std::size_t v = lo; v < hi; ++v) sum += counts_[part * vertices_ + v];
    from[block + 1] = sum;
  });
  for (std::size_t block = 0; block < blocks; ++block) from[block + 1] += from[block];
  each([&](std::size_t block, std::size_t lo, std::size_t hi) {
    std::uint32_t at = from[block];
    for (std::size_t v = lo; v < hi; ++v) {
      start_[v] = at;
      for (std::size_t part = 0; part < parts_; ++part) {
        std::uint32_t& c = counts_[part * vertices_ + v];
        const std::uint32_t n = c;
        c = at;
        at += n;
      }
    }
  });
  const std::uint32_t at = from[blocks];
  start_[vertices_] = at;
  if (room_ != at) reserve(at);
}

bool WedgeTable::fans() {
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, vertices_, 4096), true,
      [&](const tbb::blocked_range<std::size_t>& r, bool ok) {
        for (std::size_t v = r.begin(); ok && v < r.end(); ++v)
          ok = oneFan(wedges_.get() + start_[v], start_[v + 1] - start_[v]);
        return ok;
      },
      [](bool x, bool y) { return x && y; });
}

bool facesJoinAsGiven(const std::vector<std::uint32_t>& offsets,
                      const std::vector<std::uint32_t>& corners, std::size_t vertices) {
  const std::size_t faces = offsets.size() - 1;
  // Two parts of consecutive faces side by side; the answer is the same for any number.
  constexpr std::size_t kParts = 2;
  const auto range = [&](std::size_t part) {
    return std::pair<std::size_t, std::size_t>(faces * part / kParts, faces * (part + 1) / kParts);
  };
  WedgeTable table(vertices, kParts);
  std::atomic<bool> simple{true};  // every face of 3 or more distinct corners
  tbb::parallel_for(std::size_t{0}, kParts, [&](std::size_t part) {
    const auto [first, last] = range(part);
    std::uint32_t* counts = table.counts(part);
    bool distinct = true;
    for (std::size_t f = first; f < last; ++f) {
      const std::uint32_t b = offsets[f], e = offsets[f + 1];
      distinct = distinct && e - b >= 3;
      for (std::uint32_t i = b; i < e; ++i) {
        ++counts[corners[i]];
        for (std::uint32_t j = i + 1; j < e; ++j) distinct = distinct && corners[i] != corners[j];
      }
    }
    if (!distinct) simple = false;
  });
  if (!simple) return false;
  table.place();
  tbb::parallel_for(std::size_t{0}, kParts, [&](std::size_t part) {
    const auto [first, last] = range(part);
    for (std::size_t f = first; f < last; ++f) {
      const std::uint32_t b = offsets[f], e = offsets[f + 1];
      for (std::uint32_t i = b; i < e; ++i) {
        const std::uint32_t prev = i == b ? e - 1 : i - 1, next = i + 1 == e ? b : i + 1;
        table.add(part, corners[i], corners[prev], corners[next]);
      }
    }
  });
  return table.fans();
}

}  // namespace fcd
