#include "deform/kernel_simd.h"

#include <string>

#include "core/error.h"
#include "core/trig.h"

namespace fcd {

namespace kernel_detail {

void scalarSinCos(double x, double* s, double* c) {
  const SinCos sc = sinCos(x);
  *s = sc.sin;
  *c = sc.cos;
}

}  // namespace kernel_detail

namespace {

bool cpuHasAvx2() {
#if defined(__x86_64__) || defined(__i386__)
  return __builtin_cpu_supports("avx2");
#else
  return false;
#endif
}

}  // namespace

bool kernelAvailable(KernelPath path) {
  switch (path) {
    case KernelPath::automatic:
    case KernelPath::scalar:
      return true;
    case KernelPath::sse2:
      return FCD_KERNEL_SSE2 != 0;
    case KernelPath::avx2:
      return FCD_KERNEL_AVX2 != 0 && cpuHasAvx2();
  }
  return false;
}

KernelPath resolveKernel(KernelPath requested) {
  if (requested == KernelPath::automatic) {
    if (kernelAvailable(KernelPath::avx2)) return KernelPath::avx2;
    if (kernelAvailable(KernelPath::sse2)) return KernelPath::sse2;
    return KernelPath::scalar;
  }
  if (!kernelAvailable(requested))
    throw Error(ErrorKind::Usage, "",
                std::string("the ") + kernelName(requested) +
                    " kernel is not available on this machine or build");
  return requested;
}

const char* kernelName(KernelPath path) {
  switch (path) {
    case KernelPath::automatic:
      return "auto";
    case KernelPath::scalar:
      return "scalar";
    case KernelPath::sse2:
      return "sse2";
    case KernelPath::avx2:
      return "avx2";
  }
  return "?";
}

KernelPath parseKernelName(std::string_view name) {
  for (KernelPath p :
       {KernelPath::automatic, KernelPath::scalar, KernelPath::sse2, KernelPath::avx2})
    if (name == kernelName(p)) return p;
  throw Error(ErrorKind::Usage, "",
              "kernel must be scalar, sse2, avx2 or auto, not \"" + std::string(name) + "\"");
}

int kernelLanes(KernelPath path) {
  return path == KernelPath::sse2 ? 2 : path == KernelPath::avx2 ? 4 : 1;
}

LaneKernel laneKernel(KernelPath path) {
#if FCD_KERNEL_SSE2
  if (path == KernelPath::sse2) return kernel_detail::deformLanesSse2;
#endif
#if FCD_KERNEL_AVX2
  if (path == KernelPath::avx2 && cpuHasAvx2()) return kernel_detail::deformLanesAvx2;
#endif
  (void)path;
  return nullptr;
}

LaneSinCos laneSinCos(KernelPath path) {
#if FCD_KERNEL_SSE2
  if (path == KernelPath::sse2) return kernel_detail::sinCosLanesSse2;
#endif
#if FCD_KERNEL_AVX2
  if (path == KernelPath::avx2 && cpuHasAvx2()) return kernel_detail::sinCosLanesAvx2;
#endif
  (void)path;
  return nullptr;
}

}  // namespace fcd
