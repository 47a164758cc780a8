# The library holds every layer but the command line; the app links it.
add_library(cdpr_core
  expr/derivative.cpp
  expr/slope.cpp
  expr/graph.cpp
  expr/tape.cpp
  model/canonical_frame.cpp
  model/canonical_robot.cpp
  model/dgp_problem.cpp
  model/formulation.cpp
  model/formulation_r1.cpp
  model/formulation_r2.cpp
  model/formulation_r3.cpp
  model/homogeneous_newton.cpp
  model/input_frame_check.cpp
  model/lift_to_r1.cpp
  model/one_taut_families.cpp
  model/path_links.cpp
  model/platform_pose.cpp
  model/pose_filter.cpp
  model/robot.cpp
  model/stability.cpp
  model/tension_direction_filter.cpp
  model/tension_filter.cpp
  model/tension_recovery.cpp
  solve/bisector.cpp
  solve/hc4_contractor.cpp
  solve/krawczyk.cpp
  solve/newton_polish.cpp
  solve/quadratic_terms.cpp
  solve/search.cpp
  solve/serial_driver.cpp
  solve/shaving_contractor.cpp
  solve/solution_set.cpp
)
target_include_directories(cdpr_core
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${PROJECT_BINARY_DIR}/generated)  # build_info.hpp, git_commit.hpp: io/provenance.cpp's alone
add_dependencies(cdpr_core cdpr_git_commit)  # generated/cdpr/git_commit.hpp
target_link_libraries(cdpr_core PUBLIC Eigen3::Eigen)
# Installed as cdpr_dgp::core (CMakeLists.txt). Its users compile the inline interval code of its
# headers, so they need the project's floating-point flags too, and a sanitized build's runtime.
set_target_properties(cdpr_core PROPERTIES EXPORT_NAME core)
target_compile_options(cdpr_core INTERFACE -ffp-contract=off -fno-fast-math)
if(CDPR_SANITIZE)
  target_link_options(cdpr_core INTERFACE -fsanitize=address,undefined)
endif()

# io layer: config loading and result writers (the only place YAML and JSON appear).
target_sources(cdpr_core PRIVATE
  io/batch_stream.cpp
  io/instance_rows.cpp
  io/config.cpp
  io/output_dir.cpp
  io/problem_cache.cpp
  io/branches_csv.cpp
  io/families_csv.cpp
  io/pending_csv.cpp
  io/run_report.cpp
  io/provenance.cpp
  io/solutions_csv.cpp
  io/summary_json.cpp
  io/trace_csv.cpp
  io/yaml_field.cpp
  io/yaml_to_json.cpp
)
target_link_libraries(cdpr_core PUBLIC nlohmann_json::nlohmann_json PRIVATE yaml-cpp)

# The parallel layer's MPI-free part: checkpoints (Boost.Serialization only), so unit tests and
# the serial solver need no MPI.
target_sources(cdpr_core PRIVATE parallel/checkpoint.cpp)
target_link_libraries(cdpr_core PUBLIC Boost::serialization)

# The Python module links the core into a shared object: position-independent code, and calls
# inside the library kept direct and inlinable (-fno-semantic-interposition) as in the binary.
set_target_properties(cdpr_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(cdpr_core PRIVATE -fno-semantic-interposition)

if(NOT CDPR_BUILD_CLI)
  return()
endif()

# parallel layer: the MPI master/worker scheme (the only place MPI appears).
add_library(cdpr_parallel
  parallel/master.cpp
  parallel/worker.cpp
)
target_link_libraries(cdpr_parallel PUBLIC cdpr_core Boost::mpi Boost::serialization MPI::MPI_CXX)

# The command line, at build/cdpr-dgp.
add_executable(cdpr-dgp
  app/main.cpp
  app/mpi_launch.cpp
  app/check_command.cpp
  app/cli.cpp
  app/interrupt.cpp
  app/progress_line.cpp
  app/solve_command.cpp
  app/terminal_table.cpp
)
target_link_libraries(cdpr-dgp PRIVATE cdpr_parallel yaml-cpp nlohmann_json::nlohmann_json)
set_target_properties(cdpr-dgp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
