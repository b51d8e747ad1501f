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
include(GNUInstallDirs)

# CGAL's interval arithmetic changes the rounding mode; it needs strict IEEE semantics.
add_compile_options(-Wall -Wextra -frounding-math)

find_package(CGAL 5.4 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GMPXX REQUIRED IMPORTED_TARGET gmpxx gmp)
pkg_check_modules(MPFR REQUIRED IMPORTED_TARGET mpfr)
find_package(nlohmann_json 3.9 REQUIRED)
find_package(CLI11 REQUIRED)

# The Python module (python/): on by default when Debian's pybind11 and a python3 with
# development files are there. Debian's pybind11 and numpy are built for Debian's python3, so
# that one is preferred over another python3 first on PATH (e.g. pyenv's); -DPython3_EXECUTABLE
# chooses another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
option(PHPLAN_BUILD_PYTHON "Build the Python module phplan (needs pybind11)" ${pybind11_FOUND})

# The installed headers are include/phplan/<name>.h. In the build tree, generated/phplan/<name>.h
# includes the source header, so that <phplan/name.h> works there too, and a source header
# included both ways is still included once.
set(PHPLAN_GENERATED_INCLUDE ${CMAKE_BINARY_DIR}/generated)
configure_file(kernel/version.h.in ${PHPLAN_GENERATED_INCLUDE}/phplan/version.h @ONLY)
install(FILES ${PHPLAN_GENERATED_INCLUDE}/phplan/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/phplan)
function(phplan_public_headers)
  foreach(header IN LISTS ARGN)
    get_filename_component(name ${header} NAME)  # installed flat: <phplan/name.h>
    file(CONFIGURE OUTPUT ${PHPLAN_GENERATED_INCLUDE}/phplan/${name}
         CONTENT "// Generated: the build tree's <phplan/${name}>.\n#include \"${CMAKE_CURRENT_SOURCE_DIR}/${header}\"\n")
    install(FILES ${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/phplan)
  endforeach()
endfunction()

add_subdirectory(kernel)
add_subdirectory(planner)
add_subdirectory(render)
add_subdirectory(app)
if(PHPLAN_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# The CMake package: find_package(phplan 0.1) gives phplan::kernel and phplan::planner
# (docs/library.md). 0.x releases are compatible within a minor version.
include(CMakePackageConfigHelpers)
set(PHPLAN_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/phplan)
install(EXPORT phplanTargets NAMESPACE phplan:: DESTINATION ${PHPLAN_CMAKE_DIR})
configure_package_config_file(cmake/phplanConfig.cmake.in ${CMAKE_BINARY_DIR}/phplanConfig.cmake
                              INSTALL_DESTINATION ${PHPLAN_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/phplanConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/phplanConfig.cmake ${CMAKE_BINARY_DIR}/phplanConfigVersion.cmake
        DESTINATION ${PHPLAN_CMAKE_DIR})

if(PHPLAN_BUILD_EXPERIMENTS)
  add_subdirectory(experiments)
endif()
if(PHPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
