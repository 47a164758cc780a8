find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(cdpr_test_main OBJECT main.cpp)
target_link_libraries(cdpr_test_main PUBLIC Catch2::Catch2)

# One unit-test binary per layer; each test case becomes a CTest test.
function(cdpr_unit_tests layer)
  add_executable(test_${layer} ${ARGN} $<TARGET_OBJECTS:cdpr_test_main>)
  target_link_libraries(test_${layer} PRIVATE cdpr_core Catch2::Catch2)
  target_compile_definitions(test_${layer} PRIVATE CDPR_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  # --warn NoTests: a test whose name the command line cannot select (a ";" splits it in CTest)
  # fails instead of passing with no test run.
  catch_discover_tests(test_${layer} TEST_PREFIX "${layer}: " EXTRA_ARGS --warn NoTests)
endfunction()

cdpr_unit_tests(interval interval/test_interval.cpp interval/test_projections.cpp interval/test_itf1788.cpp interval/test_angles.cpp)
cdpr_unit_tests(expr expr/test_tape.cpp expr/test_slope.cpp)

# Benchmarks: plain executables, not CTest tests.
add_subdirectory(bench)

# io layer (config, writers, output folder) and the end-to-end tests of the cdpr-dgp binary.
cdpr_unit_tests(io io/test_config.cpp io/test_writers.cpp io/test_output_dir.cpp io/test_shortest_number.cpp
                io/test_problem_cache.cpp io/test_instance_rows.cpp)
target_compile_definitions(test_io PRIVATE CDPR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_subdirectory(e2e)
add_subdirectory(install)
cdpr_unit_tests(solve solve/test_search.cpp solve/test_solution_set.cpp solve/test_krawczyk.cpp
                solve/test_quadratic_terms.cpp)
cdpr_unit_tests(model model/test_units.cpp model/test_input_frame_check.cpp model/test_r1.cpp model/test_known_equilibrium.cpp model/test_stability.cpp model/test_formulations.cpp model/test_pose_filter.cpp model/test_tension_filter.cpp model/test_homogeneous_newton.cpp model/test_tension_direction_filter.cpp model/test_two_taut.cpp model/test_one_taut_families.cpp model/test_path_links.cpp)
cdpr_unit_tests(parallel parallel/test_job_coverage.cpp parallel/test_checkpoint.cpp)
target_link_libraries(test_parallel PRIVATE Boost::serialization)

# The documentation's configs and commands (tests/docs/test_docs.py).
add_subdirectory(docs)

# The Python module (tests/python; python/CMakeLists.txt says when it is built).
add_subdirectory(python)
