// The vector kernels: the light frame (key tables blended, one turning axis or none, no
// Jacobians) computed several vertices at a time, with the very operations of the scalar path in
// the same order (no contraction), so that every path gives the same doubles as deformPoint.
// SSE2 (2 lanes) is the x86-64 baseline; AVX2 (4 lanes, compiled with -mavx2 alone, no FMA)
// is chosen at run time when the CPU has it. Anything else stays on the scalar kernel.
#pragma once

#include <cstddef>
#include <string_view>

namespace fcd {

enum class KernelPath { automatic, scalar, sse2, avx2 };

// Whether |path| was built in and the CPU runs it (automatic and scalar always).
bool kernelAvailable(KernelPath path);
// The path to run for a request: automatic → the widest available. Throws fcd::Error (Usage)
// for an unavailable one.
KernelPath resolveKernel(KernelPath requested);
const char* kernelName(KernelPath path);
// "scalar", "sse2", "avx2" or "auto"; throws fcd::Error (Usage) for anything else.
KernelPath parseKernelName(std::string_view name);
// Vertices a call of the path computes at once (1 for scalar and automatic).
int kernelLanes(KernelPath path);

// One frame of the light kernel as plain data (the kernel files include nothing of the rest of
// the library, so that no inline function is compiled there with other instructions).
// Slot s (Target::index()) holds consts[s] unless a source sets it: the blend of its tables,
// Σ weight[t]·table[t][i] term by term, then bias + value when bias ≠ 0.
struct LaneFrame {
  struct Source {
    int slot = 0, terms = 1;
    double weight[4] = {0, 0, 0, 0};
    double bias = 0.0;
    const double* table[4] = {nullptr, nullptr, nullptr, nullptr};
  };
  int count = 0;
  Source sources[27];
  double consts[27] = {};
  double pivot[3] = {0, 0, 0};
  double angle_scale = 1.0;
  // The turning application step and its axis, or step = -1 when no axis turns and |rot| is R.
  int step = -1, axis = 0;
  double factor[3][9] = {};  // row-major constant factor of each step (unused for |step|)
  double f10[9] = {};        // F1 F0, when steps 0 and 1 are both constant
  double rot[9] = {};
};

using LaneKernel = void (*)(const LaneFrame& frame, const double* rest, std::size_t begin,
                            std::size_t n, double* out);
using LaneSinCos = void (*)(const double* x, std::size_t n, double* s, double* c);

// deformVerticesPlanned's one-turn (or no-turn) path for vertices [begin, begin + n) of |rest|
// (x, y, z each), into out[0, 3n); |n| must be a multiple of the path's lanes.
LaneKernel laneKernel(KernelPath path);
// sinCos (core/trig.h) of x[0, n) lane by lane, any n; for tests.
LaneSinCos laneSinCos(KernelPath path);

namespace kernel_detail {
// Out of line, compiled without -mavx2: the kernels' fallback for lanes sinCos's reduction
// does not cover.
void scalarSinCos(double x, double* s, double* c);
void deformLanesSse2(const LaneFrame&, const double*, std::size_t, std::size_t, double*);
void sinCosLanesSse2(const double*, std::size_t, double*, double*);
void deformLanesAvx2(const LaneFrame&, const double*, std::size_t, std::size_t, double*);
void sinCosLanesAvx2(const double*, std::size_t, double*, double*);
}  // namespace kernel_detail

}  // namespace fcd
