# Micro-benchmarks of the solver core (not tests: no ctest entry). See bench/README.md.
if(benchmark_FOUND)
  add_executable(nappe_bench bench_core.cpp)
  target_link_libraries(nappe_bench PRIVATE nappe_core benchmark::benchmark)
else()
  message(STATUS "Google Benchmark not found: nappe_bench is not built")
endif()
