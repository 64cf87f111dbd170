# The job record on disk: manifest snapshots and their journal.
add_library(fcd_record STATIC
  journal.cpp
  manifest.cpp
)
target_include_directories(fcd_record PUBLIC ${PROJECT_SOURCE_DIR}/src ${FCD_GENERATED_DIR})
target_link_libraries(fcd_record
  PUBLIC fcd_flags fcd_fsys fcd_core
  PRIVATE nlohmann_json::nlohmann_json)
