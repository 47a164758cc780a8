# End-to-end tests: plain CTest tests that run the cdpr-dgp binary (Python 3, standard library).
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(WARNING "python3 not found: the end-to-end tests are not registered")
  return()
endif()

set(_e2e ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME "e2e: example1" COMMAND ${Python3_EXECUTABLE} ${_e2e}/e2e_solve.py $<TARGET_FILE:cdpr-dgp>
         ${PROJECT_SOURCE_DIR}/configs/example1.yaml ${_e2e}/expected_example1.txt)
add_test(NAME "e2e: example2" COMMAND ${Python3_EXECUTABLE} ${_e2e}/e2e_solve.py $<TARGET_FILE:cdpr-dgp>
         ${PROJECT_SOURCE_DIR}/configs/example2.yaml ${_e2e}/expected_example2.txt)
add_test(NAME "e2e: bad input" COMMAND ${Python3_EXECUTABLE} ${_e2e}/e2e_bad_input.py $<TARGET_FILE:cdpr-dgp>
         ${PROJECT_SOURCE_DIR})
add_test(NAME "e2e: limit and replace" COMMAND ${Python3_EXECUTABLE} ${_e2e}/e2e_limit.py $<TARGET_FILE:cdpr-dgp>
         ${PROJECT_SOURCE_DIR})
set_tests_properties("e2e: example1" PROPERTIES TIMEOUT 900)
add_test(NAME "e2e: solutions checker" COMMAND ${Python3_EXECUTABLE} ${_e2e}/test_check_solutions.py
         ${_e2e}/expected_example1.txt)
