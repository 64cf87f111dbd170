#include "deform/lattice.h"

#include <algorithm>
#include <cmath>

#include "anim/key_blend.h"
#include "deform/lattice_lanes.h"

namespace fcd {

int latticeSupport(LatticeInterpolation kind, int points) {
  switch (kind) {
    case LatticeInterpolation::BSpline:
      return 4;
    case LatticeInterpolation::Linear:
      return 2;
    default:
      return points;
  }
}

namespace {

// B_i^n(u) for i = 0..n by repeated degree elevation (de Casteljau's triangle): every step is a
// convex combination, so no binomial coefficient grows large.
void bernstein(int n, double u, double* b) {
  const double t = 1.0 - u;
  b[0] = 1.0;
  for (int r = 1; r <= n; ++r) {
    b[r] = u * b[r - 1];
    for (int i = r - 1; i >= 1; --i) b[i] = t * b[i] + u * b[i - 1];
    b[0] = t * b[0];
  }
}

}  // namespace

int latticeBasis(LatticeInterpolation kind, int points, double u, double* w, double* dw) {
  if (kind == LatticeInterpolation::Bernstein) {
    const int n = points - 1;
    // Outside the box the point takes the face's displacement, which does not change there.
    const bool outside = !(u >= 0.0 && u <= 1.0);
    const double c = std::clamp(u, 0.0, 1.0);
    if (!dw) {
      bernstein(n, c, w);
      return 0;
    }
    // d/du B_i^n = n (B_{i−1}^{n−1} − B_i^{n−1}), from the degree n − 1 basis.
    double lower[kMaxLatticeSupport];
    bernstein(n - 1, c, lower);
    for (int i = 0; i <= n; ++i) {
      const double left = i > 0 ? lower[i - 1] : 0.0, right = i < n ? lower[i] : 0.0;
      dw[i] = outside ? 0.0 : n * (left - right);
    }
    bernstein(n, c, w);
    return 0;
  }
  // Blender's index coordinate and its cell; far outside, every index clamps to the edge, so
  // bounding the coordinate changes nothing but keeps the floor within an int.
  const double scale = points - 1;
  const double x = std::clamp(u * scale, -4.0, scale + 4.0);
  const double cell = std::floor(x);
  const double t = x - cell;
  const int base = static_cast<int>(cell);
  if (kind == LatticeInterpolation::Linear) {
    w[0] = 1.0 - t;
    w[1] = t;
    if (dw) dw[0] = -scale, dw[1] = scale;
    return base;
  }
  // The uniform cubic B-spline on the points base − 1 .. base + 2.
  const double t2 = t * t, t3 = t2 * t, s = 1.0 - t;
  w[0] = s * s * s / 6.0;
  w[1] = (3.0 * t3 - 6.0 * t2 + 4.0) / 6.0;
  w[2] = (-3.0 * t3 + 3.0 * t2 + 3.0 * t + 1.0) / 6.0;
  w[3] = t3 / 6.0;
  if (dw) {
    dw[0] = -0.5 * s * s * scale;
    dw[1] = (1.5 * t2 - 2.0 * t) * scale;
    dw[2] = (-1.5 * t2 + t + 0.5) * scale;
    dw[3] = 0.5 * t2 * scale;
  }
  return base - 1;
}

Vec3 latticeRestPoint(const DomainMap& map, const std::array<int, 3>& points, int i, int j, int k) {
  const int idx[3] = {i, j, k};
  Vec3 p;
  for (int a = 0; a < 3; ++a)
    p[a] = map.origin[a] + (static_cast<double>(idx[a]) / (points[a] - 1)) * map.extent[a];
  return p;
}

void latticeOffsetsAt(const LatticeSpec& spec, double frame, std::vector<Vec3>& out) {
  const std::size_t n = spec.count();
  out.assign(n, Vec3{0, 0, 0});
  const auto& keys = spec.keys;
  if (keys.empty()) return;
  std::size_t k0 = 0, k1 = 0;
  double w1 = 0.0;
  if (frame >= keys.back().frame) {
    k0 = k1 = keys.size() - 1;
  } else if (frame > keys.front().frame) {
    k1 = static_cast<std::size_t>(
        std::upper_bound(keys.begin(), keys.end(), frame,
                         [](double f, const LatticeKey& k) { return f < k.frame; }) -
        keys.begin());
    k0 = k1 - 1;
    if (spec.blend == LatticeBlend::Smooth) {
      std::vector<double> frames;
      for (const LatticeKey& k : keys) frames.push_back(k.frame);
      const KeyBlend b = hermiteKeyWeights(frames, static_cast<int>(k0), frame);
      for (std::size_t i = 0; i < n; ++i) {
        Vec3 sum = b.weight[0] * keys[b.key[0]].offsets[i];
        for (int t = 1; t < b.count; ++t) sum = sum + b.weight[t] * keys[b.key[t]].offsets[i];
        out[i] = sum;
      }
      return;
    }
    if (spec.blend == LatticeBlend::Linear)
      w1 = (frame - keys[k0].frame) / (keys[k1].frame - keys[k0].frame);
  }
  const auto& a = keys[k0].offsets;
  const auto& b = keys[k1].offsets;
  // A weight of 0 gives the earlier key exactly.
  for (std::size_t i = 0; i < n; ++i) out[i] = w1 == 0.0 ? a[i] : (1.0 - w1) * a[i] + w1 * b[i];
}

namespace {

// The sum for one point; |kClamp| false when its whole support lies on the grid (always for
// Bernstein), so that the hot loop indexes directly; |kCountU| the support along u when it is
// known here (0: from |basis|), so that the innermost loop unrolls. All give the same doubles.
template <bool kJacobian, bool kClamp, int kCountU>
Vec3 displacementSum(const std::array<int, 3>& points, const Vec3* delta,
                     const LatticePointBasis& basis, Vec3 inv_extent, Mat3* jacobian) {
  const int l = points[0], m = points[1], n = points[2];
  const auto index = [](int i, int size) { return kClamp ? std::clamp(i, 0, size - 1) : i; };
  // d = Σ_k w_k Σ_j v_j Σ_i u_i δ_ijk, and the three partial sums with one factor differentiated.
  Vec3 d{0, 0, 0}, du{0, 0, 0}, dv{0, 0, 0}, dw{0, 0, 0};
  const double* wu = basis.w[0];
  const double* dwu = basis.dw[0];
  for (int c = 0; c < basis.count[2]; ++c) {
    const int k = index(basis.first[2] + c, n);
    Vec3 sv{0, 0, 0}, svu{0, 0, 0}, svv{0, 0, 0};
    for (int b = 0; b < basis.count[1]; ++b) {
      const int j = index(basis.first[1] + b, m);
      const Vec3* row = delta + (static_cast<std::size_t>(k) * m + j) * l;
      Vec3 su{0, 0, 0}, suu{0, 0, 0};
      const int count_u = kCountU > 0 ? kCountU : basis.count[0];
      for (int a = 0; a < count_u; ++a) {
        const Vec3 p = row[index(basis.first[0] + a, l)];
        su = su + wu[a] * p;
        if constexpr (kJacobian) suu = suu + dwu[a] * p;
      }
      sv = sv + basis.w[1][b] * su;
      if constexpr (kJacobian) {
        svu = svu + basis.w[1][b] * suu;
        svv = svv + basis.dw[1][b] * su;
      }
    }
    d = d + basis.w[2][c] * sv;
    if constexpr (kJacobian) {
      du = du + basis.w[2][c] * svu;
      dv = dv + basis.w[2][c] * svv;
      dw = dw + basis.dw[2][c] * sv;
    }
  }
  if constexpr (kJacobian) {
    const Vec3 col[3] = {du, dv, dw};
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        jacobian->m[r][c] = (r == c ? 1.0 : 0.0) + col[c][r] * inv_extent[c];
  }
  return d;
}

template <bool kJacobian, bool kClamp>
Vec3 displacementFor(const std::array<int, 3>& points, const Vec3* delta,
                     const LatticePointBasis& basis, Vec3 inv_extent, Mat3* jacobian) {
  switch (basis.count[0]) {
    case 2:
      return displacementSum<kJacobian, kClamp, 2>(points, delta, basis, inv_extent, jacobian);
    case 3:
      return displacementSum<kJacobian, kClamp, 3>(points, delta, basis, inv_extent, jacobian);
    case 4:
      return displacementSum<kJacobian, kClamp, 4>(points, delta, basis, inv_extent, jacobian);
    default:
      return displacementSum<kJacobian, kClamp, 0>(points, delta, basis, inv_extent, jacobian);
  }
}

}  // namespace

Vec3 latticeDisplacement(const std::array<int, 3>& points, std::span<const Vec3> delta,
                         const LatticePointBasis& basis, Vec3 inv_extent, Mat3* jacobian) {
  bool inside = true;
  for (int a = 0; a < 3; ++a)
    inside = inside && basis.first[a] >= 0 && basis.first[a] + basis.count[a] <= points[a];
  const Vec3* d = delta.data();
  if (jacobian)
    return inside ? displacementFor<true, false>(points, d, basis, inv_extent, jacobian)
                  : displacementFor<true, true>(points, d, basis, inv_extent, jacobian);
  return inside ? displacementFor<false, false>(points, d, basis, inv_extent, nullptr)
                : displacementFor<false, true>(points, d, basis, inv_extent, nullptr);
}

Vec3 latticeDisplacementAt(const LatticeSpec& spec, std::span<const Vec3> delta, Vec3 coords,
                           Vec3 inv_extent, Mat3* jacobian) {
  double w[3][kMaxLatticeSupport], dw[3][kMaxLatticeSupport];
  LatticePointBasis basis;
  for (int a = 0; a < 3; ++a) {
    basis.first[a] = latticeBasis(spec.interpolation, spec.points[a], coords[a], w[a],
                                  jacobian ? dw[a] : nullptr);
    basis.count[a] = latticeSupport(spec.interpolation, spec.points[a]);
    basis.w[a] = w[a];
    basis.dw[a] = jacobian ? dw[a] : nullptr;
  }
  return latticeDisplacement(spec.points, delta, basis, inv_extent, jacobian);
}

void bernsteinDisplacements(const LatticeSpec& spec, std::span<const Vec3> delta,
                            std::span<const Vec3> coords, std::span<Vec3> out, KernelPath path) {
  static_assert(kMaxLatticePointsPerAxis <= lattice_lanes::kMaxPoints);
  const int points[3] = {spec.points[0], spec.points[1], spec.points[2]};
  const std::size_t n = coords.size();
  std::size_t done = 0;
  switch (resolveKernel(path)) {
#if FCD_KERNEL_AVX2
    case KernelPath::avx2:
      done = lattice_lanes::bernsteinDisplacementsAvx2(points, delta.data(), coords.data(), n,
                                                       out.data());
      break;
#endif
#if FCD_KERNEL_SSE2
    case KernelPath::sse2:
      done = lattice_lanes::bernsteinDisplacements<lattice_lanes::Lanes2>(
          points, delta.data(), coords.data(), n, out.data());
      break;
#endif
    default:
      break;
  }
  for (std::size_t i = done; i < n; ++i)
    out[i] = latticeDisplacementAt(spec, delta, coords[i], Vec3{}, nullptr);
}

std::size_t LatticeWeights::bytes(const LatticeSpec& spec, std::size_t vertices, bool slopes) {
  std::size_t per = 0;
  for (int a = 0; a < 3; ++a)
    per +=
        sizeof(int) + static_cast<std::size_t>(latticeSupport(spec.interpolation, spec.points[a])) *
                          sizeof(double) * (slopes ? 2 : 1);
  return per * vertices;
}

LatticeWeights::LatticeWeights(const LatticeSpec& spec, std::span<const Vec3> coords, bool slopes)
    : kind_(spec.interpolation), points_(spec.points), slopes_(slopes) {
  for (int a = 0; a < 3; ++a) {
    count_[a] = latticeSupport(kind_, points_[a]);
    first_[a].resize(coords.size());
    w_[a].resize(coords.size() * count_[a]);
    if (slopes_) dw_[a].resize(coords.size() * count_[a]);
  }
}

void LatticeWeights::fill(std::span<const Vec3> coords, std::size_t begin, std::size_t end) {
  for (std::size_t i = begin; i < end; ++i)
    for (int a = 0; a < 3; ++a) {
      const std::size_t from = i * count_[a];
      first_[a][i] = latticeBasis(kind_, points_[a], coords[i][a], w_[a].data() + from,
                                  slopes_ ? dw_[a].data() + from : nullptr);
    }
}

LatticePointBasis LatticeWeights::at(std::size_t vertex) const {
  LatticePointBasis b;
  for (int a = 0; a < 3; ++a) {
    const std::size_t from = vertex * count_[a];
    b.first[a] = first_[a][vertex];
    b.count[a] = count_[a];
    b.w[a] = w_[a].data() + from;
    b.dw[a] = slopes_ ? dw_[a].data() + from : nullptr;
  }
  return b;
}

}  // namespace fcd
