# The benchmark helper; bench/run.sh drives it (docs/benchmark.md).
add_executable(fcd_bench fcd_bench.cpp)
target_link_libraries(fcd_bench PRIVATE fcd_deform fcd_io)
