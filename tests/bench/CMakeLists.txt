# Benchmarks (Google Benchmark). Not run by ctest; see docs/PERFORMANCE.md for how to run them.
find_package(benchmark REQUIRED)

# core_bench: the control law (one robot's share, the whole team) and the central simulator.
add_executable(core_bench core_bench.cc)
target_link_libraries(core_bench PRIVATE mocam_core benchmark::benchmark mocam_warnings)
set_target_properties(core_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/bench)
