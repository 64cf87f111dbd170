# Vectors, errors, diagnostics, checksums, boxes: what every layer uses.
add_library(fcd_core STATIC
  checksum.cpp
  frame_number.cpp
  file_read.cpp
  geometry.cpp
  memory_pages.cpp
  nearest.cpp
)
target_include_directories(fcd_core PUBLIC ${PROJECT_SOURCE_DIR}/src ${FCD_GENERATED_DIR})
target_link_libraries(fcd_core
  PUBLIC fcd_flags
  PRIVATE PkgConfig::XXHASH)
