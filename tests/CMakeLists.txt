find_package(GTest REQUIRED)
include(GoogleTest)

# Unit and in-process CLI tests, mirroring src/. Test data is found through FCD_TESTDATA.
add_executable(fcdeform_tests
  robustness/confinement_test.cpp
  robustness/corpus_test.cpp
  robustness/degenerate_test.cpp
  robustness/fuzz_regression_test.cpp
  robustness/inputs_test.cpp
  robustness/limits_test.cpp
  robustness/obj_reader_holes_test.cpp
  support/golden.cpp
  support/subprocess.cpp
  support/test_main.cpp
)
target_include_directories(fcdeform_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(fcdeform_tests PRIVATE
  FCD_TESTDATA="${PROJECT_SOURCE_DIR}/testdata"
  FCD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FCD_BINARY="$<TARGET_FILE:fcdeform>")
add_dependencies(fcdeform_tests fcdeform)  # subprocess tests run the real binary
target_link_libraries(fcdeform_tests PRIVATE fcdeform_cli GTest::gtest tinyobjloader::tinyobjloader_double)
gtest_discover_tests(fcdeform_tests DISCOVERY_TIMEOUT 60)
