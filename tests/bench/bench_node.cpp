// NODE inference costs: one network evaluation (10-256-256-10, float32), one control-period step of the
// integrator with Euler and RK4, and the envelope check (alone and after an Euler step). Baseline in the same
// run: one 256×256 float matrix-vector product, the network's dominant term, so the ratio says how far the
// whole forward pass is from its largest single product.
#include <benchmark/benchmark.h>

#include "../unit/node_test_model.hpp"
#include "node/envelope.hpp"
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

// The envelope check the controller adds to each period (issue 11), on the state after a step, outside the
// bounds so the slow path (weight, block) runs.
StateEnvelope bench_envelope() {
  StateEnvelope e;
  e.lower << 34, 7, 58, 37, 38, -50, 32, -1, -6, -2;
  e.upper << 74, 58, 93, 85, 60, -32, 53, 11, 2, 74;
  e.margin << 25, 25, 25, 25, 10, 10, 10, 17.45, 17.45, 17.45;
  return e;
}

void BM_EnvelopeCheck(benchmark::State& state) {
  const StateEnvelope e = bench_envelope();
  StateVector x;
  x << 40, 20, 70, 50, 45, -30, 40, 5, -10, 30;  // two dimensions out
  for (auto _ : state) {
    benchmark::DoNotOptimize(x.data());
    const EnvelopeCheck c = check_envelope(e, x);
    benchmark::DoNotOptimize(c);
  }
}
BENCHMARK(BM_EnvelopeCheck);

void BM_NodeStepAndEnvelope(benchmark::State& state) {
  NodeModel model = testing::make_test_model(1, 256);
  model.envelope = bench_envelope();
  NodeIntegrator node(model);
  node.reset(testing::test_start_features(), testing::test_start_pose());
  int k = 0;
  for (auto _ : state) {
    if (++k == 10000) {
      node.reset(testing::test_start_features(), testing::test_start_pose());
      k = 0;
    }
    const NodeStep s = node.step(1e-3);
    const EnvelopeCheck c = check_envelope(model.envelope, node.state());
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(c);
  }
}
BENCHMARK(BM_NodeStepAndEnvelope);

}  // namespace

BENCHMARK_MAIN();
