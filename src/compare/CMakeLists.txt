# Comparing meshes, frame folders, manifests and point caches.
add_library(fcd_compare STATIC
  compare.cpp
)
target_include_directories(fcd_compare PUBLIC ${PROJECT_SOURCE_DIR}/src ${FCD_GENERATED_DIR})
target_link_libraries(fcd_compare
  PUBLIC fcd_flags fcd_io fcd_record fcd_mesh fcd_fsys fcd_core)
