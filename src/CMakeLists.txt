# The library holds every layer but the command line; the app links it.
add_library(cdpr_core INTERFACE)
target_include_directories(cdpr_core INTERFACE ${PROJECT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/generated)
