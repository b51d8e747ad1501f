# The planner: scenario input, the planning modes, plan reports and outputs, the CLI.

# The built-in sample scenario is embedded in the binary at configure time.
set(PHPLAN_DEFAULT_SCENARIO ${CMAKE_CURRENT_SOURCE_DIR}/default_scenario.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PHPLAN_DEFAULT_SCENARIO})
file(READ ${PHPLAN_DEFAULT_SCENARIO} PHPLAN_DEFAULT_SCENARIO_JSON)
configure_file(default_scenario.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/default_scenario.cpp @ONLY)

add_library(phplan_planner STATIC
  scenario.cpp
  report.cpp
  verify.cpp
  zone_index.cpp
  uav_problem.cpp
  path_search.cpp
  fleet_separation.cpp
  common_length.cpp
  optimal_planner.cpp
  paper_pipeline.cpp
  plan.cpp
  chain_path.cpp
  via_route.cpp
  trajectory.cpp
  plan_output.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/default_scenario.cpp)
target_include_directories(phplan_planner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(phplan_planner PUBLIC phplan_kernel nlohmann_json::nlohmann_json)

add_executable(phplan phplan_main.cpp)
target_link_libraries(phplan PRIVATE phplan_planner CLI11::CLI11)
