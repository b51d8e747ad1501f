# A downstream project, as a user writes it: phplan found as an installed CMake package. Built
# and run against a temporary install by check_install.cmake (ctest: downstream.install).
cmake_minimum_required(VERSION 3.20)
project(phplan_downstream LANGUAGES CXX)

find_package(phplan 0.1 REQUIRED)

add_executable(plan_sample plan_sample.cpp)
target_link_libraries(plan_sample PRIVATE phplan::planner phplan::kernel)
