find_package(GTest REQUIRED)
find_package(EXPAT REQUIRED)
include(GoogleTest)

# Unit and in-process CLI tests, mirroring src/. Test data is found through FCD_TESTDATA.
add_executable(fcdeform_tests
  anim/animation_test.cpp
  anim/frame_spec_test.cpp
  anim/key_blend_test.cpp
  anim/motion_test.cpp
  anim/subframes_test.cpp
  anim/schema_messages_test.cpp
  anim/lattice_spec_test.cpp
  anim/version2_test.cpp
  cli/cli_test.cpp
  cli/dry_run_cli_test.cpp
  cli/exit_codes_test.cpp
  cli/log_events_test.cpp
  cli/messages_test.cpp
  cli/motion_cli_test.cpp
  compare/compare_test.cpp
  core/checksum_test.cpp
  core/file_read_test.cpp
  core/memory_pages_test.cpp
  core/nearest_test.cpp
  core/trig_test.cpp
  deform/bend_test.cpp
  deform/combine_test.cpp
  deform/deformer_fast_path_test.cpp
  deform/deformer_test.cpp
  deform/kernel_paths_test.cpp
  deform/lattice_test.cpp
  deform/stage_test.cpp
  fsys/dir_test.cpp
  fsys/temp_name_test.cpp
  io/builtin_formats_test.cpp
  io/format_registry_test.cpp
  io/byte_sink_test.cpp
  io/signature_test.cpp
  io/formats/draco_test.cpp
  io/formats/glb_test.cpp
  io/number_format_test.cpp
  io/formats/obj_parse_test.cpp
  io/formats/obj_test.cpp
  io/formats/off_test.cpp
  io/formats/ply_direct_test.cpp
  io/formats/ply_fans_test.cpp
  io/formats/ply_test.cpp
  io/formats/point_cache_test.cpp
  io/formats/stl_test.cpp
  io/stream_tokens_test.cpp
  job/deform_job_test.cpp
  job/dry_run_test.cpp
  job/format_identity_test.cpp
  job/frame_loop_test.cpp
  job/frame_runs_test.cpp
  job/golden_test.cpp
  job/material_libraries_test.cpp
  job/normals_end_to_end_test.cpp
  job/output_names_test.cpp
  job/point_cache_target_test.cpp
  job/subframes_job_test.cpp
  mesh/check_mesh_test.cpp
  nurbs/basis_test.cpp
  nurbs/factor_curve_test.cpp
  nurbs/knots_test.cpp
  nurbs/solve_lanes_test.cpp
  record/journal_test.cpp
  render/axes_test.cpp
  render/curve_plot_test.cpp
  render/frame_list_test.cpp
  render/mesh_preview_test.cpp
  render/picture_cli_test.cpp
  render/picture_read.cpp
  robustness/confinement_test.cpp
  robustness/corpus_test.cpp
  robustness/degenerate_test.cpp
  robustness/fuzz_regression_test.cpp
  robustness/inputs_test.cpp
  robustness/limits_test.cpp
  robustness/obj_reader_holes_test.cpp
  robustness/peer_files_test.cpp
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
# The tests read fcdeform's output with the real libraries. TinyGLTF and draco come only through
# fcd_io, so that their link order here is src/'s (tests/io/formats/glb_test checks it).
target_link_libraries(fcdeform_tests PRIVATE fcdeform_cli GTest::gtest
                      tinyobjloader::tinyobjloader_double nlohmann_json::nlohmann_json TBB::tbb
                      OpenMeshCore EXPAT::EXPAT PkgConfig::CAIRO valijson ${CMAKE_DL_LIBS})
target_include_directories(fcdeform_tests PRIVATE
  $<TARGET_PROPERTY:TinyGLTF::TinyGLTF,INTERFACE_INCLUDE_DIRECTORIES>
  $<TARGET_PROPERTY:draco::draco,INTERFACE_INCLUDE_DIRECTORIES>)
if(FCD_SANITIZE)
  # fontconfig (under cairo's text) keeps its caches until exit; LeakSanitizer would report them.
  gtest_discover_tests(fcdeform_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT
                       "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
else()
  gtest_discover_tests(fcdeform_tests DISCOVERY_TIMEOUT 60)
endif()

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

# The farm: the real program under GNU parallel, signals, disk limits and a one-node Slurm.
foreach(script chunks_parallel chunks_point_cache signals slurm_array journal_kill_resume kill_storm job_identity point_cache_chunks confinement temporaries disk_full cli_edges dry_run input_truncated)
  add_test(NAME farm.${script}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/farm/${script}.sh $<TARGET_FILE:fcdeform>
                   ${PROJECT_SOURCE_DIR}/testdata)
  set_tests_properties(farm.${script} PROPERTIES SKIP_RETURN_CODE 77 LABELS farm TIMEOUT 300)
endforeach()
set_tests_properties(farm.slurm_array PROPERTIES LABELS "farm;slurm")
# What reaches the disk when: an LD_PRELOAD spy logs the program's fsyncs and pwrites.
add_library(fcd_sync_spy MODULE farm/sync_spy.cpp)
target_link_libraries(fcd_sync_spy PRIVATE ${CMAKE_DL_LIBS})
add_test(NAME farm.durability
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/farm/durability.sh $<TARGET_FILE:fcdeform>
                 ${PROJECT_SOURCE_DIR}/testdata $<TARGET_FILE:fcd_sync_spy>)
set_tests_properties(farm.durability PROPERTIES SKIP_RETURN_CODE 77 LABELS farm TIMEOUT 300)

# Blender reads the point caches and the glb back (label interop; skipped without Blender).
add_test(NAME interop_blender
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/interop/run_blender_check.sh $<TARGET_FILE:fcdeform>
                 ${PROJECT_SOURCE_DIR}/testdata ${CMAKE_CURRENT_SOURCE_DIR}/interop/blender_check.py)
set_tests_properties(interop_blender PROPERTIES LABELS interop SKIP_RETURN_CODE 77 TIMEOUT 300)
# Blender's Lattice modifier agrees with fcdeform's bspline and linear lattices (issue 15).
add_test(NAME interop_blender_lattice
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/interop/run_lattice_check.sh $<TARGET_FILE:fcdeform>
                 ${PROJECT_SOURCE_DIR}/testdata ${CMAKE_CURRENT_SOURCE_DIR}/interop/lattice_check.py)
set_tests_properties(interop_blender_lattice PROPERTIES LABELS interop SKIP_RETURN_CODE 77 TIMEOUT 300)
# Description version 2 reproduces Blender's Simple Deform with an origin object (label interop).
add_test(NAME interop_simple_deform
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/interop/run_simple_deform_check.sh $<TARGET_FILE:fcdeform>
                 ${PROJECT_SOURCE_DIR}/testdata ${CMAKE_CURRENT_SOURCE_DIR}/interop/simple_deform_check.py)
set_tests_properties(interop_simple_deform PROPERTIES LABELS interop SKIP_RETURN_CODE 77 TIMEOUT 300)
add_test(NAME interop_gltf_validator
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/interop/run_gltf_validator.sh $<TARGET_FILE:fcdeform>
                 ${PROJECT_SOURCE_DIR}/testdata ${PROJECT_BINARY_DIR}/tools/node_modules/gltf-validator
                 ${CMAKE_CURRENT_SOURCE_DIR}/interop/validate_glb.js)
set_tests_properties(interop_gltf_validator PROPERTIES LABELS interop SKIP_RETURN_CODE 77 TIMEOUT 120)

# The shell completions the build makes for the package offer what --help lists (packaging/).
if(TARGET fcdeform_install_files)
  add_test(NAME package.completions
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/completions_test.sh $<TARGET_FILE:fcdeform>
                   ${PROJECT_BINARY_DIR}/packaging)
endif()

# src/'s layers: CMake's links point down, and the include lines agree with them.
add_test(NAME layering COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layers.py
                               ${PROJECT_SOURCE_DIR})
