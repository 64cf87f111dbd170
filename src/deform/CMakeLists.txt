# The deformation: domain, factor curves combined, normals.
add_library(fcd_deform STATIC
  bend.cpp
  combine.cpp
  deformer.cpp
  domain.cpp
  lattice.cpp
  lattice_avx2.cpp
  normals.cpp
  stage.cpp
)
target_include_directories(fcd_deform PUBLIC ${PROJECT_SOURCE_DIR}/src ${FCD_GENERATED_DIR})
target_link_libraries(fcd_deform
  PUBLIC fcd_flags fcd_anim fcd_mesh fcd_core
  PRIVATE TBB::tbb)
# Copies of hot loops for AVX2, chosen at run time (never -march=native): AVX2 without FMA, so
# that they compute the same doubles as the SSE2 baseline.
set_source_files_properties(lattice_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mno-fma")
