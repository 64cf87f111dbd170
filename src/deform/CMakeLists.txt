# The deformation: domain, factor curves combined, normals.
add_library(fcd_deform STATIC
  bend.cpp
  combine.cpp
  deformer.cpp
  domain.cpp
  kernel_simd.cpp
  lattice.cpp
  normals.cpp
  stage.cpp
)
target_include_directories(fcd_deform PUBLIC ${PROJECT_SOURCE_DIR}/src ${FCD_GENERATED_DIR})
target_link_libraries(fcd_deform
  PUBLIC fcd_flags fcd_anim fcd_mesh fcd_core
  PRIVATE TBB::tbb)

# The vector kernels (kernel_simd.h), x86-64 only: SSE2 is the baseline; the AVX2 file alone is
# compiled with -mavx2 (not -mfma: the project keeps -ffp-contract=off and no contraction) and
# runs only where the CPU reports AVX2.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  target_sources(fcd_deform PRIVATE kernel_sse2.cpp kernel_avx2.cpp lattice_avx2.cpp)
  set_source_files_properties(kernel_avx2.cpp lattice_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2")
  target_compile_definitions(fcd_deform PRIVATE FCD_KERNEL_SSE2=1 FCD_KERNEL_AVX2=1)
else()
  target_compile_definitions(fcd_deform PRIVATE FCD_KERNEL_SSE2=0 FCD_KERNEL_AVX2=0)
endif()
