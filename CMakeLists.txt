cmake_minimum_required(VERSION 3.25)
project(cdpr-dgp VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CDPR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CDPR_BUILD_TESTS "Build the test suite" ON)
# pip install . (scikit-build-core, pyproject.toml) builds the Python module alone: no MPI, no CLI.
option(CDPR_BUILD_CLI "Build the cdpr-dgp command line (needs MPI and Boost.MPI)" ON)
# The Python module cdpr_dgp (python/): ON builds it, OFF skips it, AUTO builds it when pybind11
# and the Python headers are found (scripts/setup installs them).
set(CDPR_PYTHON AUTO CACHE STRING "Build the Python module: ON, OFF or AUTO")

# The interval core's outward rounding assumes IEEE round-to-nearest on every operation:
# no -ffast-math, and no contraction of a*b+c into one FMA (see interval/rounding.hpp).
add_compile_options(-Wall -Wextra -ffp-contract=off -fno-fast-math)
if(CDPR_SANITIZE)
  # Any undefined behaviour aborts the test that meets it (no "recover and go on").
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

if(CDPR_BUILD_CLI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  find_package(Boost 1.71 REQUIRED COMPONENTS mpi serialization)
else()
  find_package(Boost 1.71 REQUIRED COMPONENTS serialization)
endif()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.9 REQUIRED)

# Provenance recorded in summary.json: the build's settings at configure time, the git commit at
# every build (cmake/git_commit.cmake; a header rewritten only when the commit changes).
find_package(Git QUIET)
string(TOUPPER "${CMAKE_BUILD_TYPE}" _cdpr_bt)
set(CDPR_CXX_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_cdpr_bt}}")
configure_file(src/app/build_info.hpp.in ${CMAKE_BINARY_DIR}/generated/cdpr/build_info.hpp @ONLY)
add_custom_target(cdpr_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DGIT_EXECUTABLE=${GIT_EXECUTABLE}
          -DOUT=${CMAKE_BINARY_DIR}/generated/cdpr/git_commit.hpp -P ${CMAKE_SOURCE_DIR}/cmake/git_commit.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/cdpr/git_commit.hpp
  COMMENT "Recording the git commit")

include(GNUInstallDirs)
add_subdirectory(src)
add_subdirectory(python)
if(SKBUILD OR NOT CDPR_BUILD_CLI)
  return()  # the wheel holds the module alone (python/CMakeLists.txt installs it)
endif()

# cmake --install build --prefix P: the binary and its launcher in P/bin, the other scripts and
# the example configs in P/share/cdpr-dgp, and the core library (cdpr_core, no MPI) with its
# headers and a CMake package: find_package(cdpr_dgp) gives the target cdpr_dgp::core.
install(TARGETS cdpr-dgp)
install(PROGRAMS scripts/mpirun-cdpr TYPE BIN)
set(_cdpr_scripts ${CMAKE_INSTALL_DATADIR}/cdpr-dgp/scripts)
install(PROGRAMS scripts/sweep scripts/plot scripts/plot_poses scripts/plot_map scripts/plot_path scripts/to-parquet scripts/population
                 scripts/compare scripts/trace-model
        DESTINATION ${_cdpr_scripts})
install(FILES scripts/cdpr_paths.py scripts/equilibrium_check.py scripts/venv_setup.py scripts/requirements.txt
              python/cdpr_dgp/poses_plot.py python/cdpr_dgp/map_plot.py python/cdpr_dgp/path_plot.py
        DESTINATION ${_cdpr_scripts})
# Tells cdpr_paths.py it is an installed copy, and where bin/ is from there.
file(RELATIVE_PATH _cdpr_bindir ${CMAKE_INSTALL_FULL_DATADIR}/cdpr-dgp/scripts ${CMAKE_INSTALL_FULL_BINDIR})
file(CONFIGURE OUTPUT generated/cdpr_installed.py CONTENT "BINDIR = \"${_cdpr_bindir}\"\n")
install(FILES ${PROJECT_BINARY_DIR}/generated/cdpr_installed.py DESTINATION ${_cdpr_scripts})
install(DIRECTORY configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/cdpr-dgp/configs)
# The headers of cdpr_core; those of the MPI layer (cdpr_parallel, not installed) are left out.
install(DIRECTORY include/cdpr TYPE INCLUDE
        PATTERN master.hpp EXCLUDE PATTERN worker.hpp EXCLUDE PATTERN message_wait.hpp EXCLUDE)
set(_cdpr_package ${CMAKE_INSTALL_LIBDIR}/cmake/cdpr_dgp)
install(TARGETS cdpr_core EXPORT cdpr_dgpTargets)
install(EXPORT cdpr_dgpTargets NAMESPACE cdpr_dgp:: DESTINATION ${_cdpr_package})
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/cdpr_dgpConfig.cmake.in cdpr_dgpConfig.cmake INSTALL_DESTINATION ${_cdpr_package})
write_basic_package_version_file(cdpr_dgpConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cdpr_dgpConfig.cmake ${PROJECT_BINARY_DIR}/cdpr_dgpConfigVersion.cmake
        DESTINATION ${_cdpr_package})

if(CDPR_BUILD_TESTS AND CDPR_BUILD_CLI)
  enable_testing()
  add_subdirectory(tests)
endif()
