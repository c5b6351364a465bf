# Benchmarks (core_bench: Google Benchmark; dds_bench: its own multi-process driver). Not run by
# ctest: tests/bench/run_all.sh runs them all (docs/PERFORMANCE.md).
find_package(benchmark REQUIRED)

# core_bench: the control law (one robot's share, the whole team) and the central simulator.
add_executable(core_bench core_bench.cc)
target_link_libraries(core_bench PRIVATE mocam_core benchmark::benchmark mocam_warnings)
set_target_properties(core_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/bench)

# dds_bench: mocam's DDS path against a bare Fast DDS ping-pong (latency), and lock-step
# throughput of `mocam run` against the bound of the bare round trip. Needs the DDS services.
if(TARGET mocam_services)
  add_executable(dds_bench dds_bench.cc)
  target_link_libraries(dds_bench PRIVATE mocam_services mocam_dds mocam_runtime mocam_core
                        CLI11::CLI11 nlohmann_json::nlohmann_json mocam_warnings)
  target_compile_definitions(dds_bench PRIVATE MOCAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(dds_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/bench)
  # Not benchmarks but networked tests of what the benchmarks stand on: the bare lock-step
  # exchange must complete (every sample of every stage delivered, loopback only). With its
  # robots writing from their main thread while Fast DDS's threads receive, the generated type
  # support's getKey (not thread-safe) made it fail in 6 of 6 runs (a rejected sample or a write
  # failing with TIMEOUT); with dds::KeySafeType it completes. Domain 214: no other test's
  # (docs/DDS.md).
  add_test(NAME bench.exchange_paper1_main_thread_writes
           COMMAND dds_bench exchange --main-thread-writes --steps 2000 --domain 214
                   --scenario ${PROJECT_SOURCE_DIR}/deploy/scenarios/paper-scenario-1.yaml)
  add_test(NAME bench.exchange_eight_robots
           COMMAND dds_bench exchange --steps 200 --domain 214
                   --scenario ${PROJECT_SOURCE_DIR}/deploy/scenarios/eight-robots-obstacles.yaml)
  set_tests_properties(bench.exchange_paper1_main_thread_writes bench.exchange_eight_robots
                       PROPERTIES LABELS dds RUN_SERIAL TRUE TIMEOUT 180)
endif()

# scale_bench: N robot processes of `mocam run --mode realtime` on one host: missed control
# periods, CPU and memory per process, time to ready (driver: tests/bench/scale.sh). It creates
# no DDS participant itself, but measures the DDS services, so it is built with them.
if(TARGET mocam_services)
  add_executable(scale_bench scale_bench.cc)
  target_link_libraries(scale_bench PRIVATE mocam_core CLI11::CLI11 nlohmann_json::nlohmann_json
                        mocam_warnings)
  set_target_properties(scale_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/bench)
endif()
