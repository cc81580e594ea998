# Google Benchmark executables; figures go to docs/benchmarks.md with the command that produced them.
find_package(benchmark REQUIRED)

function(ildvs_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  ildvs_executable(${name} SOURCES ${ARG_SOURCES} DEPS ${ARG_DEPS} benchmark::benchmark)
endfunction()

ildvs_benchmark(bench_core SOURCES bench_core.cpp DEPS ildvs_core)
# NODE inference: forward pass, Euler and RK4 steps.
ildvs_benchmark(bench_node SOURCES bench_node.cpp DEPS ildvs_node)
# NODE training: one iteration's gradient (Euler, RK4; batch of 4 or 2 demonstrations), one Adam step.
ildvs_benchmark(bench_node_train SOURCES bench_node_train.cpp DEPS ildvs_node_train)
target_compile_definitions(bench_node_train PRIVATE ILDVS_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
