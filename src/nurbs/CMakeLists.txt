# NURBS bases, knot vectors and factor curves.
add_library(fcd_nurbs STATIC
  basis.cpp
  factor_curve.cpp
  knots.cpp
  solve_lanes.cpp
)
target_include_directories(fcd_nurbs PUBLIC ${PROJECT_SOURCE_DIR}/src ${FCD_GENERATED_DIR})
target_link_libraries(fcd_nurbs
  PUBLIC fcd_flags fcd_core)

# The parameter solve in lanes (solve_lanes.h), x86-64 only: SSE2 is the baseline; the AVX2 file
# alone is compiled with -mavx2 (not -mfma: no contraction) and runs only where the CPU has it.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  target_sources(fcd_nurbs PRIVATE solve_sse2.cpp solve_avx2.cpp)
  set_source_files_properties(solve_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2")
  target_compile_definitions(fcd_nurbs PRIVATE FCD_SOLVE_LANES=1)
else()
  target_compile_definitions(fcd_nurbs PRIVATE FCD_SOLVE_LANES=0)
endif()
