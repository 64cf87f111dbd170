# NURBS bases, knot vectors and factor curves.
add_library(fcd_nurbs STATIC
  basis.cpp
  factor_curve.cpp
  knots.cpp
)
target_include_directories(fcd_nurbs PUBLIC ${PROJECT_SOURCE_DIR}/src ${FCD_GENERATED_DIR})
target_link_libraries(fcd_nurbs
  PUBLIC fcd_flags fcd_core)
