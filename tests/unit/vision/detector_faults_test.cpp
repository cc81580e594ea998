#include "vision/detector_faults.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ildvs::vision {
namespace {

std::vector<Detection> one_box() {
  return {{Box{200, 150, 360, 270}, 41, 0.9f}};
}

// One frame of the injector on one_box() (class 41, a 640×480 image).
std::vector<Detection> faulted_box(DetectorFaultInjector& f) {
  auto d = one_box();
  f.apply(d, 41, 640, 480);
  return d;
}

TEST(DetectorFaults, NoFaultsLeaveTheDetectionsAlone) {
  DetectorFaultInjector f({});
  auto d = one_box();
  for (int i = 0; i < 100; ++i)
    f.apply(d, 41, 640, 480);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].box.u_min, 200.0);
  EXPECT_EQ(d[0].box.v_max, 270.0);
}

TEST(DetectorFaults, JitterIsUnbiasedWithTheConfiguredSpread) {
  DetectorFaults cfg;
  cfg.corner_jitter_px = 2.0;
  DetectorFaultInjector f(cfg);
  double sum = 0.0, sum2 = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const auto d = faulted_box(f);
    const double e = d[0].box.u_min - 200.0;
    sum += e;
    sum2 += e * e;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.06);  // 4 standard errors
  EXPECT_NEAR(sd, 2.0, 0.06);
}

TEST(DetectorFaults, AspectJitterKeepsTheCentre) {
  DetectorFaults cfg;
  cfg.aspect_jitter = 0.1;
  DetectorFaultInjector f(cfg);
  const auto d = faulted_box(f);
  EXPECT_NEAR(0.5 * (d[0].box.u_min + d[0].box.u_max), 280.0, 1e-9);
  EXPECT_NEAR(0.5 * (d[0].box.v_min + d[0].box.v_max), 210.0, 1e-9);
  EXPECT_NE(d[0].box.width(), 160.0);
  EXPECT_NEAR(d[0].box.width() * d[0].box.height(), 160.0 * 120.0, 1e-6);  // w·(1+a) · h/(1+a)
}

TEST(DetectorFaults, DropoutsAndFalsePositivesHappenAtTheirRates) {
  DetectorFaults cfg;
  cfg.dropout_probability = 0.2;
  cfg.false_positive_probability = 0.1;
  cfg.seed = 7;
  DetectorFaultInjector f(cfg);
  int dropped = 0, extra = 0;
  const int n = 10000;
  for (int i = 0; i < n; ++i) {
    const auto d = faulted_box(f);
    const bool has_true =
        std::any_of(d.begin(), d.end(), [](const Detection& x) { return x.box.u_min == 200.0; });
    dropped += has_true ? 0 : 1;
    for (const auto& x : d) {
      if (x.box.u_min == 200.0) continue;
      ++extra;
      EXPECT_EQ(x.class_id, 41);
      EXPECT_GE(x.box.u_min, 0.0);
      EXPECT_LE(x.box.u_max, 640.0);
      EXPECT_LE(x.box.v_max, 480.0);
    }
  }
  EXPECT_NEAR(dropped / double(n), 0.2, 0.02);
  EXPECT_NEAR(extra / double(n), 0.1, 0.015);
}

TEST(DetectorFaults, TheSameSeedGivesTheSameSequence) {
  DetectorFaults cfg;
  cfg.corner_jitter_px = 1.0;
  cfg.dropout_probability = 0.3;
  cfg.seed = 99;
  DetectorFaultInjector a(cfg), b(cfg);
  for (int i = 0; i < 50; ++i) {
    const auto x = faulted_box(a), y = faulted_box(b);
    ASSERT_EQ(x.size(), y.size());
    if (!x.empty()) {
      EXPECT_EQ(x[0].box.u_min, y[0].box.u_min);
    }
  }
  EXPECT_FALSE(is_valid(DetectorFaults{0.0, 0.0, 1.5, 0.0, 1}));
  EXPECT_FALSE(is_valid(DetectorFaults{-1.0, 0.0, 0.0, 0.0, 1}));
  EXPECT_TRUE(is_valid(cfg));
}

}  // namespace
}  // namespace ildvs::vision
