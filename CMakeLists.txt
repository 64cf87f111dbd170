cmake_minimum_required(VERSION 3.22)
project(fcdeform VERSION 0.1.0 LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "In-source builds are not supported: use cmake -B build")
endif()

option(FCD_BUILD_TESTS "Build the test suite" ON)
option(FCD_BUILD_BENCH "Build the benchmark program (bench/)" ON)
option(FCD_WERROR "Treat warnings as errors" OFF)
option(FCD_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(FCD_FUZZ "Build the libFuzzer targets (needs clang; see the fuzz preset)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(nlohmann_json REQUIRED)
find_package(valijson REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tinyobjloader REQUIRED)
# OpenMesh's config rejects any version argument; its targets are OpenMeshCore/OpenMeshTools.
find_package(OpenMesh REQUIRED)
find_package(draco REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(Threads REQUIRED)
# cairo ships no CMake config; its pkg-config file is the Debian package's interface.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(TBB REQUIRED)

# Flags every fcdeform target shares. Determinism: no fast-math, no contraction, no -march.
add_library(fcd_flags INTERFACE)
# -Wno-restrict: GCC 12 reports std::string concatenation falsely at -O2/-O3 (GCC bug 105651).
target_compile_options(fcd_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
                       -ffp-contract=off $<$<BOOL:${FCD_WERROR}>:-Werror>)
if(FCD_SANITIZE)
  # GCC's -Wmaybe-uninitialized misfires under ASan (in std::regex, used by valijson).
  target_compile_options(fcd_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=undefined
                         $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  target_link_options(fcd_flags INTERFACE -fsanitize=address,undefined)
endif()
if(FCD_FUZZ)
  # Every target gets coverage instrumentation; only the fuzzers link libFuzzer's main.
  target_compile_options(fcd_flags INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                         -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(fcd_flags INTERFACE -fsanitize=address,undefined)
endif()

add_subdirectory(src)
add_subdirectory(cli)
add_subdirectory(packaging)  # install rules, man page, completions, cpack -G DEB
if(FCD_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(FCD_BUILD_TESTS OR FCD_FUZZ)
  enable_testing()
endif()
if(FCD_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(FCD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
