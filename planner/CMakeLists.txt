# The planner, in the order data flows through it (docs/architecture.md):
#   io/     scenario input, plan reports, trajectories, the output directory
#   route/  one UAV's global route around the zones
#   path/   one UAV's paths: candidates, searches over (c0, c5), chains, certified decisions
#   fleet/  the fleet: the planning modes, common length, separation
#   spatial/ spatial (3D) scenarios: the 3D length bound, the spatial planner
#   plan.*, verify.*, sweep.* the entry points the CLI (app/) and the Python module call.

# The built-in sample scenario is embedded in the binary at configure time.
set(PHPLAN_DEFAULT_SCENARIO ${CMAKE_CURRENT_SOURCE_DIR}/io/default_scenario.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PHPLAN_DEFAULT_SCENARIO})
file(READ ${PHPLAN_DEFAULT_SCENARIO} PHPLAN_DEFAULT_SCENARIO_JSON)
configure_file(io/default_scenario.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/default_scenario.cpp @ONLY)

add_library(phplan_planner STATIC
  io/scenario.cpp
  io/report.cpp
  io/trajectory.cpp
  io/plan_output.cpp
  io/ed269_zones.cpp
  route/route_search.cpp
  path/zone_index.cpp
  path/uav_problem.cpp
  path/path_search.cpp
  path/chain_path.cpp
  fleet/fleet_separation.cpp
  fleet/common_length.cpp
  fleet/deconfliction.cpp
  fleet/optimal_planner.cpp
  fleet/paper_pipeline.cpp
  spatial/spatial_bound.cpp
  spatial/climb_path.cpp
  spatial/spatial_planner.cpp
  plan.cpp
  verify.cpp
  sweep.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/default_scenario.cpp)
add_library(phplan::planner ALIAS phplan_planner)
set_target_properties(phplan_planner PROPERTIES EXPORT_NAME planner POSITION_INDEPENDENT_CODE ON)
# Headers are included by name: the public ones (top and io/) for every user of the library,
# the internals (route/, path/, fleet/) for the library and its tests.
target_include_directories(phplan_planner
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/io>
         $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/route> $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/path>
         $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/fleet> $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/spatial>)
target_link_libraries(phplan_planner PUBLIC phplan_kernel nlohmann_json::nlohmann_json)
# PROJ (ED-269 zone import) stays inside io/ed269_zones.cpp.
pkg_check_modules(PROJ REQUIRED IMPORTED_TARGET proj)
target_link_libraries(phplan_planner PRIVATE PkgConfig::PROJ)
install(TARGETS phplan_planner EXPORT phplanTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
# The public surface (docs/library.md); the planning internals (uav_problem.h, path_search.h,
# zone_index.h, fleet_separation.h, common_length.h, plan_stages.h) stay private.
phplan_public_headers(io/scenario.h io/report.h io/ed269_zones.h plan.h verify.h io/trajectory.h io/plan_output.h sweep.h)

