# Google Benchmark executables; figures go to docs/benchmarks.md with the command that produced them.
find_package(benchmark REQUIRED)

function(ildvs_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  ildvs_executable(${name} SOURCES ${ARG_SOURCES} DEPS ${ARG_DEPS} benchmark::benchmark)
endfunction()

ildvs_benchmark(bench_core SOURCES bench_core.cpp DEPS ildvs_core)
# NODE inference: forward pass, Euler and RK4 steps.
ildvs_benchmark(bench_node SOURCES bench_node.cpp DEPS ildvs_node)
# A NODE model file of the paper's size for tools/bench-controld (timing only).
ildvs_executable(make_bench_model SOURCES make_bench_model.cpp DEPS ildvs_node ildvs_cli)
