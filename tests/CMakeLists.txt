find_package(GTest REQUIRED)
include(GoogleTest)

# Unit and in-process CLI tests, mirroring src/. Test data is found through FCD_TESTDATA.
add_executable(fcdeform_tests
  deform/deformer_test.cpp
  io/number_format_test.cpp
  support/golden.cpp
  support/test_main.cpp
)
target_include_directories(fcdeform_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(fcdeform_tests PRIVATE
  FCD_TESTDATA="${PROJECT_SOURCE_DIR}/testdata"
  FCD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(fcdeform_tests PRIVATE fcdeform_cli GTest::gtest tinyobjloader::tinyobjloader_double)
gtest_discover_tests(fcdeform_tests DISCOVERY_TIMEOUT 60)
