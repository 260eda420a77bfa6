find_package(benchmark REQUIRED)
# (benchmarks, one per line)
