# A program outside the project, built against an installed cdpr-dgp (tests/install/test_install.py).
cmake_minimum_required(VERSION 3.25)
project(cdpr_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(cdpr_dgp 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE cdpr_dgp::core)
