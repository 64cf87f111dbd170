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
  compare/compare.cpp
  compare/point_cache_reader.cpp
  core/checksum.cpp
  core/file_read.cpp
  deform/combine.cpp
  deform/deformer.cpp
  deform/domain.cpp
  deform/normals.cpp
  io/builtin_formats.cpp
  io/byte_sink.cpp
  io/draco_check.cpp
  io/draco_format.cpp
  io/format.cpp
  io/glb_writer.cpp
  io/mdd_writer.cpp
  io/mesh_encoding.cpp
  io/mesh_input.cpp
  io/mesh_limits.cpp
  io/obj_reader.cpp
  io/obj_writer.cpp
  io/off_check.cpp
  io/off_format.cpp
  io/openmesh_reader.cpp
  io/pc2_writer.cpp
  io/ply_check.cpp
  io/ply_format.cpp
  io/point_cache_writer.cpp
  io/stl_format.cpp
  io/stream_tokens.cpp
  fsys/atomic_file.cpp
  fsys/dir.cpp
  fsys/folder_lock.cpp
  fsys/shared_file.cpp
  fsys/stale_temporaries.cpp
  fsys/temp_name.cpp
  job/deform_job.cpp
  job/frame_files_target.cpp
  job/frame_loop.cpp
  job/frame_spec.cpp
  job/journal.cpp
  job/manifest.cpp
  job/output_checks.cpp
  job/output_names.cpp
  job/output_target.cpp
  job/plan.cpp
  job/point_cache_target.cpp
  job/stdout_target.cpp
  job/verify.cpp
  job/whole_file_target.cpp
  mesh/mesh.cpp
  nurbs/basis.cpp
  nurbs/factor_curve.cpp
  nurbs/knots.cpp
  render/axes.cpp
  render/canvas.cpp
  render/curve_plot.cpp
  render/frame_list.cpp
  render/mesh_preview.cpp
  render/view.cpp
)
# xxHash is used header-only (XXH_INLINE_ALL); pkg-config finds Debian's libxxhash-dev.
find_package(PkgConfig REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
target_include_directories(fcdeform_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(fcdeform_lib
  PUBLIC fcd_flags PkgConfig::CAIRO
  PRIVATE nlohmann_json::nlohmann_json valijson tinyobjloader::tinyobjloader_double
          PkgConfig::XXHASH Threads::Threads TBB::tbb OpenMeshCore
          # libdraco.so carries an older tinygltf under the same symbol names: whichever library
          # comes first serves both, so TinyGLTF must stay before draco (glb_writer_test checks).
          TinyGLTF::TinyGLTF draco::draco)
