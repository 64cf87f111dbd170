# A deform job: plan, output targets, the frame loop.
add_library(fcd_job STATIC
  deform_job.cpp
  frame_files_target.cpp
  frame_loop.cpp
  material_libraries.cpp
  output_checks.cpp
  output_names.cpp
  output_target.cpp
  plan.cpp
  point_cache_target.cpp
  stdout_target.cpp
  verify.cpp
  whole_file_target.cpp
)
target_include_directories(fcd_job PUBLIC ${PROJECT_SOURCE_DIR}/src ${FCD_GENERATED_DIR})
target_link_libraries(fcd_job
  PUBLIC fcd_flags fcd_deform fcd_io fcd_record fcd_anim fcd_mesh fcd_fsys fcd_core
  PRIVATE TBB::tbb Threads::Threads)
