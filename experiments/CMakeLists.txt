find_package(benchmark REQUIRED)
add_executable(bench_hermite bench_hermite.cpp)
target_link_libraries(bench_hermite PRIVATE phplan_kernel benchmark::benchmark)
add_executable(bench_certificates bench_certificates.cpp)
target_link_libraries(bench_certificates PRIVATE phplan_kernel benchmark::benchmark)
add_executable(bench_plan bench_plan.cpp)
target_link_libraries(bench_plan PRIVATE phplan_planner benchmark::benchmark)
# CGAL's Bézier arrangement traits need its CORE number types (header-only in CGAL 5.5, on GMP).
find_package(CGAL REQUIRED COMPONENTS Core)
add_executable(bench_cgal_bezier bench_cgal_bezier.cpp)
target_link_libraries(bench_cgal_bezier PRIVATE phplan_kernel CGAL::CGAL_Core benchmark::benchmark)
add_executable(paper_figures paper_figures.cpp)
target_link_libraries(paper_figures PRIVATE phplan_figures CLI11::CLI11)
add_executable(bench_chains bench_chains.cpp)
target_link_libraries(bench_chains PRIVATE phplan_planner)
add_executable(gen_cluttered gen_cluttered.cpp)
target_link_libraries(gen_cluttered PRIVATE phplan_planner CLI11::CLI11)
add_executable(bench_cluttered bench_cluttered.cpp)
target_link_libraries(bench_cluttered PRIVATE phplan_planner)
# phplan against OMPL: benchmark only (scripts/bench.sh installs libompl-dev); the build and the
# tests never need OMPL.
find_package(ompl QUIET)
if(ompl_FOUND OR OMPL_FOUND)
  add_executable(bench_vs_ompl bench_vs_ompl.cpp)
  target_include_directories(bench_vs_ompl SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  # Only libompl itself: Debian's omplConfig also lists Boost and ODE development libraries that
  # libompl-dev does not install (libompl.so carries its own runtime dependencies).
  list(GET OMPL_LIBRARIES 0 ompl_library)
  target_link_libraries(bench_vs_ompl PRIVATE phplan_planner ${ompl_library})
endif()
add_executable(bench_city bench_city.cpp)
target_link_libraries(bench_city PRIVATE phplan_planner)
# GCC 12 reports a false -Wrestrict inside libstdc++'s std::string code (GCC bug 105329).
target_compile_options(bench_city PRIVATE -Wno-restrict)
