# planner tests are registered here
phplan_test(planner_scenario_test scenario_test.cpp LIBS phplan_planner)
target_compile_definitions(planner_scenario_test PRIVATE PHPLAN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
phplan_test(planner_spatial_scenario_test spatial_scenario_test.cpp LIBS phplan_planner)
phplan_test(planner_report_test report_test.cpp LIBS phplan_planner)
phplan_test(planner_spatial_report_test spatial_report_test.cpp LIBS phplan_planner)
phplan_test(planner_verify_test verify_test.cpp LIBS phplan_planner)
phplan_test(planner_spatial_verify_test spatial_verify_test.cpp LIBS phplan_planner)
phplan_test(planner_plan_test plan_test.cpp LIBS phplan_planner)
phplan_test(planner_route_search_test route_search_test.cpp LIBS phplan_planner)
phplan_test(planner_deconfliction_test deconfliction_test.cpp LIBS phplan_planner)
target_compile_definitions(planner_plan_test PRIVATE PHPLAN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
phplan_test(planner_ed269_zones_test ed269_zones_test.cpp LIBS phplan_planner)
target_compile_definitions(planner_ed269_zones_test PRIVATE PHPLAN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
phplan_test(planner_arrival_test arrival_test.cpp LIBS phplan_planner)
phplan_test(planner_spatial_planner_test spatial_planner_test.cpp LIBS phplan_planner)
phplan_test(planner_climb_path_test climb_path_test.cpp LIBS phplan_planner)
target_compile_definitions(planner_arrival_test PRIVATE PHPLAN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_include_directories(planner_plan_test PRIVATE ${CMAKE_SOURCE_DIR}/experiments)  # stretch_cases.h, swarm_families.h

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
# A start within its safety margin of a zone: judged (the other UAV's certificates printed too).
phplan_cli_test(verify_unsafe_start_judged 1 "A .* ok, -.*B .*FAIL.*FAILED: B: clearance 0.754702[0-9]* not certified.*zone Y"
                verify ${data}/near-zone-scenario.json ${data}/near-zone-report-foreign.json)
# Spatial reports (report.md, "Spatial paths"): a straight climb under a zone's floor; the same
# path through a lower floor (the failing certificate and its witness printed); bad input.
phplan_cli_test(verify_spatial_ok 0 "gamma deg.*A .* 7.15[0-9]*..7.15[0-9]* \\(-15..15\\) ok.*all claims hold"
                verify ${data}/spatial-climb-scenario.json ${data}/spatial-climb-report-foreign.json)
phplan_cli_test(verify_spatial_through_zone 1 "FAILED: A: clearance 2 not certified \\(min clearance in \\[-1[.,].*zone LOW, witness t = 1\\)"
                verify ${data}/spatial-low-zone-scenario.json ${data}/spatial-climb-report-foreign.json)
phplan_cli_test(verify_spatial_json 0 "\"climb\": {.*\"limits\": \\[.*-15\\.0,.*15\\.0.*\\],.*\"certified\": true"
                verify ${data}/spatial-climb-scenario.json ${data}/spatial-climb-report-foreign.json --json)
phplan_cli_test(verify_spatial_bad_climb 2 "uavs\\[0\\]\\.start\\.climb_deg: 7\\.15[0-9]* is outside the UAV's flight-path angle bounds"
                verify ${data}/spatial-steep-scenario.json ${data}/spatial-climb-report-foreign.json)
phplan_cli_test(verify_spatial_planar_report 2 "uavs: the report's path for UAV \"A\" is planar; the scenario is spatial"
                verify ${data}/spatial-climb-scenario.json ${data}/gentle-report-foreign.json)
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

# `phplan zones` end to end: the converted file, or on bad input exit 2 and no file.
function(phplan_zones_test name code pattern file_pattern)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/zones-${name}/zones.json)
  set(file_check)
  if(NOT file_pattern STREQUAL "")
    set(file_check "-DEXPECT_FILE_PATTERN=${file_pattern}")
  endif()
  add_test(NAME cli.zones.${name}
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:phplan>;zones;${ARGN}" -DOUT=${out} -DEXPECT_CODE=${code}
                   "-DEXPECT_OUTPUT=${pattern}" ${file_check} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_zones.cmake)
endfunction()
phplan_zones_test(converts 0 "warning: .*coordinates\\[0\\]\\[0\\]: the edge .*wrote 5 zones" "\"id\":\"CTR1\\.1\".*\"ceiling\":1965\\.0"
                  ${data}/ed269-zones.json --origin 48.85,2.35 --origin-altitude 35)
phplan_zones_test(bad_zone 2 "UASZoneList\\[0\\]\\.restriction: expected one of" "" ${data}/ed269-bad-restriction.json --origin 48.85,2.35)
phplan_zones_test(bad_origin 2 "--origin: latitude 95" "" ${data}/ed269-zones.json --origin 95,2.35)
phplan_zones_test(origin_not_numbers 2 "--origin: expected 2" "" ${data}/ed269-zones.json --origin 48.85)
phplan_zones_test(bad_altitude 2 "--origin-altitude" "" ${data}/ed269-zones.json --origin 48.85,2.35 --origin-altitude nan)
phplan_zones_test(missing_origin 2 "--origin is required" "" ${data}/ed269-zones.json)
phplan_zones_test(missing_file 2 "no-such-zones\\.json" "" ${data}/no-such-zones.json --origin 48.85,2.35)
# Arrival schedules: --speed is ignored (with a warning) where the scenario gives speeds; the
# plan verifies; paper mode refuses a schedule it cannot fly, naming the key.
phplan_plan_test(merge_schedule 0 VERIFY ARGS ${data}/merge-8.json --speed 3 --no-figures
                 FILES report.json M1.csv M8.csv OUTPUT "warning: --speed ignored.*solved, arrival time")
phplan_plan_test(paper_schedule 2 NOTHING ARGS ${data}/merge-8.json --mode paper OUTPUT "uavs\\[1\\]\\.arrival_offset: paper mode")
# A spatial scenario (the spec's example with a second, level UAV crossing it): planned in 3D
# over the stadium and under the control zone, verified, with its three figures; paper mode
# refuses it, naming the option.
phplan_plan_test(spatial 0 VERIFY ARGS ${data}/over-the-low-zone.json
                 FILES report.json scenario.json UAV1.csv UAV2.csv plan.png profiles.png plan3d.png
                 OUTPUT "solved, common length")
# A climbing UAV stretched 30 % to a level one's length (ClimbAndLevel), verified.
phplan_plan_test(spatial_stretch_climb 0 VERIFY ARGS ${data}/spatial-stretch-climb.json
                 FILES report.json scenario.json LONG.csv CLIMB.csv OUTPUT "solved, common length 520")
phplan_plan_test(spatial_paper 2 NOTHING ARGS ${data}/over-the-low-zone.json --mode paper OUTPUT "--mode: a spatial scenario")
phplan_plan_test(unsafe_start 2 NOTHING ARGS ${data}/near-zone-scenario.json OUTPUT "uavs\\[1\\]\\.start: .*no path can be safe")
