find_package(GTest REQUIRED)
find_package(EXPAT REQUIRED)
include(GoogleTest)

# Unit and in-process CLI tests, mirroring src/. Test data is found through FCD_TESTDATA.
add_executable(fcdeform_tests
  render/axes_test.cpp
  render/curve_plot_test.cpp
  render/frame_list_test.cpp
  render/mesh_preview_test.cpp
  render/picture_cli_test.cpp
  render/picture_read.cpp
  support/golden.cpp
  support/test_main.cpp
)
target_include_directories(fcdeform_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(fcdeform_tests PRIVATE
  FCD_TESTDATA="${PROJECT_SOURCE_DIR}/testdata"
  FCD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(fcdeform_tests PRIVATE fcdeform_cli GTest::gtest tinyobjloader::tinyobjloader_double
                      EXPAT::EXPAT PkgConfig::CAIRO)
if(FCD_SANITIZE)
  # fontconfig (under cairo's text) keeps its caches until exit; LeakSanitizer would report them.
  gtest_discover_tests(fcdeform_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT
                       "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
else()
  gtest_discover_tests(fcdeform_tests DISCOVERY_TIMEOUT 60)
endif()
