# The animation description: schema, parsing, key blending, frame ranges.
add_library(fcd_anim STATIC
  animation.cpp
  extend.cpp
  frame_spec.cpp
  json_hints.cpp
  key_blend.cpp
  motion_warnings.cpp
  space.cpp
  schema.cpp
  schema_messages.cpp
)
target_include_directories(fcd_anim PUBLIC ${PROJECT_SOURCE_DIR}/src ${FCD_GENERATED_DIR})
target_link_libraries(fcd_anim
  PUBLIC fcd_flags fcd_nurbs fcd_core
  PRIVATE nlohmann_json::nlohmann_json valijson)
