find_package(benchmark REQUIRED)

# NODE inference: forward pass, Euler and RK4 steps (tools/bench/node.md has the commands).
ildvs_executable(bench_node SOURCES bench_node.cpp DEPS ildvs_node benchmark::benchmark)
