# The fcdeform library: all the work, no printing, no exits.

# The description's schema is built into the library, so `fcdeform schema` and validation
# always agree with schemas/animation.schema.json.
set(FCD_SCHEMA_FILE ${PROJECT_SOURCE_DIR}/schemas/animation.schema.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${FCD_SCHEMA_FILE})
file(READ ${FCD_SCHEMA_FILE} FCD_SCHEMA_TEXT)
configure_file(anim/schema_text.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/anim/schema_text.h @ONLY)
configure_file(core/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/core/version.h @ONLY)

add_library(fcdeform_lib STATIC
  anim/animation.cpp
  anim/key_blend.cpp
  anim/schema.cpp
  core/file_read.cpp
  deform/combine.cpp
  deform/deformer.cpp
  deform/domain.cpp
  deform/normals.cpp
  io/atomic_file.cpp
  io/builtin_formats.cpp
  io/format.cpp
  io/mesh_input.cpp
  io/obj_reader.cpp
  io/obj_writer.cpp
  job/deform_job.cpp
  job/frame_spec.cpp
  job/output_names.cpp
  mesh/mesh.cpp
  nurbs/basis.cpp
  nurbs/factor_curve.cpp
  nurbs/knots.cpp
)
target_include_directories(fcdeform_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(fcdeform_lib
  PUBLIC fcd_flags
  PRIVATE nlohmann_json::nlohmann_json valijson tinyobjloader::tinyobjloader_double
          Threads::Threads TBB::tbb)
