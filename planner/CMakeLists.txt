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
  sweep.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/default_scenario.cpp)
add_library(phplan::planner ALIAS phplan_planner)
set_target_properties(phplan_planner PROPERTIES EXPORT_NAME planner POSITION_INDEPENDENT_CODE ON)
target_include_directories(phplan_planner PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(phplan_planner PUBLIC phplan_kernel nlohmann_json::nlohmann_json)
install(TARGETS phplan_planner EXPORT phplanTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
# The public surface (docs/library.md); the planning internals (uav_problem.h, path_search.h,
# zone_index.h, fleet_separation.h, common_length.h, plan_stages.h) stay private.
phplan_public_headers(scenario.h report.h plan.h verify.h trajectory.h plan_output.h sweep.h)

add_executable(phplan phplan_main.cpp)
target_link_libraries(phplan PRIVATE phplan_planner phplan_figures CLI11::CLI11)
install(TARGETS phplan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
