# Benchmarks: plain executables, run by hand; not registered with CTest.
add_executable(bench_rounding bench_rounding.cpp)
target_link_libraries(bench_rounding PRIVATE cdpr_core)
# Its upward-mode rule computes lower bounds by negation, which GCC may fold away without this.
target_compile_options(bench_rounding PRIVATE -frounding-math)

add_executable(bench_solve bench_solve.cpp)
target_link_libraries(bench_solve PRIVATE cdpr_core)
target_compile_definitions(bench_solve PRIVATE CDPR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_wait_latency bench_wait_latency.cpp)
target_link_libraries(bench_wait_latency PRIVATE cdpr_parallel)

add_executable(bench_formulations bench_formulations.cpp)
target_link_libraries(bench_formulations PRIVATE cdpr_core)
target_compile_definitions(bench_formulations PRIVATE CDPR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
