# The documentation test (test_docs.py): every shipped config is valid and every command of the
# sh blocks of README.md and docs/*.md runs (about 3 minutes). It runs alone (RUN_SERIAL, first by its
# COST): its commands build and test in this build folder (cmake --build build, scripts/run-example,
# scripts/test), which would relink binaries other tests are running if a source changed meanwhile.
# Registered for a Ninja Release build without sanitizers only: the documents' build commands
# (cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release) rerun on this build folder, which they
# would change otherwise, and the benchmarks among the commands would crawl under the sanitizers.
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  return()
endif()
if(CDPR_SANITIZE OR NOT CMAKE_GENERATOR STREQUAL "Ninja" OR NOT CMAKE_BUILD_TYPE STREQUAL "Release")
  message(STATUS "docs test not registered: it needs a Ninja Release build without sanitizers")
  return()
endif()
add_test(NAME "docs: configs and commands"
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_docs.py ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties("docs: configs and commands" PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE COST 300)
