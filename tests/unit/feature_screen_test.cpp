#include "control/feature_screen.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "clock/clock.hpp"
#include "control/feature_source.hpp"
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
  s.seq = 5;
  s.capture_mono_ns = now - 30'000'000;
  s.received_mono_ns = now;
  s.valid = true;
  s.raw_box = {200.0, 170.0, 400.0, 330.0};  // wider than tall: its square is the corners below
  s.filtered_corners = corner_features({200.0, 150.0, 400.0, 350.0});
  s.image_width = 640;
  s.image_height = 480;
  return s;
}

// Stamps at the ends of the int64 range (a hostile or broken writer): the age saturates instead of wrapping,
// so they are too old or future-stamped, never fresh.
TEST(FeatureScreen, StampsAtTheEndsOfTheRangeAreTooOldOrFutureNotWrapped) {
  constexpr auto lowest = std::numeric_limits<std::int64_t>::min();
  constexpr auto highest = std::numeric_limits<std::int64_t>::max();
  EXPECT_EQ(clock::elapsed_ns(now, lowest), highest);
  EXPECT_EQ(clock::elapsed_ns(lowest, now), lowest);
  EXPECT_EQ(clock::elapsed_ns(now, now - 5), 5);
  FeatureSample s = good();
  s.capture_mono_ns = lowest;
  EXPECT_EQ(screen_features(s, now, 4, limits()), Verdict::too_old);
  s.capture_mono_ns = highest;
  EXPECT_EQ(screen_features(s, now, 4, limits()), Verdict::future_stamped);
  EXPECT_EQ(screen_features(s, lowest, 4, limits()), Verdict::future_stamped);
}

using Admission = FeatureSourceArbiter::Admission;
constexpr std::int64_t lease = 500'000'000;

// A restarted perception is a new writer counting from 1: once the old one has been silent for the lease,
// it becomes the source and its count starts afresh, so its first sample is accepted, not "regressed".
TEST(FeatureSource, ARestartedWriterTakesOverAfterTheLeaseWithItsOwnCount) {
  FeatureSourceArbiter a(lease);
  std::int64_t t = now;
  ASSERT_EQ(a.admit(11, t), Admission::new_source);
  EXPECT_EQ(a.source_changes(), 0u);
  a.accepted(5000, t);
  t += 30'000'000;
  EXPECT_EQ(a.admit(11, t), Admission::source);
  EXPECT_EQ(a.source_last_sequence(), 5000u);
  // Writer 11 is killed; writer 12 (the restarted perception) starts publishing 100 ms later: refused while
  // the old one could still be alive, taken once it has been silent for the lease.
  EXPECT_EQ(a.admit(12, t + 100'000'000), Admission::second_writer);
  EXPECT_EQ(a.source(), 11u);
  EXPECT_EQ(a.admit(12, t + lease), Admission::new_source);
  EXPECT_EQ(a.source(), 12u);
  EXPECT_EQ(a.source_changes(), 1u);
  EXPECT_EQ(a.source_last_sequence(), 0u);
  FeatureSample s = good();
  s.seq = 1;
  EXPECT_EQ(screen_features(s, now, a.source_last_sequence(), limits()), Verdict::accepted);
}

// A second writer next to a live source is refused, whatever its numbers: one sample numbered 2⁶⁴−1 cannot
// push the source's count out of reach, and the source keeps its place.
TEST(FeatureSource, ASecondLiveWriterIsRefusedAndCannotTouchTheSourcesCount) {
  FeatureSourceArbiter a(lease);
  std::int64_t t = now;
  ASSERT_EQ(a.admit(1, t), Admission::new_source);
  a.accepted(40, t);
  for (int i = 0; i < 100; ++i) {
    t += 33'000'000;  // the source publishes at 30 Hz; the intruder in between, for 3.3 s (past the lease)
    EXPECT_EQ(a.admit(2, t - 10'000'000), Admission::second_writer) << i;
    ASSERT_EQ(a.admit(1, t), Admission::source);
    a.accepted(41 + static_cast<std::uint64_t>(i), t);
  }
  EXPECT_EQ(a.source(), 1u);
  EXPECT_EQ(a.source_last_sequence(), 140u);
  EXPECT_EQ(a.source_changes(), 0u);
  // A rejected sample of the source is still a sign of life: the intruder does not take over.
  EXPECT_EQ(a.admit(1, t + 400'000'000), Admission::source);
  EXPECT_EQ(a.admit(2, t + 800'000'000), Admission::second_writer);
}

// The source's own count jumps ahead (one sample numbered 2^64 - 2: a corrupted or wrapped sequence
// number): that sample is accepted, the next ones are regressed, and once nothing has been accepted for the
// lease the count is re-based on the next sample. Before that, a duplicate is still refused.
TEST(FeatureSource, ASourceWhoseCountJumpedAheadIsReBasedAfterTheLease) {
  FeatureSourceArbiter a(lease);
  std::int64_t t = now;
  const auto at = [&](std::uint64_t seq, std::int64_t arrival) {
    FeatureSample s = good();
    s.seq = seq;
    s.capture_mono_ns = arrival - 30'000'000;
    return screen_from_source(a, s, 7, arrival, limits());
  };
  ASSERT_TRUE(at(10, t).new_source);
  t += 33'000'000;
  EXPECT_EQ(at(std::numeric_limits<std::uint64_t>::max() - 1, t).verdict, Verdict::accepted);
  const std::int64_t jumped = t;
  for (std::uint64_t seq = 11; t + 33'000'000 < jumped + lease; ++seq) {
    t += 33'000'000;
    const SourcedVerdict v = at(seq, t);
    EXPECT_EQ(v.verdict, Verdict::sequence_regressed) << seq;
    EXPECT_FALSE(v.rebased);
  }
  t = jumped + lease;
  const SourcedVerdict v = at(30, t);
  EXPECT_TRUE(v.rebased);
  EXPECT_EQ(v.verdict, Verdict::accepted);
  EXPECT_EQ(a.source_last_sequence(), 30u);
  EXPECT_EQ(a.rebases(), 1u);
  // Counting on from there; a repeat right after is refused again, without another re-base.
  EXPECT_EQ(at(31, t + 1'000'000).verdict, Verdict::accepted);
  EXPECT_EQ(at(31, t + 2'000'000).verdict, Verdict::sequence_regressed);
  EXPECT_EQ(a.rebases(), 1u);
  EXPECT_EQ(a.source_changes(), 0u);
}

// A re-base lets no old sample in: the sample it is done on is still screened for its age.
TEST(FeatureSource, AReBaseStillRefusesAnOldSample) {
  FeatureSourceArbiter a(lease);
  FeatureSample s = good();
  s.seq = 100;
  ASSERT_EQ(screen_from_source(a, s, 7, now, limits()).verdict, Verdict::accepted);
  s.seq = 50;
  s.capture_mono_ns = now + lease - 2'000'000'000;  // captured 2 s before it arrives
  const SourcedVerdict v = screen_from_source(a, s, 7, now + lease, limits());
  EXPECT_TRUE(v.rebased);
  EXPECT_EQ(v.verdict, Verdict::too_old);
}

TEST(FeatureScreen, GoodSampleIsAccepted) {
  EXPECT_EQ(screen_features(good(), now, 4, limits()), Verdict::accepted);
}

TEST(FeatureScreen, TargetLostIsAcceptedAsLost) {
  FeatureSample s = good();
  s.valid = false;
  s.filtered_corners.setZero();
  EXPECT_EQ(screen_features(s, now, 4, limits()), Verdict::target_lost);
  EXPECT_FALSE(is_rejection(Verdict::target_lost));
}

TEST(FeatureScreen, NonFiniteBoxOrCornersAreRejected) {
  for (const double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    FeatureSample s = good();
    s.filtered_corners[3] = bad;
    EXPECT_EQ(screen_features(s, now, 4, limits()), Verdict::non_finite);
    s = good();
    s.raw_box.v_max = bad;
    EXPECT_EQ(screen_features(s, now, 4, limits()), Verdict::non_finite);
  }
}

TEST(FeatureScreen, TheRawDetectorBoxMustLieInTheImage) {
  FeatureSample s = good();
  s.raw_box = {-2.5, 150.0, 400.0, 350.0};  // beyond the 2 px margin
  EXPECT_EQ(screen_features(s, now, 4, limits()), Verdict::box_outside_image);
  s.raw_box = {200.0, 150.0, 400.0, 482.5};
  EXPECT_EQ(screen_features(s, now, 4, limits()), Verdict::box_outside_image);
  s.raw_box = {-1.5, 150.0, 400.0, 481.5};  // inside the margin
  EXPECT_EQ(screen_features(s, now, 4, limits()), Verdict::accepted);
}

TEST(FeatureScreen, SquaredCornersOutsideTheImageAreAcceptedWithinOneImageSize) {
  // The cup task's end: the raw box touches the right and bottom borders, 234 x 150 px, so its square reaches
  // 42 px below the image. The law must get it.
  FeatureSample s = good();
  s.raw_box = {406.0, 330.0, 640.0, 480.0};
  s.filtered_corners = corner_features(square(s.raw_box));
  ASSERT_GT(box_from_corners(s.filtered_corners).v_max, 480.0 + 40.0);
  EXPECT_EQ(screen_features(s, now, 4, limits()), Verdict::accepted);
  s.filtered_corners = corner_features({-640.0, -480.0, 1280.0, 960.0});  // at the bound
  EXPECT_EQ(screen_features(s, now, 4, limits()), Verdict::accepted);
  s.filtered_corners = corner_features({-641.0, 100.0, 100.0, 200.0});
  EXPECT_EQ(screen_features(s, now, 4, limits()), Verdict::corners_implausible);
  s.filtered_corners = corner_features({100.0, 100.0, 200.0, 961.0});
  EXPECT_EQ(screen_features(s, now, 4, limits()), Verdict::corners_implausible);
}

TEST(FeatureScreen, DegenerateBoxesAndNonBoxCornersAreRejected) {
  FeatureSample s = good();
  s.raw_box = {300.0, 150.0, 300.0, 350.0};  // zero width
  EXPECT_EQ(screen_features(s, now, 4, limits()), Verdict::degenerate_box);
  s.raw_box = {300.0, 150.0, 303.9, 350.0};  // thinner than min_box_px (4)
  EXPECT_EQ(screen_features(s, now, 4, limits()), Verdict::degenerate_box);
  s.raw_box = {300.0, 350.0, 400.0, 150.0};  // inverted
  EXPECT_EQ(screen_features(s, now, 4, limits()), Verdict::degenerate_box);
  s = good();
  s.filtered_corners = corner_features({300.0, 150.0, 300.0, 350.0});  // zero-width corners
  EXPECT_EQ(screen_features(s, now, 4, limits()), Verdict::corners_implausible);
  s = good();
  s.filtered_corners[6] += 5.0;  // C4 no longer on the box
  EXPECT_EQ(screen_features(s, now, 4, limits()), Verdict::corners_implausible);
  s = good();
  s.image_width = 1280;  // another camera
  EXPECT_EQ(screen_features(s, now, 4, limits()), Verdict::wrong_image_size);
}

TEST(FeatureScreen, BordersTouchedNamesTheEdgesOfATruncatedBox) {
  EXPECT_EQ(borders_touched({10, 10, 630, 470}, 640, 480, 0.5), 0);
  const std::uint8_t cup = borders_touched({403.6, 240.6, 639.9, 478.5}, 640, 480, 2.0);
  EXPECT_EQ(cup, border_right | border_bottom);
  EXPECT_EQ(border_names(cup), "right, bottom");
  EXPECT_EQ(border_names(borders_touched({-5, -5, 700, 500}, 640, 480, 0.0)), "left, top, right, bottom");
}

TEST(FeatureScreen, OldAndFutureStampsAreRejectedAtTheirBounds) {
  FeatureSample s = good();
  s.capture_mono_ns = now - 200'000'000;  // exactly max_age
  EXPECT_EQ(screen_features(s, now, 4, limits()), Verdict::accepted);
  s.capture_mono_ns = now - 200'000'001;
  EXPECT_EQ(screen_features(s, now, 4, limits()), Verdict::too_old);
  s.capture_mono_ns = now + 5'000'000;  // exactly max_future
  EXPECT_EQ(screen_features(s, now, 4, limits()), Verdict::accepted);
  s.capture_mono_ns = now + 5'000'001;
  EXPECT_EQ(screen_features(s, now, 4, limits()), Verdict::future_stamped);
}

TEST(FeatureScreen, RepeatedOrOlderSequenceIsRejected) {
  EXPECT_EQ(screen_features(good(), now, 5, limits()), Verdict::sequence_regressed);
  EXPECT_EQ(screen_features(good(), now, 9, limits()), Verdict::sequence_regressed);
}

}  // namespace
}  // namespace ildvs::control
