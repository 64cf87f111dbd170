# File-system helpers: a folder opened once, atomic files, locks, temporaries.
add_library(fcd_fsys STATIC
  atomic_file.cpp
  dir.cpp
  folder_lock.cpp
  path.cpp
  shared_file.cpp
  stale_temporaries.cpp
  temp_name.cpp
)
target_include_directories(fcd_fsys PUBLIC ${PROJECT_SOURCE_DIR}/src ${FCD_GENERATED_DIR})
target_link_libraries(fcd_fsys
  PUBLIC fcd_flags fcd_core)
