# planner tests are registered here
phplan_test(planner_scenario_test scenario_test.cpp LIBS phplan_planner)
target_compile_definitions(planner_scenario_test PRIVATE PHPLAN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
phplan_test(planner_report_test report_test.cpp LIBS phplan_planner)
phplan_test(planner_verify_test verify_test.cpp LIBS phplan_planner)
phplan_test(planner_plan_test plan_test.cpp LIBS phplan_planner)
phplan_test(planner_deconfliction_test deconfliction_test.cpp LIBS phplan_planner)
target_compile_definitions(planner_plan_test PRIVATE PHPLAN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

# The command line, end to end: exit codes 0 (claims hold), 1 (a claim fails), 2 (bad input).
function(phplan_cli_test name code pattern)
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:phplan>;${ARGN}" -DEXPECT_CODE=${code}
                   "-DEXPECT_OUTPUT=${pattern}" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_exit_code.cmake)
endfunction()
set(data ${CMAKE_CURRENT_SOURCE_DIR}/data)
phplan_cli_test(version 0 "phplan [0-9]+\\.[0-9]+\\.[0-9]+" --version)
phplan_cli_test(no_subcommand 2 "subcommand")
phplan_cli_test(hermite_default 0 "\"chosen\"" hermite)
phplan_cli_test(hermite_bad_number 2 "--p0: expected 2" hermite --p0 1,x --p5 0,0 --d0 1,0 --d5 1,0)
phplan_cli_test(hermite_degenerate 2 "p5: equals p0" hermite --p0 1,1 --p5 1,1 --d0 1,0 --d5 1,0)
phplan_cli_test(verify_foreign_ok 0 "all claims hold" verify ${data}/gentle-scenario.json ${data}/gentle-report-foreign.json)
phplan_cli_test(verify_claim_fails_json 1 "\"certified\": false" verify ${data}/tight-scenario.json ${data}/gentle-report-foreign.json --json)
phplan_cli_test(verify_unknown_key 2 "uavs\\[0\\]\\.goal\\.heading_dg: unknown key" verify ${data}/typo-scenario.json ${data}/gentle-report-foreign.json)
phplan_cli_test(verify_foreign_chain_ok 0 "all claims hold" verify ${data}/reversal-scenario.json ${data}/reversal-chain-foreign.json)
phplan_cli_test(verify_chain_broken_joint 1 "joint 1 \\(segments\\[1\\] -> segments\\[2\\]\\) is not G2: curvature gap"
                verify ${data}/reversal-scenario.json ${data}/reversal-chain-broken.json)
phplan_cli_test(verify_missing_file 2 "no-such-report\\.json" verify ${data}/gentle-scenario.json ${data}/no-such-report.json)

# `phplan plan` end to end: what it leaves in the output directory for each outcome.
function(phplan_plan_test name code)
  cmake_parse_arguments(ARG "NOTHING;VERIFY" "OUTPUT" "FILES;ABSENT;ARGS" ${ARGN})
  add_test(NAME cli.plan.${name}
           COMMAND ${CMAKE_COMMAND} -DPHPLAN=$<TARGET_FILE:phplan> "-DARGS=${ARG_ARGS}"
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/plan-${name} -DEXPECT_CODE=${code} "-DEXPECT_OUTPUT=${ARG_OUTPUT}"
                   "-DEXPECT_FILES=${ARG_FILES}" "-DEXPECT_ABSENT=${ARG_ABSENT}" -DEXPECT_NOTHING=${ARG_NOTHING} -DVERIFY=${ARG_VERIFY}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_plan.cmake)
endfunction()
phplan_plan_test(default_optimal 0 VERIFY FILES report.json scenario.json UAV1.csv UAV2.csv plan.png profiles.png
                 OUTPUT "solved, common length.*plan.png profiles.png")
phplan_plan_test(default_paper 0 VERIFY ARGS --mode paper --quiet --no-figures
                 FILES report.json scenario.json UAV1.csv UAV2.csv ABSENT plan.png profiles.png)
phplan_plan_test(sample 0 VERIFY ARGS ${data}/two-uav-sample.json --quiet FILES report.json UAV1.csv UAV2.csv plan.png)
phplan_plan_test(infeasible 1 ARGS ${data}/boxed-scenario.json FILES report.json scenario.json plan.png profiles.png
                 ABSENT A.csv OUTPUT "infeasible")
phplan_plan_test(bad_scenario 2 NOTHING ARGS ${data}/typo-scenario.json OUTPUT "uavs\\[0\\]\\.goal\\.heading_dg: unknown key")
phplan_plan_test(missing_scenario 2 NOTHING ARGS ${data}/no-such-scenario.json OUTPUT "no-such-scenario\\.json")
phplan_plan_test(bad_mode 2 NOTHING ARGS --mode best)
phplan_plan_test(bad_dt 2 NOTHING ARGS --dt 0 OUTPUT "--dt")
phplan_plan_test(bad_speed 2 NOTHING ARGS --speed nan OUTPUT "--speed")
