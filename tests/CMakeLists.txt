find_package(GTest REQUIRED)
include(GoogleTest)

# Unit and in-process CLI tests, mirroring src/. Test data is found through FCD_TESTDATA.
add_executable(fcdeform_tests
  io/builtin_formats_test.cpp
  io/draco_format_test.cpp
  io/glb_writer_test.cpp
  io/off_format_test.cpp
  io/ply_format_test.cpp
  io/point_cache_test.cpp
  io/stl_format_test.cpp
  support/golden.cpp
  support/test_main.cpp
)
target_include_directories(fcdeform_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(fcdeform_tests PRIVATE
  FCD_TESTDATA="${PROJECT_SOURCE_DIR}/testdata"
  FCD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The tests read fcdeform's output with the real libraries. TinyGLTF and draco come only through
# fcdeform_lib, so that their link order here is src/'s (glb_writer_test checks it).
target_link_libraries(fcdeform_tests PRIVATE fcdeform_cli GTest::gtest tinyobjloader::tinyobjloader_double
                      OpenMeshCore ${CMAKE_DL_LIBS})
target_include_directories(fcdeform_tests PRIVATE
  $<TARGET_PROPERTY:TinyGLTF::TinyGLTF,INTERFACE_INCLUDE_DIRECTORIES>
  $<TARGET_PROPERTY:draco::draco,INTERFACE_INCLUDE_DIRECTORIES>)
gtest_discover_tests(fcdeform_tests DISCOVERY_TIMEOUT 60)

# Blender reads the point caches and the glb back (label interop; skipped without Blender).
add_test(NAME interop_blender
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/interop/run_blender_check.sh $<TARGET_FILE:fcdeform>
                 ${PROJECT_SOURCE_DIR}/testdata ${CMAKE_CURRENT_SOURCE_DIR}/interop/blender_check.py)
set_tests_properties(interop_blender PROPERTIES LABELS interop SKIP_RETURN_CODE 77 TIMEOUT 300)
add_test(NAME interop_gltf_validator
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/interop/run_gltf_validator.sh $<TARGET_FILE:fcdeform>
                 ${PROJECT_SOURCE_DIR}/testdata ${PROJECT_BINARY_DIR}/tools/node_modules/gltf-validator
                 ${CMAKE_CURRENT_SOURCE_DIR}/interop/validate_glb.js)
set_tests_properties(interop_gltf_validator PROPERTIES LABELS interop SKIP_RETURN_CODE 77 TIMEOUT 120)
