# The library holds every layer but the command line; the app links it.
add_library(cdpr_core
  expr/graph.cpp
  expr/tape.cpp
  model/canonical_frame.cpp
  model/canonical_robot.cpp
  model/dgp_problem.cpp
  model/formulation_r1.cpp
  model/robot.cpp
  model/tension_filter.cpp
  solve/bisector.cpp
  solve/hc4_contractor.cpp
  solve/krawczyk.cpp
  solve/newton_polish.cpp
  solve/search.cpp
  solve/serial_driver.cpp
  solve/shaving_contractor.cpp
  solve/solution_set.cpp
)
target_include_directories(cdpr_core PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(cdpr_core PUBLIC Eigen3::Eigen)
