// The demo's run summary: convergence time, final errors to the demonstrated goal, hold and fault events.
#include <gtest/gtest.h>

#include <cmath>

#include "demo/run_summary.hpp"

namespace ildvs::demo {
namespace {

using control::State;

StatusPoint point(double t, State s, double eta, const Pose& p, std::string reason = "") {
  StatusPoint sp;
  sp.t_s = t;
  sp.state = s;
  sp.eta_px = eta;
  sp.measured = p;
  sp.state_reason = std::move(reason);
  return sp;
}

TEST(DemoSummary, ConvergedRunWithAHold) {
  const Pose goal{Eigen::Vector3d(0.5, -0.3, 0.35), Eigen::Quaterniond::Identity()};
  const Pose near{Eigen::Vector3d(0.503, -0.296, 0.35),
                  Eigen::Quaterniond(Eigen::AngleAxisd(10.0 * M_PI / 180, Eigen::Vector3d::UnitZ()))};
  const std::vector<StatusPoint> run{
      point(-0.5, State::armed, 200.0, near),          point(0.0, State::servoing, 200.0, near, "start"),
      point(2.0, State::hold, 80.0, near, "stale"),    point(2.2, State::servoing, 80.0, near, "resumed"),
      point(7.5, State::converged, 1.5, near, "conv"), point(8.0, State::converged, 1.2, near)};
  const RunSummary s = summarise_run(run, goal);
  EXPECT_TRUE(s.converged);
  ASSERT_TRUE(s.converge_time_s);
  EXPECT_DOUBLE_EQ(*s.converge_time_s, 7.5);
  EXPECT_DOUBLE_EQ(s.final_eta_px, 1.2);
  EXPECT_NEAR(s.final_position_error_m, 0.005, 1e-12);
  EXPECT_NEAR(s.final_angle_deg, 10.0, 1e-9);
  EXPECT_NEAR(s.final_epsilon_rad, 5.0 * M_PI / 180, 1e-9);  // the half angle
  EXPECT_EQ(s.holds, 1);
  EXPECT_EQ(s.faults, 0);
  ASSERT_EQ(s.events.size(), 4u);
  EXPECT_EQ(s.events[1].state, State::hold);
  EXPECT_EQ(s.events[1].reason, "stale");
  EXPECT_DOUBLE_EQ(s.duration_s, 8.0);
  const std::string table = format_summary(s);
  EXPECT_NE(table.find("7.50 s"), std::string::npos);
  EXPECT_NE(table.find("1 hold, 0 fault"), std::string::npos);
}

TEST(DemoSummary, FaultIsCountedAndNotConverged) {
  const Pose goal;
  const std::vector<StatusPoint> run{point(0.0, State::servoing, 100.0, goal),
                                     point(1.0, State::fault, 90.0, goal, "tracking error")};
  const RunSummary s = summarise_run(run, goal);
  EXPECT_FALSE(s.converged);
  EXPECT_FALSE(s.converge_time_s);
  EXPECT_EQ(s.faults, 1);
}

TEST(DemoSummary, NeedsSamplesAfterTheStart) {
  EXPECT_THROW(summarise_run({point(-1.0, State::armed, 1.0, Pose{})}, Pose{}), std::invalid_argument);
}

}  // namespace
}  // namespace ildvs::demo
