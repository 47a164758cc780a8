# The library holds every layer but the command line; the app links it.
add_library(cdpr_core
  expr/graph.cpp
  expr/tape.cpp
)
target_include_directories(cdpr_core PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(cdpr_core PUBLIC Eigen3::Eigen)
