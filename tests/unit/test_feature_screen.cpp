#include <gtest/gtest.h>

#include <limits>

#include "control/feature_screen.hpp"
#include "core/box_features.hpp"

namespace ildvs::control {
namespace {

constexpr std::int64_t now = 10'000'000'000;

FeatureLimits limits() {
  FeatureLimits l;
  l.image_width = 640;
  l.image_height = 480;
  l.margin_px = 2.0;
  l.max_age_s = 0.2;
  l.max_future_s = 0.005;
  return l;
}

FeatureSample good() {
  FeatureSample s;
  s.sequence = 5;
  s.capture_ns = now - 30'000'000;
  s.received_ns = now;
  s.valid = true;
  s.corners = corner_features({200.0, 150.0, 400.0, 350.0});
  s.image_width = 640;
  s.image_height = 480;
  return s;
}

TEST(FeatureScreen, GoodSampleIsAccepted) {
  EXPECT_EQ(screen_features(good(), now, 4, limits()), Verdict::accepted);
}

TEST(FeatureScreen, TargetLostIsAcceptedAsLost) {
  FeatureSample s = good();
  s.valid = false;
  s.corners.setZero();
  EXPECT_EQ(screen_features(s, now, 4, limits()), Verdict::target_lost);
  EXPECT_FALSE(is_rejection(Verdict::target_lost));
}

TEST(FeatureScreen, NonFiniteCornersAreRejected) {
  for (const double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    FeatureSample s = good();
    s.corners[3] = bad;
    EXPECT_EQ(screen_features(s, now, 4, limits()), Verdict::non_finite);
  }
}

TEST(FeatureScreen, OutOfImageDegenerateOrNonBoxCornersAreRejected) {
  FeatureSample s = good();
  s.corners = corner_features({-10.0, 150.0, 400.0, 350.0});  // beyond the 2 px margin
  EXPECT_EQ(screen_features(s, now, 4, limits()), Verdict::out_of_range);
  s.corners = corner_features({-1.5, 150.0, 400.0, 481.5});  // inside the margin
  EXPECT_EQ(screen_features(s, now, 4, limits()), Verdict::accepted);
  s.corners = corner_features({300.0, 150.0, 300.0, 350.0});  // zero width
  EXPECT_EQ(screen_features(s, now, 4, limits()), Verdict::out_of_range);
  s = good();
  s.corners[6] += 5.0;  // C4 no longer on the box
  EXPECT_EQ(screen_features(s, now, 4, limits()), Verdict::out_of_range);
  s = good();
  s.image_width = 1280;  // another camera
  EXPECT_EQ(screen_features(s, now, 4, limits()), Verdict::out_of_range);
}

TEST(FeatureScreen, OldAndFutureStampsAreRejectedAtTheirBounds) {
  FeatureSample s = good();
  s.capture_ns = now - 200'000'000;  // exactly max_age
  EXPECT_EQ(screen_features(s, now, 4, limits()), Verdict::accepted);
  s.capture_ns = now - 200'000'001;
  EXPECT_EQ(screen_features(s, now, 4, limits()), Verdict::too_old);
  s.capture_ns = now + 5'000'000;  // exactly max_future
  EXPECT_EQ(screen_features(s, now, 4, limits()), Verdict::accepted);
  s.capture_ns = now + 5'000'001;
  EXPECT_EQ(screen_features(s, now, 4, limits()), Verdict::future_stamped);
}

TEST(FeatureScreen, RepeatedOrOlderSequenceIsRejected) {
  EXPECT_EQ(screen_features(good(), now, 5, limits()), Verdict::sequence_regressed);
  EXPECT_EQ(screen_features(good(), now, 9, limits()), Verdict::sequence_regressed);
}

}  // namespace
}  // namespace ildvs::control
