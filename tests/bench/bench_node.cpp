// NODE inference costs: one network evaluation (10-256-256-10, float32) and one control-period step of the
// integrator with Euler and RK4. Baseline in the same run: one 256×256 float matrix-vector product, the
// network's dominant term, so the ratio says how far the whole forward pass is from its largest single
// product.
#include <benchmark/benchmark.h>

#include "../unit/node_test_model.hpp"
#include "node/node_integrator.hpp"

namespace {

using namespace ildvs;
using namespace ildvs::node;

void BM_Gemv256Baseline(benchmark::State& state) {
  const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> w =
      Eigen::MatrixXf::Random(256, 256);
  Eigen::VectorXf x = Eigen::VectorXf::Random(256), y(256);
  for (auto _ : state) {
    y.noalias() = w * x;
    benchmark::DoNotOptimize(y.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Gemv256Baseline);

void BM_NodeForward(benchmark::State& state) {
  const NodeModel model = testing::make_test_model(1, 256);
  MlpEvaluator net(model.network);
  Eigen::VectorXf x = Eigen::VectorXf::Random(kStateSize) * 50.0f;
  for (auto _ : state) {
    const Eigen::VectorXf& y = net(x);
    benchmark::DoNotOptimize(y.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_NodeForward);

void BM_NodeStep(benchmark::State& state) {
  NodeModel model = testing::make_test_model(1, 256);
  model.method = state.range(0) == 0 ? OdeMethod::euler : OdeMethod::rk4;
  NodeIntegrator node(model);
  node.reset(testing::test_start_features(), testing::test_start_pose());
  int k = 0;
  for (auto _ : state) {
    if (++k == 10000) {  // stay within the demonstrated time span
      node.reset(testing::test_start_features(), testing::test_start_pose());
      k = 0;
    }
    const NodeStep s = node.step(1e-3);
    benchmark::DoNotOptimize(s);
  }
  state.SetLabel(to_string(model.method));
}
BENCHMARK(BM_NodeStep)->Arg(0)->Arg(1);

}  // namespace

BENCHMARK_MAIN();
