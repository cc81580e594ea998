// NODE training: the exact gradient against finite differences, Adam's step, reproducibility, the worker
// pool.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

#include "node_train/adam.hpp"
#include "node_train/demo_csv.hpp"
#include "node_train/fork_join.hpp"
#include "node_train/preprocess.hpp"
#include "node_train/segment_loss.hpp"
#include "node_train/trainer.hpp"

namespace ildvs::node {
namespace {

const TrainingData& cup() {
  static const TrainingData data = preprocess(load_demo_csv(ILDVS_DATA_DIR "/demos/cup_train.csv"), {});
  return data;
}

// dL/dθ of every parameter group (W and b of each layer) against central differences, in double precision.
// The training step h = 1/499 makes cross-stage terms of RK4 small (a wrong stage coefficient moves the
// gradient by only ~1e-5), so the check also runs with a large step, where every term counts. Its larger
// excursions put more ReLU inputs near zero, so it takes a smaller difference step (no unit may switch within
// ±eps; first-layer inputs are ~100); at h = 1/499 the larger step keeps round-off (~1e-16·L/eps) down.
void check_gradient(OdeMethod method, double h, double relative_eps) {
  TrainOptions o;
  o.hidden = {24, 24};
  const MlpParams<double> params = initial_network(o).cast<double>();
  const int segment = 12, t0 = 150;
  std::vector<SegmentLoss<double>::Trajectory> demos;
  std::vector<const SegmentLoss<double>::Trajectory*> ptrs;
  for (const auto& d : cup().demos)
    demos.push_back(d);
  for (const auto& d : demos)
    ptrs.push_back(&d);
  SegmentLoss<double> loss(params.sizes(), 4, segment, method);
  MlpParams<double> grad(params.sizes());
  const double l0 = loss.evaluate(params, ptrs, t0, h, &grad);
  ASSERT_GT(l0, 1.0);

  struct Group {
    std::string name;
    std::size_t offset, count;
  };
  std::vector<Group> groups;
  for (int l = 0; l < params.layer_count(); ++l) {
    groups.push_back({"W" + std::to_string(l),
                      static_cast<std::size_t>(params.weight(l).data() - params.data()),
                      static_cast<std::size_t>(params.weight(l).size())});
    groups.push_back({"b" + std::to_string(l),
                      static_cast<std::size_t>(params.bias(l).data() - params.data()),
                      static_cast<std::size_t>(params.bias(l).size())});
  }
  for (const auto& g : groups) {
    double diff2 = 0.0, norm2 = 0.0;
    const std::size_t stride = std::max<std::size_t>(1, g.count / 40);  // about 40 entries of each group
    for (std::size_t i = g.offset; i < g.offset + g.count; i += stride) {
      MlpParams<double> p = params;
      const double eps = relative_eps * std::max(1.0, std::abs(p.data()[i]));
      p.data()[i] = params.data()[i] + eps;
      const double up = loss.evaluate(p, ptrs, t0, h, nullptr);
      p.data()[i] = params.data()[i] - eps;
      const double down = loss.evaluate(p, ptrs, t0, h, nullptr);
      const double fd = (up - down) / (2 * eps);
      diff2 += (fd - grad.data()[i]) * (fd - grad.data()[i]);
      norm2 += grad.data()[i] * grad.data()[i];
    }
    ASSERT_GT(norm2, 0.0) << g.name;
    EXPECT_LT(std::sqrt(diff2 / norm2), 1e-4) << to_string(method) << " h " << h << " " << g.name;
  }
}

TEST(SegmentGradient, EulerMatchesFiniteDifferences) {
  check_gradient(OdeMethod::euler, 1.0 / 499.0, 1e-6);
  check_gradient(OdeMethod::euler, 0.1, 1e-7);
}
TEST(SegmentGradient, Rk4MatchesFiniteDifferences) {
  check_gradient(OdeMethod::rk4, 1.0 / 499.0, 1e-6);
  check_gradient(OdeMethod::rk4, 0.1, 1e-7);
}

TEST(SegmentGradient, FloatAgreesWithDouble) {
  TrainOptions o;
  o.hidden = {64, 64};
  const MlpParams<float> pf = initial_network(o);
  const MlpParams<double> pd = pf.cast<double>();
  std::vector<SegmentLoss<float>::Trajectory> df;
  std::vector<const SegmentLoss<float>::Trajectory*> pfs;
  std::vector<const SegmentLoss<double>::Trajectory*> pds;
  for (const auto& d : cup().demos)
    df.emplace_back(d.cast<float>());
  for (std::size_t i = 0; i < df.size(); ++i)
    pfs.push_back(&df[i]), pds.push_back(&cup().demos[i]);
  SegmentLoss<float> lf(pf.sizes(), 4, 30, OdeMethod::euler);
  SegmentLoss<double> ld(pd.sizes(), 4, 30, OdeMethod::euler);
  MlpParams<float> gf(pf.sizes());
  MlpParams<double> gd(pd.sizes());
  const double a = lf.evaluate(pf, pfs, 10, 1.0f / 499.0f, &gf);
  const double b = ld.evaluate(pd, pds, 10, 1.0 / 499.0, &gd);
  EXPECT_NEAR(a / b, 1.0, 1e-5);
  double diff = 0.0, norm = 0.0;
  for (std::size_t i = 0; i < gd.size(); ++i) {
    diff += std::pow(gf.data()[i] - gd.data()[i], 2);
    norm += gd.data()[i] * gd.data()[i];
  }
  EXPECT_LT(std::sqrt(diff / norm), 1e-4);
}

TEST(Adam, TakesPyTorchsFirstSteps) {
  // With bias correction the first step moves each parameter by lr·sign(g) (up to ε).
  Adam adam(2, AdamOptions{0.1});
  float p[2] = {1.0f, -2.0f};
  const float g[2] = {3.0f, -0.5f};
  adam.begin_step();
  adam.update(p, g, 0, 2);
  EXPECT_NEAR(p[0], 0.9f, 1e-6f);
  EXPECT_NEAR(p[1], -1.9f, 1e-6f);
  // Second step, gradient 1 then: m = 0.9·0.3·… computed by hand from PyTorch's formulas.
  const float g2[2] = {1.0f, 1.0f};
  adam.begin_step();
  adam.update(p, g2, 0, 2);
  const double m = 0.9 * 0.1 * 3.0 + 0.1 * 1.0, v = 0.999 * 0.001 * 9.0 + 0.001 * 1.0;
  const double step = 0.1 / (1 - 0.81) * m / (std::sqrt(v) / std::sqrt(1 - 0.998001) + 1e-8);
  EXPECT_NEAR(p[0], 0.9 - step, 5e-6);  // float arithmetic; the step itself is 0.087
}

TEST(ForkJoin, RunsEveryIndexOnceAndRethrows) {
  ForkJoin pool(3);
  std::atomic<int> mask{0};
  for (int round = 0; round < 100; ++round) {
    mask = 0;
    pool.run([&](int i) { mask.fetch_or(1 << i); });
    ASSERT_EQ(mask.load(), 7);
  }
  EXPECT_THROW(pool.run([](int i) {
    if (i == 2) throw std::runtime_error("worker failed");
  }),
               std::runtime_error);
  pool.run([&](int i) { mask.fetch_or(1 << (i + 3)); });  // still usable
  EXPECT_EQ(mask.load() >> 3, 7);
}

TEST(Trainer, SameSeedAndThreadsGiveTheSameModelBytes) {
  TrainOptions o;
  o.hidden = {32, 32};
  o.iterations = 60;
  for (const int threads : {1, 2}) {
    o.threads = threads;
    const auto a = encode_model(train(cup(), o).model);
    const auto b = encode_model(train(cup(), o).model);
    EXPECT_EQ(a, b) << threads << " thread(s)";
  }
  o.threads = 2;
  const auto two = train(cup(), o).model;
  o.seed += 1;
  const auto other_seed = train(cup(), o).model;
  EXPECT_NE(encode_model(two), encode_model(other_seed));
}

TEST(Trainer, RejectsOptionsThatDoNotFitTheData) {
  TrainOptions o;
  o.iterations = 1;
  o.segment_length = 501;
  EXPECT_THROW(train(cup(), o), std::invalid_argument);
  o.segment_length = 30;
  o.threads = 0;
  EXPECT_THROW(train(cup(), o), std::invalid_argument);
}

}  // namespace
}  // namespace ildvs::node
