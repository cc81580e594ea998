// Cost of the control-law core per call: what the 1 kHz loop pays for the primary task.
#include <benchmark/benchmark.h>

#include "core/box_features.hpp"
#include "core/interaction.hpp"
#include "core/schemes.hpp"

namespace ildvs {
namespace {

const CameraIntrinsics kCamera{600.0, 600.0, 320.0, 240.0, 640, 480};

CornerFeatures desired() {
  return corner_features(Box{245, 165, 395, 315});
}

CornerFeatures current(double scale) {
  CornerFeatures s = desired();
  s += scale * (CornerFeatures() << 3, -1, 2, 4, -2, 1, 1, -3).finished();
  return s;
}

void BM_InteractionMatrix(benchmark::State& state) {
  const CornerFeatures s = current(10.0);
  const DepthPolicy depth = DepthPolicy::from_object_size(0.1);
  for (auto _ : state) {
    InteractionResult r = corner_interaction(s, kCamera, depth);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_InteractionMatrix);

// η ≈ 6, 37 and 180 px: classic only, blended (both laws), large projection only.
void BM_SwitchedLaw(benchmark::State& state) {
  const CornerFeatures s = current(static_cast<double>(state.range(0)) / 10.0);
  const CornerFeatures e = s - desired();
  const InteractionMatrix L = corner_interaction(s, kCamera, DepthPolicy::constant(0.4)).L;
  Twist sigma;
  sigma << 0.02, -0.01, 0.03, 0.1, -0.2, 0.3;
  const LawParams params;
  for (auto _ : state) {
    LawResult r = primary_law(e, L, sigma, params);
    benchmark::DoNotOptimize(r);
  }
  state.SetLabel("eta " + std::to_string(static_cast<int>(e.norm())) + " px");
}
BENCHMARK(BM_SwitchedLaw)->Arg(10)->Arg(62)->Arg(300);

// The whole scheme: interaction matrix, frame changes, σ split, switched law.
void BM_IldvsScheme(benchmark::State& state) {
  SchemeParams p;
  p.camera = kCamera;
  p.depth = DepthPolicy::from_object_size(0.1);
  p.ee_T_cam = {Eigen::Vector3d(0.05, 0.0, 0.1),
                Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()))};
  SchemeInput in;
  in.desired = desired();
  in.features = current(6.2);  // blended: the most expensive branch
  in.sigma_base << 0.02, -0.01, 0.03, 0.1, -0.2, 0.3;
  for (auto _ : state) {
    SchemeOutput out = compute_scheme(in, p);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_IldvsScheme);

}  // namespace
}  // namespace ildvs

BENCHMARK_MAIN();
