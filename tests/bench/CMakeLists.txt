# Benchmarks (Google Benchmark). Not run by ctest.
