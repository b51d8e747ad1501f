# End-to-end tests of `phplan plan`, written from the specifications (../shared/spec,
# docs/formats.md) alone: they run the phplan binary and check what it writes with the
# independent MPFR oracle (tests/oracle/mp_oracle.*), not with the planner's code.
phplan_test(e2e_plan_tests
  e2e_util.cpp
  ${CMAKE_SOURCE_DIR}/tests/oracle/mp_oracle.cpp
  test_plan_solved.cpp
  test_plan_trajectory.cpp
  test_plan_bad_input.cpp
  test_plan_infeasible.cpp
  test_plan_planted.cpp
  LIBS phplan_kernel PkgConfig::MPFR nlohmann_json::nlohmann_json)
target_include_directories(e2e_plan_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/oracle)
target_compile_definitions(e2e_plan_tests PRIVATE
  PHPLAN_BIN="$<TARGET_FILE:phplan>"
  E2E_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  E2E_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/work")
# The tests run the binary, so it must be built with them.
add_dependencies(e2e_plan_tests phplan)
# GCC 12 reports a false -Wrestrict inside libstdc++'s std::string code (GCC bug 105329).
target_compile_options(e2e_plan_tests PRIVATE -Wno-restrict)
