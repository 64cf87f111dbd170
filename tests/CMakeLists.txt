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
  job/golden_test.cpp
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

# Farm features: chunks, resume, manifests, compare, signals (unit tests)
target_sources(fcdeform_tests PRIVATE
  compare/compare_test.cpp
  job/deform_job_test.cpp
)
# ... and the real program under GNU parallel, signals, disk limits and a one-node Slurm.
foreach(script chunks_parallel signals slurm_array)
  add_test(NAME farm.${script}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/farm/${script}.sh $<TARGET_FILE:fcdeform>
                   ${PROJECT_SOURCE_DIR}/testdata)
  set_tests_properties(farm.${script} PROPERTIES SKIP_RETURN_CODE 77 LABELS farm TIMEOUT 300)
endforeach()
set_tests_properties(farm.slurm_array PROPERTIES LABELS "farm;slurm")
