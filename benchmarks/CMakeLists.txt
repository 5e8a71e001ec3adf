# Benchmark programs (added with the benchmarks harness).
