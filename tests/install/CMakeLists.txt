# cmake --install into a temporary prefix, a program built against it with find_package(cdpr_dgp),
# the installed binary, launcher and scripts run (Python 3, standard library).
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(WARNING "python3 not found: the installation test is not registered")
  return()
endif()
add_test(NAME "install: find_package(cdpr_dgp) consumer, installed binary, launcher and scripts"
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_install.py ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${CMAKE_GENERATOR} ${CMAKE_CXX_COMPILER})
