# libFuzzer targets (configure with the fuzz preset: clang, FCD_FUZZ=ON).
#
# Each target runs under the CTest label `fuzz` for FCD_FUZZ_SECONDS on its seed corpus in
# corpus/<target>/. New inputs libFuzzer finds go to the build tree, never to the sources;
# a crash leaves its input as crash-* in the build tree: turn it into a case in testdata/bad/.

# Mesh readers fuzzed, by registry name: one fuzz_<name>_reader target each.
set(FCD_FUZZ_FORMATS "obj;stl;ply;off;draco" CACHE STRING "Format names whose readers are fuzzed")
set(FCD_FUZZ_SECONDS 30 CACHE STRING "Seconds each fuzz target runs under ctest -L fuzz")

set(FCD_FUZZ_LIMITS -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024)

function(fcd_add_fuzz_test target)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/work/${target})
  file(MAKE_DIRECTORY ${work}/corpus)
  add_test(NAME ${target}
           COMMAND ${target} -max_total_time=${FCD_FUZZ_SECONDS} ${FCD_FUZZ_LIMITS}
                   -artifact_prefix=${work}/ ${ARGN} ${work}/corpus
                   ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  math(EXPR limit "${FCD_FUZZ_SECONDS} * 2 + 60")
  set_tests_properties(${target} PROPERTIES LABELS fuzz TIMEOUT ${limit})
endfunction()

function(fcd_add_mesh_fuzzer name)
  set(target fuzz_${name}_reader)
  add_executable(${target} fuzz_mesh_reader.cpp)
  target_compile_definitions(${target} PRIVATE FCD_FUZZ_FORMAT="${name}")
  target_link_libraries(${target} PRIVATE fcd_io)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  fcd_add_fuzz_test(${target})
endfunction()

foreach(format IN LISTS FCD_FUZZ_FORMATS)
  fcd_add_mesh_fuzzer(${format})
endforeach()

add_executable(fuzz_description fuzz_description.cpp)
target_link_libraries(fuzz_description PRIVATE fcd_deform)
target_link_options(fuzz_description PRIVATE -fsanitize=fuzzer)
fcd_add_fuzz_test(fuzz_description -dict=${CMAKE_CURRENT_SOURCE_DIR}/description.dict)
