# Fuzzing the scenario reader. Every build replays the committed corpus through the fuzz target
# (a CTest test that needs no clang); with clang and -DPHPLAN_FUZZ=ON the libFuzzer binary
# scenario_fuzzer is built too (scripts/fuzz.sh does both and runs it).
option(PHPLAN_FUZZ "Build the libFuzzer binaries (clang only)" OFF)

set(PHPLAN_SCENARIO_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/scenario)

add_executable(scenario_fuzz_replay scenario_fuzzer.cpp replay_main.cpp)
target_link_libraries(scenario_fuzz_replay PRIVATE phplan_planner)
add_test(NAME fuzz.scenario_corpus_replay COMMAND scenario_fuzz_replay ${PHPLAN_SCENARIO_CORPUS})

if(PHPLAN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PHPLAN_FUZZ=ON needs clang (CC=clang CXX=clang++)")
  endif()
  # The reader's source is compiled into the fuzzer itself, instrumented and sanitized with it,
  # so the libraries of the other targets stay as in a normal build. It needs nothing else of
  # the planner or the kernel but their headers.
  add_executable(scenario_fuzzer scenario_fuzzer.cpp ${PROJECT_SOURCE_DIR}/planner/io/scenario.cpp)
  target_include_directories(scenario_fuzzer PRIVATE ${PROJECT_SOURCE_DIR}/planner/io ${PROJECT_SOURCE_DIR}/kernel)
  target_link_libraries(scenario_fuzzer PRIVATE CGAL::CGAL PkgConfig::GMPXX PkgConfig::MPFR nlohmann_json::nlohmann_json)
  set(sanitize -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
  target_compile_options(scenario_fuzzer PRIVATE ${sanitize} -fno-omit-frame-pointer -g)
  target_link_options(scenario_fuzzer PRIVATE ${sanitize})
endif()
