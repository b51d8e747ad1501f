find_package(benchmark REQUIRED)
add_executable(bench_hermite bench_hermite.cpp)
target_link_libraries(bench_hermite PRIVATE phplan_kernel benchmark::benchmark)
