# Mesh formats: one folder per format under formats/, one registry.
add_library(fcd_io STATIC
  builtin_formats.cpp
  byte_sink.cpp
  format.cpp
  format_option.cpp
  signature.cpp
  formats/draco/draco.cpp
  formats/draco/draco_guard.cpp
  formats/glb/glb.cpp
  formats/glb/glb_vertices.cpp
  formats/mdd/mdd.cpp
  formats/obj/obj_reader.cpp
  formats/obj/obj_writer.cpp
  formats/off/off.cpp
  formats/off/off_guard.cpp
  formats/pc2/pc2.cpp
  formats/ply/ply.cpp
  formats/ply/ply_direct.cpp
  formats/ply/ply_fans.cpp
  formats/ply/ply_guard.cpp
  formats/ply/ply_header.cpp
  formats/stl/stl.cpp
  mesh_encoding.cpp
  mesh_input.cpp
  mesh_limits.cpp
  openmesh_reader.cpp
  point_cache.cpp
  stream_tokens.cpp
)
target_include_directories(fcd_io PUBLIC ${PROJECT_SOURCE_DIR}/src ${FCD_GENERATED_DIR})
target_link_libraries(fcd_io
  PUBLIC fcd_flags fcd_mesh fcd_fsys fcd_core
  PRIVATE TBB::tbb OpenMeshCore nlohmann_json::nlohmann_json
          # libdraco.so carries an older tinygltf under the same symbol names: whichever library
          # comes first serves both, so TinyGLTF must stay before draco (tests/io/formats/glb_test checks).
          TinyGLTF::TinyGLTF draco::draco)
