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
add_subdirectory(experiments)

# pytest tests, run by the python3 the module is built for:
# phplan_pytest(NAME FILE [VAR=VALUE...]) with PHPLAN_BIN and PHPLAN_SOURCE_DIR in the environment.
# Caches (pytest's, bytecode) go to the build tree, not beside the sources.
function(phplan_pytest name file)
  add_test(NAME ${name} COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT
                       "PHPLAN_BIN=$<TARGET_FILE:phplan>;PHPLAN_SOURCE_DIR=${CMAKE_SOURCE_DIR};PYTHONPYCACHEPREFIX=${CMAKE_BINARY_DIR}/pycache;${ARGN}")
endfunction()
if(Python3_Interpreter_FOUND)
  phplan_pytest(sweep ${CMAKE_CURRENT_SOURCE_DIR}/sweep/test_sweep.py)
else()
  message(WARNING "no python3: the sweep tests are not registered (bash scripts/setup.sh installs it)")
endif()
if(PHPLAN_BUILD_PYTHON)
  set(python_env PYTHONPATH=${PHPLAN_PYTHON_BUILD_DIR} MPLCONFIGDIR=${CMAKE_CURRENT_BINARY_DIR}/matplotlib)
  phplan_pytest(python.module ${CMAKE_CURRENT_SOURCE_DIR}/python/test_module.py ${python_env})
  # The notebook-style example, as a script: plans, verifies, writes its figure into the build tree.
  add_test(NAME python.plan_paper_example
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/experiments/plan_paper.py ${CMAKE_CURRENT_BINARY_DIR}/plan_paper)
  set_tests_properties(python.plan_paper_example PROPERTIES ENVIRONMENT "${python_env}")
  set(installed_python -DPYTHON=${Python3_EXECUTABLE} -DPYTHON_DIR=${PHPLAN_PYTHON_INSTALL_DIR})
endif()

# The CMake package (and the Python module) installed into a temporary prefix and used from a
# downstream project (tests/downstream/, a project of its own, not a subdirectory of this one).
add_test(NAME downstream.install
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/downstream
                 -DCXX=${CMAKE_CXX_COMPILER} ${installed_python} -P ${CMAKE_CURRENT_SOURCE_DIR}/downstream/check_install.cmake)
