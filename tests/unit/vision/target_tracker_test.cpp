#include "vision/target_tracker.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace ildvs::vision {
namespace {

constexpr int kCup = 41;
constexpr int kPerson = 0;

Detection cup(double u, double v, float confidence) {
  return {{u, v, u + 60, v + 80}, kCup, confidence};
}

TrackerParams cups(int max_misses = 3) {
  return {{kCup}, 0.5f, max_misses, 0.2};
}

TEST(TargetTracker, AcquiresTheMostConfidentAcceptedDetection) {
  TargetTracker t(cups());
  const std::vector<Detection> d{
      {{0, 0, 300, 400}, kPerson, 0.99f}, cup(100, 100, 0.6f), cup(400, 100, 0.8f), cup(250, 250, 0.3f)};
  const TrackUpdate u = t.update(d);
  EXPECT_EQ(u.state, TrackState::acquired);
  ASSERT_TRUE(u.target);
  EXPECT_DOUBLE_EQ(u.target->box.u_min, 400.0);
  EXPECT_EQ(u.track_id, 1u);
}

TEST(TargetTracker, StaysOnTheFirstCupWhenASecondBecomesMoreConfident) {
  TargetTracker t(cups());
  t.update(std::vector<Detection>{cup(100, 100, 0.9f), cup(400, 100, 0.7f)});  // locks on the left cup
  for (int k = 0; k < 10; ++k) {
    // The left cup drifts right 5 px a frame and fades; the right cup gets more confident.
    const std::vector<Detection> d{cup(400, 100, 0.95f), cup(100 + 5.0 * k, 100, 0.6f)};
    const TrackUpdate u = t.update(d);
    ASSERT_EQ(u.state, TrackState::tracking) << "frame " << k;
    EXPECT_DOUBLE_EQ(u.target->box.u_min, 100 + 5.0 * k) << "frame " << k;
    EXPECT_EQ(u.track_id, 1u);
  }
}

TEST(TargetTracker, ReportsMissesThenOneExplicitLostThenSearches) {
  TargetTracker t(cups(3));
  t.update(std::vector<Detection>{cup(100, 100, 0.9f)});
  const std::vector<Detection> only_other_cup{cup(400, 300, 0.9f)};  // no overlap: not our target
  EXPECT_EQ(t.update(only_other_cup).state, TrackState::missed);
  const TrackUpdate second = t.update(only_other_cup);
  EXPECT_EQ(second.state, TrackState::missed);
  EXPECT_EQ(second.misses, 2);
  const TrackUpdate third = t.update(only_other_cup);
  EXPECT_EQ(third.state, TrackState::lost);
  EXPECT_EQ(third.misses, 3);
  EXPECT_FALSE(third.target);
  // After the loss the other cup may be acquired, as a new track.
  const TrackUpdate next = t.update(only_other_cup);
  EXPECT_EQ(next.state, TrackState::acquired);
  EXPECT_EQ(next.track_id, 2u);
}

TEST(TargetTracker, AMissThatRecoversBeforeKKeepsTheTrack) {
  TargetTracker t(cups(3));
  t.update(std::vector<Detection>{cup(100, 100, 0.9f)});
  EXPECT_EQ(t.update(std::vector<Detection>{}).state, TrackState::missed);
  EXPECT_EQ(t.update(std::vector<Detection>{cup(102, 101, 0.9f)}).state, TrackState::tracking);
  EXPECT_EQ(t.update(std::vector<Detection>{}).misses, 1);  // the count restarted
}

TEST(TargetTracker, SearchingWhileNothingAcceptableIsInView) {
  TargetTracker t(cups());
  const std::vector<Detection> d{{{0, 0, 300, 400}, kPerson, 0.99f}, cup(1, 1, 0.49f)};
  EXPECT_EQ(t.update(d).state, TrackState::searching);
  EXPECT_EQ(t.update(std::vector<Detection>{}).state, TrackState::searching);
}

TEST(TargetTracker, EmptyClassListAcceptsAnyClass) {
  TargetTracker t({{}, 0.5f, 3, 0.2});
  EXPECT_EQ(t.update(std::vector<Detection>{{{0, 0, 10, 10}, 7, 0.6f}}).state, TrackState::acquired);
}

TEST(TargetTracker, RejectsBadParameters) {
  EXPECT_THROW(TargetTracker({{}, 0.5f, 0, 0.2}), std::invalid_argument);
  EXPECT_THROW(TargetTracker({{}, 1.5f, 3, 0.2}), std::invalid_argument);
}

}  // namespace
}  // namespace ildvs::vision
