find_package(GTest REQUIRED)
include(GoogleTest)

# phplan_test(NAME src... [LIBS lib...]): one GoogleTest binary, its tests registered with CTest.
function(phplan_test name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE GTest::gtest_main ${ARG_LIBS})
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(kernel)
add_subdirectory(planner)
add_subdirectory(oracle)
add_subdirectory(fuzz)
add_subdirectory(e2e)
add_subdirectory(render)
