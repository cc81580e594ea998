# Google Benchmark executables; figures go to docs/benchmarks.md with the command that produced them.
find_package(benchmark REQUIRED)

function(ildvs_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  ildvs_executable(${name} SOURCES ${ARG_SOURCES} DEPS ${ARG_DEPS} benchmark::benchmark)
endfunction()

ildvs_benchmark(bench_core SOURCES bench_core.cpp DEPS ildvs_core)
