# pytest on the module assembled in build/python, with the binary for the tests comparing with it;
# and pip install . into a fresh venv, the same tests against the installed module, no binary.
if(NOT TARGET cdpr_python_core)
  return()
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME "python: module (pytest)"
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_pytest.py ${PROJECT_BINARY_DIR}/python $<TARGET_FILE:cdpr-dgp>)
add_test(NAME "python: pip install . and the tests without the binary"
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/e2e_pip_install.py ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/pip-install)
# COST: the longest tests start first when ctest runs tests in parallel (scripts/test).
set_tests_properties("python: module (pytest)" PROPERTIES TIMEOUT 600 COST 60)
set_tests_properties("python: pip install . and the tests without the binary" PROPERTIES TIMEOUT 1200 COST 200)
