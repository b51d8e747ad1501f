# The benchmarks' scenario generators (experiments/, header-only).
phplan_test(experiments_cluttered_fleet_test cluttered_fleet_test.cpp LIBS phplan_planner)
target_include_directories(experiments_cluttered_fleet_test PRIVATE ${CMAKE_SOURCE_DIR}/experiments)
