# Benchmarks: plain executables, run by hand; not registered with CTest.
add_executable(bench_rounding bench_rounding.cpp)
target_link_libraries(bench_rounding PRIVATE cdpr_core)
