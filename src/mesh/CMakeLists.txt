# The mesh fcdeform deforms.
add_library(fcd_mesh STATIC
  mesh.cpp
)
target_include_directories(fcd_mesh PUBLIC ${PROJECT_SOURCE_DIR}/src ${FCD_GENERATED_DIR})
target_link_libraries(fcd_mesh
  PUBLIC fcd_flags fcd_core
  PRIVATE TBB::tbb)
