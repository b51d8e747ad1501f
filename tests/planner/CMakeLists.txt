# planner tests are registered here
phplan_test(planner_scenario_test scenario_test.cpp LIBS phplan_planner)
target_compile_definitions(planner_scenario_test PRIVATE PHPLAN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
phplan_test(planner_report_test report_test.cpp LIBS phplan_planner)
phplan_test(planner_verify_test verify_test.cpp LIBS phplan_planner)
