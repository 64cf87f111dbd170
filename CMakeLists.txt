cmake_minimum_required(VERSION 3.22)
project(fcdeform VERSION 0.1.0 LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "In-source builds are not supported: use cmake -B build")
endif()

option(FCD_BUILD_TESTS "Build the test suite" ON)
option(FCD_BUILD_BENCH "Build the benchmark program (bench/)" ON)
option(FCD_WERROR "Treat warnings as errors" OFF)
option(FCD_SANITIZE "Build with AddressSanitizer and UBSan" OFF)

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
find_package(Threads REQUIRED)
find_package(TBB REQUIRED)

# Flags every fcdeform target shares. Determinism: no fast-math, no contraction, no -march.
add_library(fcd_flags INTERFACE)
# -Wno-restrict: GCC 12 reports std::string concatenation falsely at -O2/-O3 (GCC bug 105651).
target_compile_options(fcd_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wno-restrict
                       -ffp-contract=off $<$<BOOL:${FCD_WERROR}>:-Werror>)
if(FCD_SANITIZE)
  target_compile_options(fcd_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=undefined)
  target_link_options(fcd_flags INTERFACE -fsanitize=address,undefined)
endif()

add_subdirectory(src)
add_subdirectory(cli)
if(FCD_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(FCD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
