# planner tests are registered here
phplan_test(planner_scenario_test scenario_test.cpp LIBS phplan_planner)
target_compile_definitions(planner_scenario_test PRIVATE PHPLAN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
phplan_test(planner_report_test report_test.cpp LIBS phplan_planner)
phplan_test(planner_verify_test verify_test.cpp LIBS phplan_planner)

# The command line, end to end: exit codes 0 (claims hold), 1 (a claim fails), 2 (bad input).
function(phplan_cli_test name code pattern)
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:phplan>;${ARGN}" -DEXPECT_CODE=${code}
                   "-DEXPECT_OUTPUT=${pattern}" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_exit_code.cmake)
endfunction()
set(data ${CMAKE_CURRENT_SOURCE_DIR}/data)
phplan_cli_test(version 0 "phplan [0-9]+\\.[0-9]+\\.[0-9]+" --version)
phplan_cli_test(default_job 0 "\"chosen\"")
phplan_cli_test(hermite_bad_number 2 "--p0: expected 2" hermite --p0 1,x --p5 0,0 --d0 1,0 --d5 1,0)
phplan_cli_test(hermite_degenerate 2 "p5: equals p0" hermite --p0 1,1 --p5 1,1 --d0 1,0 --d5 1,0)
phplan_cli_test(verify_foreign_ok 0 "all claims hold" verify ${data}/gentle-scenario.json ${data}/gentle-report-foreign.json)
phplan_cli_test(verify_claim_fails_json 1 "\"certified\": false" verify ${data}/tight-scenario.json ${data}/gentle-report-foreign.json --json)
phplan_cli_test(verify_unknown_key 2 "uavs\\[0\\]\\.goal\\.heading_dg: unknown key" verify ${data}/typo-scenario.json ${data}/gentle-report-foreign.json)
phplan_cli_test(verify_missing_file 2 "no-such-report\\.json" verify ${data}/gentle-scenario.json ${data}/no-such-report.json)
