// zoo_bench: Google Benchmark entry point. Each bench_*.cpp registers its own benchmarks.
#include <benchmark/benchmark.h>

BENCHMARK_MAIN();
