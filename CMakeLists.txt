cmake_minimum_required(VERSION 3.20)
project(phplan VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Certified PH-quintic path planning for UAV fleets")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
option(PHPLAN_BUILD_TESTS "Build the test suite" ON)
option(PHPLAN_BUILD_EXPERIMENTS "Build experiments and benchmarks" ON)

# CGAL's interval arithmetic changes the rounding mode; it needs strict IEEE semantics.
add_compile_options(-Wall -Wextra -frounding-math)

find_package(CGAL 5.4 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GMPXX REQUIRED IMPORTED_TARGET gmpxx gmp)
pkg_check_modules(MPFR REQUIRED IMPORTED_TARGET mpfr)
find_package(nlohmann_json 3.9 REQUIRED)
find_package(CLI11 REQUIRED)

configure_file(kernel/version.h.in ${CMAKE_BINARY_DIR}/generated/phplan/version.h @ONLY)

add_subdirectory(kernel)
add_subdirectory(planner)
add_subdirectory(render)
if(PHPLAN_BUILD_EXPERIMENTS)
  add_subdirectory(experiments)
endif()
if(PHPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
