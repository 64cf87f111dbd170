# Pictures: curve plots and mesh previews (the only layer that links cairo).
add_library(fcd_render STATIC
  axes.cpp
  canvas.cpp
  curve_plot.cpp
  frame_list.cpp
  mesh_preview.cpp
  view.cpp
)
target_include_directories(fcd_render PUBLIC ${PROJECT_SOURCE_DIR}/src ${FCD_GENERATED_DIR})
target_link_libraries(fcd_render
  PUBLIC fcd_flags fcd_deform fcd_anim fcd_io fcd_mesh fcd_fsys fcd_core
  PUBLIC PkgConfig::CAIRO PRIVATE TBB::tbb)
