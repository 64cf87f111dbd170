#include "deform/deformer.h"

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <cassert>
#include <cstdint>
#include <cstdlib>
#include <mutex>
#include <new>

#include "core/memory_pages.h"
#include "deform/lattice.h"

namespace fcd {

namespace {

struct FreeBuffer {
  void operator()(double* p) const { std::free(p); }
};
// A table's doubles, not zeroed first: the build writes every entry (in parallel).
using Buffer = std::unique_ptr<double[], FreeBuffer>;

struct KeyTable {
  Buffer value, slope;  // per vertex
};

constexpr std::size_t kHugePage = std::size_t{2} << 20;

// The bytes a buffer of |count| doubles occupies: whole 2 MB pages from 2 MB on (see
// allocateBuffer), which the table budget counts.
std::size_t bufferBytes(std::size_t count) {
  const std::size_t bytes = std::max<std::size_t>(count, 1) * sizeof(double);
  return bytes < kHugePage ? bytes : (bytes + kHugePage - 1) / kHugePage * kHugePage;
}

// |count| doubles on 2 MB pages where the system gives them on request (Linux's transparent
// huge pages in "madvise" mode): a table of 4 KB pages takes a fault per page on first
// touch, which on this virtual machine cost more than the heavy tables' arithmetic.
Buffer allocateBuffer(std::size_t count) {
  const std::size_t bytes = bufferBytes(count);
  if (bytes < kHugePage) return Buffer(static_cast<double*>(std::malloc(bytes)));
  void* p = std::aligned_alloc(kHugePage, bytes);
  if (p) adviseHugePages(p, bytes);
  return Buffer(static_cast<double*>(p));
}

class BufferPool {
 public:
  explicit BufferPool(std::size_t size) : size_(size) {}
  Buffer take() {
    {
      std::lock_guard lock(mutex_);
      if (!free_.empty()) {
        Buffer b = std::move(free_.back());
        free_.pop_back();
        return b;
      }
    }
    Buffer b = allocateBuffer(size_);
    if (!b) throw std::bad_alloc();
    return b;
  }
  void give(Buffer b) {
    if (!b) return;
    std::lock_guard lock(mutex_);
    free_.push_back(std::move(b));
  }

 private:
  std::size_t size_;
  std::mutex mutex_;
  std::vector<Buffer> free_;
};

// Key table memory. Holding every key of every channel (keys × vertices doubles, twice that
// with slopes) is simplest, but the heavy benchmark description (6 channels × 8 keys) on 1M
// vertices would hold 384 MB (768 MB with slopes). A frame reads at most two keys per
// channel and a sequence walks through the keys in order, so when all of them do not fit in
// the budget the cache keeps only the most recently used tables: up to three per channel (the
// pair a frame blends and the next, for frames evaluated in parallel), each built on first
// use. In frame order every key is still computed exactly once; out of order (chunks, frames
// far apart) an evicted table is rebuilt, which costs time, never a different result. Tables
// in use stay alive through their shared_ptr, so eviction is safe while other threads read.
class TableCache {
 public:
  // |capacity| tables of |size| doubles each (twice that with slopes).
  TableCache(std::size_t capacity, std::size_t size)
      : capacity_(capacity), pool_(std::make_shared<BufferPool>(size)) {
    entries_.reserve(capacity + 1);
  }

  // A table's buffer, to fill whole.
  Buffer buffer() { return pool_->take(); }

  // The table of |key| of |channel|, built by |build| when it is not held. Concurrent callers
  // asking for the same table wait for one build.
  template <class Build>
  std::shared_ptr<const KeyTable> get(int channel, int key, const Build& build) {
    std::shared_ptr<Slot> slot;
    {
      std::lock_guard lock(mutex_);
      ++clock_;
      for (Entry& e : entries_) {
        if (e.channel == channel && e.key == key) {
          e.used = clock_;
          slot = e.slot;
          break;
        }
      }
      if (!slot) {
        if (entries_.size() >= capacity_) {
          auto oldest =
              std::min_element(entries_.begin(), entries_.end(),
                               [](const Entry& a, const Entry& b) { return a.used < b.used; });
          entries_.erase(oldest);
        }
        slot = std::make_shared<Slot>(pool_);
        entries_.push_back({channel, key, slot, clock_});
      }
    }
    std::call_once(slot->once, [&] {
      build(slot->table);
      built_.fetch_add(1, std::memory_order_relaxed);
    });
    return std::shared_ptr<const KeyTable>(slot, &slot->table);
  }

  std::size_t built() const { return built_.load(std::memory_order_relaxed); }

 private:
  struct Slot {
    explicit Slot(std::shared_ptr<BufferPool> p) : pool(std::move(p)) {}
    ~Slot() {
      pool->give(std::move(table.value));
      pool->give(std::move(table.slope));
    }
    Slot(const Slot&) = delete;
    Slot& operator=(const Slot&) = delete;
    std::shared_ptr<BufferPool> pool;  // outlives the cache while a frame holds the table
    std::once_flag once;
    KeyTable table;
  };
  struct Entry {
    int channel, key;
    std::shared_ptr<Slot> slot;
    std::uint64_t used;
  };
  std::size_t capacity_;
  std::shared_ptr<BufferPool> pool_;
  std::mutex mutex_;
  std::vector<Entry> entries_;
  std::uint64_t clock_ = 0;
  std::atomic<std::size_t> built_{0};
};

// Vertices per task when a frame is split over threads: large enough that scheduling costs
// nothing, small enough to balance two cores.
constexpr std::size_t kGrain = 4096;

}  // namespace

struct Deformer::Impl {
  std::unique_ptr<TableCache> cache;  // null: curves evaluated on the fly
  // The parameter solve t(s) at every vertex for a points curve, shared by all the key curves
  // that have its solve (FactorCurve::sharesParameter: the heavy description's keys differ in
  // values, a few abscissa patterns recur), so that their tables skip the solve. Built when a
  // table first needs it, held for the Deformer's life (8 bytes a vertex, within the budget).
  struct Solved {
    int coord = 0;
    const FactorCurve* curve = nullptr;
    std::once_flag once;
    Buffer t;  // per vertex
  };
  std::vector<std::unique_ptr<Solved>> solved;
  std::vector<std::vector<int>> key_solved;  // [channel][key]: index into |solved|, or -1
  // A first deformer with a lattice: each vertex's basis (null: computed on the fly).
  std::unique_ptr<LatticeWeights> lattice;
  // Thread arenas for splitting a frame's vertices and a table's; null for one thread.
  std::unique_ptr<tbb::task_arena> frame_arena, table_arena;

  // Runs body(begin, end) over [0, n), split over |arena|'s threads when there is one.
  template <class Body>
  static void forRange(tbb::task_arena* arena, std::size_t n, const Body& body) {
    if (!arena || n < 2 * kGrain) {
      body(std::size_t{0}, n);
      return;
    }
    // isolate: a thread waiting here runs only these tasks, never another frame's, so a
    // table build inside std::call_once cannot be re-entered by the same thread.
    arena->execute([&] {
      tbb::this_task_arena::isolate([&] {
        tbb::parallel_for(
            tbb::blocked_range<std::size_t>(0, n, kGrain),
            [&](const tbb::blocked_range<std::size_t>& r) { body(r.begin(), r.end()); });
      });
    });
  }
};

struct Deformer::FramePlan {
  struct Source {
    int slot = 0, channel = 0;
    KeyBlend blend;
    bool direct = false;  // read from the curves per vertex (a travelling channel)
    const double* v[KeyBlend::kMaxTerms] = {};
    const double* sl[KeyBlend::kMaxTerms] = {};
  };
  bool tables = false;
  int count = 0;
  // The vector kernel for this frame's positions, when it covers it (null: scalar).
  LaneKernel lanes = nullptr;
  LaneFrame lane_frame;
  StageFrame first;  // the first deformer at this frame, for its steps after the combine
  Source sources[kTargetCount];
  std::shared_ptr<const KeyTable> held[KeyBlend::kMaxTerms * kTargetCount];  // the tables read
};

Deformer::Deformer(const Animation& anim, std::span<const Vec3> rest,
                   const DeformerOptions& options, Diagnostics& diag)
    : anim_(anim),
      rest_(rest),
      jacobians_(options.jacobians),
      kernel_(resolveKernel(options.kernel)),
      impl_(std::make_unique<Impl>()) {
  for (const DeformerSpec& spec : anim.deformers) stages_.push_back(makeStage(spec, rest, &diag));
  const Stage& first = stages_.front();
  std::size_t keys = 0, need = 0, want = 0;
  for (int s = 0; s < kTargetCount; ++s) {
    if (!first.active[s]) continue;
    const Channel& ch = first.spec->channels[first.slot_channel[s]];
    if (ch.travels()) continue;  // read from the curves at each frame, no tables
    const std::size_t k = ch.keys.size();
    // A frame blends two keys (four for smooth ones); the next one is wanted too. Frames in
    // order, n at a time, cross at most n - 1 keys between them.
    const std::size_t terms = ch.interpolation == Interpolation::Smooth ? 4 : 2;
    const std::size_t more = options.in_order_frames > 0 ? options.in_order_frames - 1 : 1;
    keys += k;
    need += std::min(k, terms);
    want += std::min(k, terms + more);
  }
  combine_ = makeCombinePlan(first.map, first.active);

  // TBB allows arenas of at most its default concurrency (the cores this process may use) and
  // prints a warning on stderr for a larger one: ask for no more (the bytes do not depend on it).
  const int allowed = std::max(1, tbb::info::default_concurrency());
  const int threads = std::clamp(options.threads, 1, allowed);
  const int table_threads =
      std::clamp(options.table_threads > 0 ? options.table_threads : threads, 1, allowed);
  if (threads > 1) impl_->frame_arena = std::make_unique<tbb::task_arena>(threads);
  if (table_threads > 1) impl_->table_arena = std::make_unique<tbb::task_arena>(table_threads);
  // Each vertex's own doubles, split over the table threads, into memory on huge pages (a
  // 4 KB fault per page of these arrays cost more than computing them).
  local_rest_ = rest;
  if (!first.spec->space.identity) {
    sizeOnHugePages(local_rest_storage_, rest.size());
    Impl::forRange(impl_->table_arena.get(), rest.size(), [&](std::size_t b, std::size_t e) {
      for (std::size_t i = b; i < e; ++i)
        local_rest_storage_[i] = first.spec->space.toLocal(rest[i]);
    });
    local_rest_ = local_rest_storage_;
  }
  sizeOnHugePages(coords_, rest.size());
  Impl::forRange(impl_->table_arena.get(), rest.size(), [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) coords_[i] = first.map.normalise(local_rest_[i]);
  });

  if (first.spec->lattice) {
    // Its curves act on the control points only; the vertices need just their weights, when
    // they fit in the budget (the same doubles are computed on the fly otherwise).
    const LatticeSpec& lattice = *first.spec->lattice;
    // Bernstein positions alone need none (bernsteinDisplacements computes them on the spot).
    const bool needs_weights =
        jacobians_ || lattice.interpolation != LatticeInterpolation::Bernstein;
    if (needs_weights &&
        LatticeWeights::bytes(lattice, coords_.size(), jacobians_) <= options.table_budget) {
      impl_->lattice = std::make_unique<LatticeWeights>(lattice, coords_, jacobians_);
      Impl::forRange(impl_->table_arena.get(), coords_.size(),
                     [&](std::size_t b, std::size_t e) { impl_->lattice->fill(coords_, b, e); });
    }
    return;
  }
  const std::size_t per_key = bufferBytes(rest.size()) * (jacobians_ ? 2 : 1);
  if (keys == 0 || per_key == 0) return;
  std::size_t budget = options.table_budget;
  const std::size_t solved_bytes = shareSolves() * bufferBytes(rest.size());
  if (solved_bytes > 0) {
    // Shared solves only while a frame's tables still fit beside them.
    if (solved_bytes < budget && (budget - solved_bytes) / per_key >= need) {
      budget -= solved_bytes;
    } else {
      impl_->solved.clear();
      impl_->key_solved.clear();
    }
  }
  const std::size_t fit = budget / per_key;
  if (keys <= fit && (options.in_order_frames == 0 || keys <= want))
    impl_->cache = std::make_unique<TableCache>(keys, rest.size());
  else if (need <= fit)
    impl_->cache = std::make_unique<TableCache>(std::max(need, std::min(want, fit)), rest.size());
  // else: not even one frame's tables fit; evaluate the curves on the fly.
}

std::size_t Deformer::shareSolves() {
  const Stage& first = stages_.front();
  const auto& channels = first.spec->channels;
  std::vector<std::unique_ptr<Impl::Solved>> groups;
  std::vector<int> members;
  std::vector<std::vector<int>> key_group(channels.size());
  for (int s = 0; s < kTargetCount; ++s) {
    if (!first.active[s]) continue;
    const int c = first.slot_channel[s];
    const Channel& ch = channels[c];
    if (ch.travels()) continue;
    key_group[c].assign(ch.keys.size(), -1);
    for (std::size_t k = 0; k < ch.keys.size(); ++k) {
      const FactorCurve& curve = ch.keys[k].curve;
      if (!curve.isPointsForm()) continue;
      std::size_t g = 0;
      while (g < groups.size() &&
             !(groups[g]->coord == ch.target.coord && groups[g]->curve->sharesParameter(curve)))
        ++g;
      if (g == groups.size()) {
        groups.push_back(std::make_unique<Impl::Solved>());
        groups.back()->coord = ch.target.coord;
        groups.back()->curve = &curve;
        members.push_back(0);
      }
      key_group[c][k] = static_cast<int>(g);
      ++members[g];
    }
  }
  // A solve that serves one key saves nothing: that key's table solves as before.
  std::vector<int> index(groups.size(), -1);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    if (members[g] < 2) continue;
    index[g] = static_cast<int>(impl_->solved.size());
    impl_->solved.push_back(std::move(groups[g]));
  }
  for (std::vector<int>& keys : key_group)
    for (int& g : keys)
      if (g >= 0) g = index[static_cast<std::size_t>(g)];
  impl_->key_solved = std::move(key_group);
  return impl_->solved.size();
}

Deformer::~Deformer() = default;
Deformer::Deformer(Deformer&&) noexcept = default;

const double* Deformer::solvedParameters(int g) const {
  Impl::Solved& solved = *impl_->solved[static_cast<std::size_t>(g)];
  std::call_once(solved.once, [&] {
    solved.t = allocateBuffer(coords_.size());
    if (!solved.t) throw std::bad_alloc();
    const double* s = reinterpret_cast<const double*>(coords_.data()) + solved.coord;
    const int lanes = kernelLanes(kernel_);
    Impl::forRange(impl_->table_arena.get(), coords_.size(), [&](std::size_t b, std::size_t e) {
      solved.curve->solveParameters(s + 3 * b, 3, std::span(solved.t.get() + b, e - b), lanes);
    });
  });
  return solved.t.get();
}

std::size_t Deformer::sharedSolves() const {
  return impl_->solved.size();
}

bool Deformer::usesTables() const {
  return impl_->cache != nullptr;
}

std::size_t Deformer::tablesBuilt() const {
  return impl_->cache ? impl_->cache->built() : 0;
}

void Deformer::planFrame(double frame, bool jacobians, FramePlan& plan) const {
  const Stage& first = stages_.front();
  plan.tables = impl_->cache != nullptr;
  plan.count = 0;
  if (first.spec->lattice) {
    plan.first = planStageFrame(first, anim_.frames, frame, nullptr);
    return;
  }
  if (first.after_combine) plan.first = planStageFrame(first, anim_.frames, frame, nullptr);
  int held = 0;
  for (int s = 0; s < kTargetCount; ++s) {
    const int c = first.slot_channel[s];
    if (c < 0) continue;
    const Channel& ch = first.spec->channels[c];
    FramePlan::Source& src = plan.sources[plan.count++];
    src.slot = s;
    src.channel = c;
    src.blend = keyBlendAt(ch, frame, anim_.frames);
    // An offset or an extension moves where the curves are read at each frame: a key table
    // (the curve at each vertex's fixed coordinate) does not apply. This costs a curve
    // evaluation per vertex, key term and frame.
    src.direct = ch.travels();
    if (!plan.tables || src.direct) continue;
    // The exact curve evaluation (and parameter solve, for points curves) happens here, once
    // per key and vertex, split over the threads.
    const auto table = [&](int k) {
      auto t = impl_->cache->get(c, k, [&](KeyTable& out) {
        const FactorCurve& curve = ch.keys[k].curve;
        const int coord = ch.target.coord;
        out.value = impl_->cache->buffer();
        if (jacobians_) out.slope = impl_->cache->buffer();
        const auto& key_solved = impl_->key_solved;
        const int g = static_cast<std::size_t>(c) < key_solved.size() &&
                              static_cast<std::size_t>(k) < key_solved[c].size()
                          ? key_solved[c][k]
                          : -1;
        if (g >= 0) {
          // evaluate() from the shared solve: the same t, so the same doubles.
          const double* ts = solvedParameters(g);
          Impl::forRange(impl_->table_arena.get(), coords_.size(),
                         [&](std::size_t b, std::size_t e) {
                           curve.valuesAtParameters(std::span(ts + b, e - b),
                                                    std::span(out.value.get() + b, e - b));
                           if (!jacobians_) return;
                           for (std::size_t i = b; i < e; ++i)
                             out.slope[i] = curve.evaluateSolved(coords_[i][coord], ts[i]).slope;
                         });
          return;
        }
        if (!jacobians_) {
          // Values alone: the solve in lanes where the kernel path has them (the same doubles).
          const double* at = reinterpret_cast<const double*>(coords_.data()) + coord;
          const int lanes = kernelLanes(kernel_);
          Impl::forRange(
              impl_->table_arena.get(), coords_.size(), [&](std::size_t b, std::size_t e) {
                curve.valuesAt(at + 3 * b, 3, std::span(out.value.get() + b, e - b), lanes);
              });
          return;
        }
        Impl::forRange(impl_->table_arena.get(), coords_.size(), [&](std::size_t b, std::size_t e) {
          for (std::size_t i = b; i < e; ++i) {
            const CurveSample cs = curve.evaluate(coords_[i][coord]);
            out.value[i] = cs.value;
            if (jacobians_) out.slope[i] = cs.slope;
          }
        });
      });
      plan.held[held++] = t;
      return t.get();
    };
    for (int i = 0; i < src.blend.count; ++i) {
      const KeyTable* t = table(src.blend.key[i]);
      src.v[i] = t->value.get();
      src.sl[i] = jacobians ? t->slope.get() : nullptr;
    }
  }
  if (!jacobians) planLanes(plan);
}

bool Deformer::vectorised(double frame) const {
  FramePlan plan;
  planFrame(frame, false, plan);
  return plan.lanes != nullptr;
}

void Deformer::planLanes(FramePlan& plan) const {
  // The vector kernel covers a frame read wholly from key tables whose rotation has one turning
  // axis or none: the light and T/S-only descriptions. The rest stays scalar.
  const LaneKernel lanes = laneKernel(kernel_);
  if (!lanes || (!plan.tables && plan.count > 0) ||
      !(combine_.single_turn >= 0 || combine_.all_constant))
    return;
  LaneFrame& lf = plan.lane_frame;
  VertexFactors reset;
  reset.reset();
  for (int s = 0; s < kTargetCount; ++s) lf.consts[s] = reset.value[s];
  lf.count = plan.count;
  for (int j = 0; j < plan.count; ++j) {
    const FramePlan::Source& src = plan.sources[j];
    if (src.direct || src.blend.count < 1 || src.blend.count > KeyBlend::kMaxTerms) return;
    LaneFrame::Source& ls = lf.sources[j];
    ls.slot = src.slot;
    ls.terms = src.blend.count;
    ls.bias = src.blend.bias;
    for (int t = 0; t < KeyBlend::kMaxTerms; ++t) {
      ls.weight[t] = src.blend.weight[t];
      ls.table[t] = t < ls.terms ? src.v[t] : nullptr;
    }
  }
  const DomainMap& map = stages_.front().map;
  for (int a = 0; a < 3; ++a) lf.pivot[a] = map.pivot[a];
  lf.angle_scale = map.angle_scale;
  const auto flat = [](const Mat3& m, double* out) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) out[3 * i + j] = m.m[i][j];
  };
  lf.step = combine_.single_turn;
  lf.axis = lf.step >= 0 ? map.rotation_order[lf.step] : 0;
  for (int k = 0; k < 3; ++k) flat(combine_.factor[k], lf.factor[k]);
  flat(combine_.f10, lf.f10);
  flat(combine_.rot, lf.rot);
  plan.lanes = lanes;
}

// Vertices whose factors are gathered before they are combined in one batch: the batch's
// factors (432 bytes a vertex) stay in the L1 cache.
constexpr std::size_t kBatch = 32;

// The hot loop: flat arrays, no allocation, no virtual call. Each vertex sets the same slots
// with the same expressions as deformPoint, so the results are the same doubles.
template <bool kJacobian>
void Deformer::run(const FramePlan& plan, std::size_t begin, std::size_t end, Vec3* positions,
                   Mat3* jacobians) const {
  const Stage& first = stages_.front();
  if (first.spec->lattice) {
    // The lattice's displacement at each vertex, as latticeLocal computes it.
    const LatticeSpec& lattice = *first.spec->lattice;
    const std::span<const Vec3> delta = plan.first.lattice_delta;
    const Vec3 inv_extent = plan.first.map.inv_extent;
    if (!kJacobian && lattice.interpolation == LatticeInterpolation::Bernstein) {
      // Several vertices at a time, their weights computed on the spot (no table to read).
      const std::span<Vec3> d(positions, end - begin);
      bernsteinDisplacements(lattice, delta, std::span(coords_).subspan(begin, end - begin), d,
                             kernel_);
      for (std::size_t i = begin; i < end; ++i)
        positions[i - begin] = stageToWorld(first, local_rest_[i] + d[i - begin], nullptr);
      return;
    }
    for (std::size_t i = begin; i < end; ++i) {
      Mat3* J = kJacobian ? jacobians + (i - begin) : nullptr;
      const Vec3 d =
          impl_->lattice
              ? latticeDisplacement(lattice.points, delta, impl_->lattice->at(i), inv_extent, J)
              : latticeDisplacementAt(lattice, delta, coords_[i], inv_extent, J);
      positions[i - begin] = stageToWorld(first, local_rest_[i] + d, J);
    }
    return;
  }
  if constexpr (!kJacobian) {
    if (plan.lanes) {
      // Whole groups of lanes by the vector kernel, the few left over by the scalar loop below.
      const std::size_t lanes = static_cast<std::size_t>(kernelLanes(kernel_));
      const std::size_t n = (end - begin) / lanes * lanes;
      static_assert(sizeof(Vec3) == 3 * sizeof(double));
      plan.lanes(plan.lane_frame, reinterpret_cast<const double*>(local_rest_.data()), begin, n,
                 reinterpret_cast<double*>(positions));
      if (first.after_combine) {
        for (std::size_t k = 0; k < n; ++k) {
          const std::size_t i = begin + k;
          positions[k] =
              finishStage(first, plan.first, local_rest_[i], coords_[i], positions[k], nullptr);
          positions[k] = stageToWorld(first, positions[k], nullptr);
        }
      }
      begin += n;
      positions += n;
    }
  }
  VertexFactors f[kBatch];
  for (VertexFactors& v : f) v.reset();  // inactive slots keep these values
  const int count = plan.count;
  for (std::size_t b = begin; b < end; b += kBatch) {
    const std::size_t n = std::min(kBatch, end - b);
    for (int j = 0; j < count; ++j) {
      const FramePlan::Source& s = plan.sources[j];
      const KeyBlend& kb = s.blend;
      const int slot = s.slot;
      // The sums are blendTerms' (key_blend.h), term by term, so the doubles are the same.
      const double* w = kb.weight;
      if (!plan.tables || s.direct) {
        const Channel& ch = first.spec->channels[s.channel];
        for (std::size_t k = 0; k < n; ++k) {
          const CurveSample cs = sampleChannel(ch, kb, coords_[b + k][ch.target.coord]);
          f[k].value[slot] = cs.value;
          f[k].slope[slot] = cs.slope;
        }
        continue;  // sampleChannel added the bias
      } else if (kb.count == 1) {
        for (std::size_t k = 0; k < n; ++k) {
          f[k].value[slot] = w[0] * s.v[0][b + k];
          if constexpr (kJacobian) f[k].slope[slot] = w[0] * s.sl[0][b + k];
        }
      } else if (kb.count == 2) {
        for (std::size_t k = 0; k < n; ++k) {
          f[k].value[slot] = w[0] * s.v[0][b + k] + w[1] * s.v[1][b + k];
          if constexpr (kJacobian) f[k].slope[slot] = w[0] * s.sl[0][b + k] + w[1] * s.sl[1][b + k];
        }
      } else {
        const bool four = kb.count == 4;
        for (std::size_t k = 0; k < n; ++k) {
          double v = w[0] * s.v[0][b + k] + w[1] * s.v[1][b + k];
          v = v + w[2] * s.v[2][b + k];
          if (four) v = v + w[3] * s.v[3][b + k];
          f[k].value[slot] = v;
          if constexpr (kJacobian) {
            double d = w[0] * s.sl[0][b + k] + w[1] * s.sl[1][b + k];
            d = d + w[2] * s.sl[2][b + k];
            if (four) d = d + w[3] * s.sl[3][b + k];
            f[k].slope[slot] = d;
          }
        }
      }
      if (kb.bias != 0.0)
        for (std::size_t k = 0; k < n; ++k) f[k].value[slot] = kb.bias + f[k].value[slot];
    }
    Vec3* out = positions + (b - begin);
    Mat3* jac = kJacobian ? jacobians + (b - begin) : nullptr;
    deformVerticesPlanned(combine_, first.map, local_rest_.data() + b, f, n, out, jac);
    if (!first.after_combine) continue;
    for (std::size_t k = 0; k < n; ++k) {
      Mat3* J = kJacobian ? jac + k : nullptr;
      out[k] = finishStage(first, plan.first, local_rest_[b + k], coords_[b + k], out[k], J);
      out[k] = stageToWorld(first, out[k], J);
    }
  }
}

void Deformer::runLaterStages(double frame, std::span<Vec3> positions, std::span<Mat3> jacobians,
                              std::vector<Box>* boxes) const {
  if (boxes) boxes->assign(stages_.size(), Box{});
  for (std::size_t k = 1; k < stages_.size(); ++k) {
    const Stage& stage = stages_[k];
    Box box;
    if (stage.spec->domain_from_input) box = localBoundingBox(stage.spec->space, positions);
    if (boxes) (*boxes)[k] = box;
    const StageFrame plan = planStageFrame(stage, anim_.frames, frame, &box);
    Impl::forRange(impl_->frame_arena.get(), positions.size(), [&](std::size_t b, std::size_t e) {
      stageRange(stage, plan, positions.subspan(b, e - b),
                 jacobians.empty() ? jacobians : jacobians.subspan(b, e - b));
    });
  }
}

void Deformer::evaluate(double frame, std::span<Vec3> positions, std::span<Mat3> jacobians) const {
  assert(positions.size() == rest_.size());
  assert(jacobians.empty() || (jacobians_ && jacobians.size() == rest_.size()));
  FramePlan plan;
  planFrame(frame, !jacobians.empty(), plan);
  Impl::forRange(impl_->frame_arena.get(), rest_.size(), [&](std::size_t b, std::size_t e) {
    if (jacobians.empty())
      run<false>(plan, b, e, positions.data() + b, nullptr);
    else
      run<true>(plan, b, e, positions.data() + b, jacobians.data() + b);
  });
  runLaterStages(frame, positions, jacobians, nullptr);
}

void Deformer::evaluateRange(double frame, std::size_t begin, std::size_t end,
                             std::span<Vec3> positions, std::span<Mat3> jacobians) const {
  assert(begin <= end && end <= rest_.size() && positions.size() == end - begin);
  assert(jacobians.empty() || (jacobians_ && jacobians.size() == end - begin));
  FramePlan plan;
  planFrame(frame, !jacobians.empty(), plan);
  if (jacobians.empty())
    run<false>(plan, begin, end, positions.data(), nullptr);
  else
    run<true>(plan, begin, end, positions.data(), jacobians.data());
  if (stages_.size() == 1) return;
  // A later deformer that measures its input ("domain": "input") measures the whole frame's.
  const std::vector<Box> boxes = inputBoxes(frame);
  for (std::size_t k = 1; k < stages_.size(); ++k)
    stageRange(stages_[k], stageFrame(k, frame, boxes), positions, jacobians);
}

std::vector<Box> Deformer::inputBoxes(double frame) const {
  // A deformer that measures its input ("domain": "input") needs the whole mesh's positions.
  std::vector<Box> boxes;
  if (std::any_of(stages_.begin() + 1, stages_.end(),
                  [](const Stage& s) { return s.spec->domain_from_input; })) {
    std::vector<Vec3> all(rest_.size());
    FramePlan plan;
    planFrame(frame, false, plan);
    Impl::forRange(impl_->frame_arena.get(), rest_.size(), [&](std::size_t b, std::size_t e) {
      run<false>(plan, b, e, all.data() + b, nullptr);
    });
    runLaterStages(frame, all, {}, &boxes);
  }
  return boxes;
}

StageFrame Deformer::stageFrame(std::size_t k, double frame, const std::vector<Box>& boxes) const {
  return planStageFrame(stages_[k], anim_.frames, frame,
                        k > 0 && k < boxes.size() ? &boxes[k] : nullptr);
}

std::vector<DomainMap> Deformer::domainMaps(double frame) const {
  const std::vector<Box> boxes = inputBoxes(frame);
  std::vector<DomainMap> maps;
  for (std::size_t k = 0; k < stages_.size(); ++k) maps.push_back(stageFrame(k, frame, boxes).map);
  return maps;
}

Vec3 Deformer::deformPoint(double frame, Vec3 p, Mat3* jacobian) const {
  const std::vector<Box> boxes = inputBoxes(frame);
  for (std::size_t k = 0; k < stages_.size(); ++k)
    p = stagePoint(stages_[k], stageFrame(k, frame, boxes), p, jacobian, k > 0);
  return p;
}

}  // namespace fcd
