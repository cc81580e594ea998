// NODE training costs: one iteration's loss and exact gradient (segment of 30 samples, the shipped cup
// demonstrations) for Euler and RK4 and for the batch one thread sees with 1 or 2 threads; one Adam step.
#include <benchmark/benchmark.h>

#include "node_train/adam.hpp"
#include "node_train/demo_csv.hpp"
#include "node_train/preprocess.hpp"
#include "node_train/segment_loss.hpp"
#include "node_train/trainer.hpp"

namespace {

using namespace ildvs::node;
using namespace ildvs::node_train;

const TrainingData& cup() {
  static const TrainingData data = preprocess(load_demo_csv(ILDVS_DATA_DIR "/demos/cup_train.csv"), {});
  return data;
}

// Args: batch (demonstrations per thread), method (0 Euler, 1 RK4).
void BM_SegmentGradient(benchmark::State& state) {
  const int batch = static_cast<int>(state.range(0));
  const OdeMethod method = state.range(1) == 0 ? OdeMethod::euler : OdeMethod::rk4;
  TrainOptions o;
  const MlpParams<float> params = initial_network(o);
  MlpParams<float> grad(params.sizes());
  std::vector<SegmentLoss<float>::Trajectory> demos;
  std::vector<const SegmentLoss<float>::Trajectory*> ptrs;
  for (int i = 0; i < batch; ++i)
    demos.emplace_back(cup().demos[static_cast<std::size_t>(i)].cast<float>());
  for (const auto& d : demos)
    ptrs.push_back(&d);
  SegmentLoss<float> loss(params.sizes(), batch, 30, method);
  int t0 = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(loss.evaluate(params, ptrs, t0, 1.0f / 499.0f, &grad));
    t0 = (t0 + 37) % 470;
  }
  state.SetLabel(to_string(method) + ", batch " + std::to_string(batch));
}
BENCHMARK(BM_SegmentGradient)->Args({4, 0})->Args({2, 0})->Args({4, 1})->Unit(benchmark::kMicrosecond);

void BM_AdamStep(benchmark::State& state) {
  const MlpParams<float> p0 = initial_network({});
  MlpParams<float> p = p0;
  const MlpParams<float> g = p0;
  Adam adam(p.size(), {});
  for (auto _ : state) {
    adam.begin_step();
    adam.update(p.data(), g.data(), 0, p.size());
    benchmark::DoNotOptimize(p.data());
  }
}
BENCHMARK(BM_AdamStep)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
