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
# A NODE model file of the paper's size for tools/scripts/bench-controld (timing only).
ildvs_executable(make_bench_model SOURCES make_bench_model.cpp DEPS ildvs_node ildvs_cli)
# Not Google Benchmark: whole frames through the perception loop, reported as a table (docs/benchmarks.md).
ildvs_executable(bench_perception SOURCES bench_perception.cpp DEPS ildvs_perception ildvs_cli ildvs_test_headers)
target_compile_definitions(bench_perception PRIVATE
  ILDVS_TEST_MODELS_DIR="${PROJECT_SOURCE_DIR}/third_party_models"
  ILDVS_TEST_SAMPLE_DATA_DIR="/usr/share/doc/opencv-doc/examples/data"
  ILDVS_TEST_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
target_link_libraries(bench_perception PRIVATE GTest::gtest)
# The box trackers' cost (KCF/MIL/CSRT from opencv_tracking against the optical-flow one), docs/perception.md.
ildvs_executable(bench_box_trackers SOURCES bench_box_trackers.cpp DEPS ildvs_perception ildvs_cli ildvs_test_headers opencv_tracking)
target_compile_definitions(bench_box_trackers PRIVATE
  ILDVS_TEST_MODELS_DIR="${PROJECT_SOURCE_DIR}/third_party_models"
  ILDVS_TEST_SAMPLE_DATA_DIR="/usr/share/doc/opencv-doc/examples/data"
  ILDVS_TEST_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
target_link_libraries(bench_box_trackers PRIVATE GTest::gtest)
ildvs_benchmark(bench_bus SOURCES bench_bus.cpp DEPS ildvs_bus_io ildvs_test_headers)
