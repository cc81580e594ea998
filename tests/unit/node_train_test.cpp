// NODE training: the exact gradient against finite differences, Adam's step, reproducibility, the worker
// pool.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <numbers>

#include "node_train/adam.hpp"
#include "node_train/demo_csv.hpp"
#include "node_train/fork_join.hpp"
#include "node_train/preprocess.hpp"
#include "node_train/segment_loss.hpp"
#include "node_train/trainer.hpp"

namespace ildvs::node_train {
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
void check_gradient(node::OdeMethod method, double h, double relative_eps) {
  TrainOptions o;
  o.hidden = {24, 24};
  const node::MlpParams<double> params = initial_network(o).cast<double>();
  const int segment = 12, t0 = 150;
  std::vector<SegmentLoss<double>::Trajectory> demos;
  std::vector<const SegmentLoss<double>::Trajectory*> ptrs;
  for (const auto& d : cup().demos)
    demos.push_back(d);
  for (const auto& d : demos)
    ptrs.push_back(&d);
  SegmentLoss<double> loss(params.sizes(), 4, segment, method);
  node::MlpParams<double> grad(params.sizes());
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
      node::MlpParams<double> p = params;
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
  check_gradient(node::OdeMethod::euler, 1.0 / 499.0, 1e-6);
  check_gradient(node::OdeMethod::euler, 0.1, 1e-7);
}
TEST(SegmentGradient, Rk4MatchesFiniteDifferences) {
  check_gradient(node::OdeMethod::rk4, 1.0 / 499.0, 1e-6);
  check_gradient(node::OdeMethod::rk4, 0.1, 1e-7);
}

TEST(SegmentGradient, FloatAgreesWithDouble) {
  TrainOptions o;
  o.hidden = {64, 64};
  const node::MlpParams<float> pf = initial_network(o);
  const node::MlpParams<double> pd = pf.cast<double>();
  std::vector<SegmentLoss<float>::Trajectory> df;
  std::vector<const SegmentLoss<float>::Trajectory*> pfs;
  std::vector<const SegmentLoss<double>::Trajectory*> pds;
  for (const auto& d : cup().demos)
    df.emplace_back(d.cast<float>());
  for (std::size_t i = 0; i < df.size(); ++i)
    pfs.push_back(&df[i]), pds.push_back(&cup().demos[i]);
  SegmentLoss<float> lf(pf.sizes(), 4, 30, node::OdeMethod::euler);
  SegmentLoss<double> ld(pd.sizes(), 4, 30, node::OdeMethod::euler);
  node::MlpParams<float> gf(pf.sizes());
  node::MlpParams<double> gd(pd.sizes());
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

TEST(Adam, LearningRateScaleShortensTheStep) {
  Adam full(1, AdamOptions{0.1}), half(1, AdamOptions{0.1});
  float a = 1.0f, b = 1.0f;
  const float g = 2.0f;
  full.begin_step();
  full.update(&a, &g, 0, 1);
  half.begin_step(0.25);
  half.update(&b, &g, 0, 1);
  EXPECT_NEAR(1.0f - a, 0.1f, 1e-6f);
  EXPECT_NEAR(1.0f - b, 0.025f, 1e-6f);
}

// The start offset moves only x̂_0: the loss equals that of the same segment cut from trajectories whose
// sample t0 was moved by hand, and so does the gradient.
TEST(SegmentLoss, StartOffsetIsTheSameAsAMovedFirstSample) {
  TrainOptions o;
  o.hidden = {16, 16};
  const node::MlpParams<double> params = initial_network(o).cast<double>();
  const int t0 = 200, segment = 10;
  SegmentLoss<double>::Matrix offset(node::kStateSize, 4);
  for (int b = 0; b < 4; ++b) {
    for (int i = 0; i < node::kStateSize; ++i)
      offset(i, b) = 0.5 * (i + 1) * (b % 2 ? 1.0 : -1.0);
  }
  std::vector<SegmentLoss<double>::Trajectory> moved;
  std::vector<const SegmentLoss<double>::Trajectory*> plain, shifted;
  for (int b = 0; b < 4; ++b) {
    moved.push_back(cup().demos[static_cast<std::size_t>(b)]);
    moved.back().col(t0) += offset.col(b);
  }
  for (int b = 0; b < 4; ++b)
    plain.push_back(&cup().demos[static_cast<std::size_t>(b)]), shifted.push_back(&moved[b]);
  SegmentLoss<double> loss(params.sizes(), 4, segment, node::OdeMethod::euler);
  node::MlpParams<double> g_offset(params.sizes()), g_moved(params.sizes()), g_plain(params.sizes());
  const double with_offset = loss.evaluate(params, plain, t0, 1.0 / 499.0, &g_offset, &offset);
  const double with_moved = loss.evaluate(params, shifted, t0, 1.0 / 499.0, &g_moved);
  const double without = loss.evaluate(params, plain, t0, 1.0 / 499.0, &g_plain);
  EXPECT_DOUBLE_EQ(with_offset, with_moved);
  EXPECT_NE(with_offset, without);
  for (std::size_t i = 0; i < g_offset.size(); ++i)
    ASSERT_DOUBLE_EQ(g_offset.data()[i], g_moved.data()[i]) << i;
  const SegmentLoss<double>::Matrix wrong = SegmentLoss<double>::Matrix::Zero(node::kStateSize, 3);
  EXPECT_THROW(loss.evaluate(params, plain, t0, 1.0 / 499.0, nullptr, &wrong), std::invalid_argument);
}

// The authors' recipe is the special case with no noise, no goal hold and a constant rate: it takes other
// steps than the default, and each of the three changes the model.
TEST(Trainer, RobustRecipeOptionsEachChangeTheModel) {
  TrainOptions o;
  o.hidden = {16, 16};
  o.iterations = 40;
  o.threads = 1;
  const auto recipe = node::encode_model(train(cup(), o).model);
  TrainOptions authors = o;
  authors.start_noise = {};
  authors.goal_hold = 0;
  authors.lr_decay = 0.0;
  const node::NodeModel plain = train(cup(), authors).model;
  EXPECT_EQ(plain.training.goal_hold, 0u);
  EXPECT_EQ(plain.training.noise_position_cm, 0.0);
  TrainOptions a = authors, b = authors, c = authors;
  a.start_noise = o.start_noise;
  b.goal_hold = o.goal_hold;
  c.lr_decay = o.lr_decay;
  for (const TrainOptions* changed : {&a, &b, &c})
    EXPECT_NE(node::encode_model(train(cup(), *changed).model), node::encode_model(plain));
  EXPECT_NE(recipe, node::encode_model(plain));
  const node::NodeModel m = node::decode_model(recipe, "memory");
  EXPECT_EQ(m.training.noise_features, 5.0);
  EXPECT_EQ(m.training.noise_position_cm, 2.0);
  EXPECT_EQ(m.training.noise_orientation_deg, 3.75);
  EXPECT_EQ(m.training.goal_hold, 100u);
  EXPECT_EQ(m.training.lr_decay, 0.5);
}

TEST(Trainer, ModelCarriesTheDemonstrationsEnvelope) {
  TrainOptions o;
  o.hidden = {8};
  o.iterations = 1;
  o.envelope = {25.0, 10.0, 20.0};
  const node::NodeModel m = train(cup(), o).model;
  node::StateVector lo = node::StateVector::Constant(1e300), hi = node::StateVector::Constant(-1e300);
  for (const auto& d : cup().demos) {
    lo = lo.cwiseMin(d.rowwise().minCoeff());
    hi = hi.cwiseMax(d.rowwise().maxCoeff());
  }
  EXPECT_EQ(m.envelope.lower, lo);
  EXPECT_EQ(m.envelope.upper, hi);
  for (int i = 0; i < 4; ++i)
    EXPECT_EQ(m.envelope.margin[i], 25.0);
  for (int i = 4; i < 7; ++i)
    EXPECT_DOUBLE_EQ(m.envelope.margin[i], 10.0);  // cm are state units
  for (int i = 7; i < 10; ++i)
    EXPECT_NEAR(m.envelope.margin[i], 100.0 * 0.5 * 20.0 * std::numbers::pi / 180.0,
                1e-12);  // 17.45: half-angle ×100
  // Every demonstration sample is inside.
  for (const auto& d : cup().demos) {
    for (Eigen::Index k = 0; k < d.cols(); ++k)
      ASSERT_TRUE(node::check_envelope(m.envelope, d.col(k)).inside) << k;
  }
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
    const auto a = node::encode_model(train(cup(), o).model);
    const auto b = node::encode_model(train(cup(), o).model);
    EXPECT_EQ(a, b) << threads << " thread(s)";
  }
  o.threads = 2;
  const auto two = train(cup(), o).model;
  o.seed += 1;
  const auto other_seed = train(cup(), o).model;
  EXPECT_NE(node::encode_model(two), node::encode_model(other_seed));
}

TEST(Trainer, RejectsOptionsThatDoNotFitTheData) {
  TrainOptions o;
  o.iterations = 1;
  o.segment_length = 501;
  EXPECT_THROW(train(cup(), o), std::invalid_argument);
  o.segment_length = 30;
  o.threads = 0;
  EXPECT_THROW(train(cup(), o), std::invalid_argument);
  o.threads = 1;
  o.start_noise.position_cm = -1.0;
  EXPECT_THROW(train(cup(), o), std::invalid_argument);
  o.start_noise.position_cm = 1.0;
  o.lr_decay = 1.5;
  EXPECT_THROW(train(cup(), o), std::invalid_argument);
  o.lr_decay = 0.5;
  o.goal_hold = -1;
  EXPECT_THROW(train(cup(), o), std::invalid_argument);
  o.goal_hold = 0;
  o.envelope.position_cm = 0.0;
  EXPECT_THROW(train(cup(), o), std::invalid_argument);
}

}  // namespace
}  // namespace ildvs::node_train
