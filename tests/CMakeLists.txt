find_package(GTest REQUIRED)
include(GoogleTest)

# Unit and in-process CLI tests, mirroring src/. Test data is found through FCD_TESTDATA.
add_executable(fcdeform_tests
  anim/animation_test.cpp
  anim/key_blend_test.cpp
  cli/cli_test.cpp
  deform/combine_test.cpp
  deform/deformer_test.cpp
  io/obj_test.cpp
  job/deform_job_test.cpp
  job/frame_spec_test.cpp
  job/golden_test.cpp
  job/output_names_test.cpp
  nurbs/basis_test.cpp
  nurbs/factor_curve_test.cpp
  nurbs/knots_test.cpp
  support/golden.cpp
  support/test_main.cpp
)
target_include_directories(fcdeform_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(fcdeform_tests PRIVATE
  FCD_TESTDATA="${PROJECT_SOURCE_DIR}/testdata"
  FCD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(fcdeform_tests PRIVATE fcdeform_cli GTest::gtest
                      tinyobjloader::tinyobjloader_double nlohmann_json::nlohmann_json)
gtest_discover_tests(fcdeform_tests DISCOVERY_TIMEOUT 60)

# A few runs of the real program as a separate process: its exit status as a shell sees it.
function(fcd_exit_test name expected)
  add_test(NAME ${name}
           COMMAND sh -c "\"$0\" \"$@\" >/dev/null 2>&1; s=$?; test $s -eq ${expected} || { echo \"exit $s, expected ${expected}\"; exit 1; }"
                   $<TARGET_FILE:fcdeform> ${ARGN})
endfunction()
set(FCD_TD ${PROJECT_SOURCE_DIR}/testdata)
fcd_exit_test(process.version 0 --version)
fcd_exit_test(process.help 0 --help)
fcd_exit_test(process.no_arguments 2)
fcd_exit_test(process.unknown_option 2 deform --bogus)
fcd_exit_test(process.bad_description 65 validate ${FCD_TD}/bad/syntax.json)
fcd_exit_test(process.bad_mesh 65 info ${FCD_TD}/bad/nan.obj)
fcd_exit_test(process.missing_input 66 validate ${FCD_TD}/anim/does_not_exist.json)
fcd_exit_test(process.no_output_folder 73 deform ${FCD_TD}/anim/twist.json ${FCD_TD}/meshes/cube.obj
              -o ${CMAKE_CURRENT_BINARY_DIR}/does_not_exist)
