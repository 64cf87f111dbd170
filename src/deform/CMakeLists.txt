# The deformation: domain, factor curves combined, normals.
add_library(fcd_deform STATIC
  bend.cpp
  combine.cpp
  deformer.cpp
  domain.cpp
  lattice.cpp
  normals.cpp
  stage.cpp
)
target_include_directories(fcd_deform PUBLIC ${PROJECT_SOURCE_DIR}/src ${FCD_GENERATED_DIR})
target_link_libraries(fcd_deform
  PUBLIC fcd_flags fcd_anim fcd_mesh fcd_core
  PRIVATE TBB::tbb)
