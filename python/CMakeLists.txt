# The Python module cdpr_dgp: the package's Python files (python/cdpr_dgp/) and its C++ half
# cdpr_dgp._core (python/src/core_module.cpp, linked with cdpr_core, never with MPI). In the build
# folder it is assembled under build/python/ (PYTHONPATH=build/python imports it); pip install .
# (SKBUILD) installs it into the wheel.
if(CDPR_PYTHON STREQUAL "OFF" OR (CDPR_SANITIZE AND NOT SKBUILD))
  return()  # a sanitized module would need the sanitizer runtime preloaded into Python
endif()
set(_cdpr_python_required)
if(CDPR_PYTHON STREQUAL "ON" OR SKBUILD)
  set(_cdpr_python_required REQUIRED)
endif()
find_package(Python 3.9 COMPONENTS Interpreter Development.Module ${_cdpr_python_required})
if(Python_FOUND)
  find_package(pybind11 2.10 CONFIG ${_cdpr_python_required})
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "cdpr-dgp: the Python module is not built (no pybind11 or Python headers; scripts/setup installs them)")
  return()
endif()

# NO_EXTRAS: no LTO and no stripping, so the module's code is compiled as the binary's is.
pybind11_add_module(cdpr_python_core MODULE NO_EXTRAS src/core_module.cpp)
set_target_properties(cdpr_python_core PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/cdpr_dgp)
target_link_libraries(cdpr_python_core PRIVATE cdpr_core)

file(GLOB _cdpr_python_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cdpr_dgp/*.py)
set(_cdpr_python_copies)
foreach(_f ${_cdpr_python_files})
  get_filename_component(_name ${_f} NAME)
  set(_copy ${PROJECT_BINARY_DIR}/python/cdpr_dgp/${_name})
  add_custom_command(OUTPUT ${_copy} COMMAND ${CMAKE_COMMAND} -E copy ${_f} ${_copy} DEPENDS ${_f})
  list(APPEND _cdpr_python_copies ${_copy})
endforeach()
add_custom_target(cdpr_python ALL DEPENDS ${_cdpr_python_copies} cdpr_python_core)

if(SKBUILD)
  install(TARGETS cdpr_python_core LIBRARY DESTINATION cdpr_dgp)
endif()
