# The command line, above the planner and the figures (the only part that uses both).
add_executable(phplan phplan_main.cpp)
target_link_libraries(phplan PRIVATE phplan_planner phplan_figures CLI11::CLI11)
install(TARGETS phplan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
