// The evaluation's pure parts (shared/eval): the drop model, the metrics and statistics, the protocol.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/frames.hpp"
#include "core/so3.hpp"
#include "eval/drop_model.hpp"
#include "eval/metrics.hpp"
#include "eval/protocol.hpp"

namespace ildvs::eval {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A gripper pointing down (ee z along −base z) above (x, y) at height z, releasing 5 cm along its z.
Pose gripper_above(double x, double y, double z) {
  return {Eigen::Vector3d(x, y, z), Eigen::Quaterniond(Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()))};
}

DropModel cup() {
  DropModel m;
  m.cup_inner_radius_m = 0.04;
  m.rim_width_m = 0.005;
  m.cup_height_m = 0.09;
  m.object_radius_m = 0.01;
  m.tool_offset_m = Eigen::Vector3d(0.0, 0.0, 0.05);
  return m;
}

TEST(DropModel, ScoresCleanRimAndMissByWhereTheFootprintLands) {
  const Eigen::Vector2d axis(0.45, 0.0);
  // Release point 5 cm below the flange: at z = 0.15 − 0.05 = 0.10, above the 9 cm rim.
  const DropResult centre = score_drop(gripper_above(0.45, 0.0, 0.15), axis, 0.0, cup());
  EXPECT_EQ(centre.outcome, DropOutcome::clean);
  EXPECT_EQ(centre.score_pct, 100.0);
  EXPECT_NEAR(centre.release.z(), 0.10, 1e-12);
  EXPECT_EQ(score_drop(gripper_above(0.479, 0.0, 0.15), axis, 0.0, cup()).score_pct, 100.0);  // 2.9 + 1 < 4
  const DropResult rim = score_drop(gripper_above(0.45, 0.035, 0.15), axis, 0.0, cup());      // 3.5 + 1 > 4
  EXPECT_EQ(rim.outcome, DropOutcome::rim);
  EXPECT_EQ(rim.score_pct, 50.0);
  EXPECT_NEAR(rim.distance_m, 0.035, 1e-12);
  EXPECT_EQ(score_drop(gripper_above(0.45, -0.041, 0.15), axis, 0.0, cup()).outcome, DropOutcome::miss);
  EXPECT_EQ(score_drop(gripper_above(0.45, 0.0, 0.13), axis, 0.0, cup()).outcome, DropOutcome::too_low);
  EXPECT_EQ(score_drop(gripper_above(0.45, 0.0, 0.23), axis, 0.08, cup()).outcome,
            DropOutcome::clean);  // table
}

TEST(DropModel, TheToolOffsetTurnsWithTheGripper) {
  // Tilted 20° about base x: the release point swings 5·sin(20°) = 1.7 cm sideways.
  Pose tilted = gripper_above(0.45, 0.0, 0.15);
  tilted.orientation = Eigen::AngleAxisd(20.0 * kPi / 180.0, Eigen::Vector3d::UnitX()) * tilted.orientation;
  const DropResult r = score_drop(tilted, Eigen::Vector2d(0.45, 0.0), 0.0, cup());
  EXPECT_NEAR(r.distance_m, 0.05 * std::sin(20.0 * kPi / 180.0), 1e-12);
  EXPECT_FALSE(
      is_valid(DropModel{0.01, 0.0, 0.09, 0.02, Eigen::Vector3d::Zero()}));  // object wider than the cup
}

TEST(Metrics, RelativeOrientationIsInvariantToMovingTheObjectWithTheCamera) {
  const Pose object{Eigen::Vector3d(0.43, 0.0, 0.0), Eigen::Quaterniond::Identity()};
  const Pose demo_ee{Eigen::Vector3d(0.47, 0.0, 0.15), from_rotation_vector(Eigen::Vector3d(2.5, 0.3, 0.1))};
  // The object turned by 30° about z and the end effector with it: the same relative view, ε = 0.
  const Pose turn{Eigen::Vector3d(0.1, 0.05, 0.0),
                  Eigen::Quaterniond(Eigen::AngleAxisd(30.0 * kPi / 180.0, Eigen::Vector3d::UnitZ()))};
  EXPECT_NEAR(relative_orientation_error_deg(compose(turn, demo_ee), compose(turn, object), demo_ee, object),
              0.0, 1e-9);
  // The object turned, the end effector not: ε is the turn.
  EXPECT_NEAR(relative_orientation_error_deg(demo_ee, compose(turn, object), demo_ee, object), 30.0, 1e-9);
  EXPECT_NEAR(position_error_cm(compose(turn, demo_ee), demo_ee),
              100.0 * (compose(turn, demo_ee).position - demo_ee.position).norm(), 1e-12);
}

TEST(Metrics, TimeToConvergeIsWhenTheErrorStaysBelowTheThreshold) {
  const std::vector<double> t{0, 1, 2, 3, 4, 5};
  EXPECT_EQ(time_to_converge_s(t, std::vector<double>{9, 1, 3, 1.5, 1, 0.5}, 2.0),
            3.0);                                                                   // dips at 1, back up
  EXPECT_FALSE(time_to_converge_s(t, std::vector<double>{9, 1, 1, 1, 1, 3}, 2.0));  // ends above
  EXPECT_EQ(time_to_converge_s(t, std::vector<double>{9, 1, 1, 1, NAN, 1}, 2.0),
            5.0);  // lost counts as above
}

TEST(Metrics, MeanAndStudentInterval) {
  const MeanCi m = mean_ci95(std::vector<double>{1, 2, 3, 4, NAN});
  EXPECT_EQ(m.n, 4);
  EXPECT_DOUBLE_EQ(m.mean, 2.5);
  EXPECT_NEAR(m.half_width, 3.182 * std::sqrt(5.0 / 3.0) / 2.0, 1e-9);  // t(0.975, 3) · s / √n
  EXPECT_EQ(mean_ci95(std::vector<double>{7}).half_width, 0.0);
  EXPECT_EQ(mean_ci95(std::vector<double>{}).n, 0);
  EXPECT_DOUBLE_EQ(t975(14), 2.145);
  EXPECT_DOUBLE_EQ(t975(500), 1.96);
}

TEST(Protocol, ParsesTrainedPaperAndAnyLayout) {
  const auto p = parse_positions("trained;paper;0.1,-0.05;0,0.2,30");
  ASSERT_EQ(p.size(), 7u);
  EXPECT_TRUE(p[0].trained());
  EXPECT_EQ(p[1].dx_m, 0.15);
  EXPECT_EQ(p[4].dy_m, -0.15);
  EXPECT_EQ(p[5].dx_m, 0.1);
  EXPECT_EQ(p[5].label, "x+10 y-5 cm");
  EXPECT_EQ(p[6].dyaw_deg, 30.0);
  EXPECT_EQ(p[6].label, "x0 y+20 cm yaw +30 deg");
}

TEST(Protocol, NamesTheBadPositionItem) {
  for (const std::string bad : {"trained;;paper", "0.1", "0.1,x", "2,0", "0,0,200", "trained;0,0", ""}) {
    try {
      (void)parse_positions(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("position"), std::string::npos) << e.what();
    }
  }
}

TEST(Protocol, TheAimedStartShowsTheMovedObjectWhereTheDemonstrationSawIt) {
  const Pose start{Eigen::Vector3d(0.42, -0.32, 0.06), from_rotation_vector(Eigen::Vector3d(1.2, 0.9, 0.6))};
  const Pose ee_T_cam{Eigen::Vector3d(0.05, -0.04, -0.06), from_rotation_vector(Eigen::Vector3d(0, 0, 1.5))};
  const Eigen::Vector3d centre(0.43, 0.0, 0.045), moved = centre + Eigen::Vector3d(0.15, 0.0, 0.0);
  const Pose aimed = aimed_start(start, ee_T_cam, centre, moved);
  const Pose cam = compose(start, ee_T_cam), aimed_cam = compose(aimed, ee_T_cam);
  const Eigen::Vector3d seen = (inverse(cam).orientation * (centre - cam.position)).normalized();
  const Eigen::Vector3d now = (inverse(aimed_cam).orientation * (moved - aimed_cam.position)).normalized();
  EXPECT_LT((seen - now).norm(), 1e-9);                          // the same ray in the camera
  EXPECT_LT((aimed_cam.position - cam.position).norm(), 1e-12);  // the camera turned about its centre
  EXPECT_LT((aimed_start(start, ee_T_cam, centre, centre).position - start.position).norm(), 1e-12);
}

TEST(Protocol, PerturbedStartsStayWithinTheirBoundsAndTrialSeedsDiffer) {
  const Pose start{Eigen::Vector3d(0.4, 0.0, 0.3), Eigen::Quaterniond::Identity()};
  StartPerturbation p{0.02, 3.0};
  Rng rng(5);
  double largest = 0.0, largest_angle = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const Pose q = perturb_start(start, p, rng);
    largest = std::max(largest, (q.position - start.position).norm());
    largest_angle = std::max(largest_angle, angle_between_deg(q.orientation, start.orientation));
  }
  EXPECT_LE(largest, 0.02);
  EXPECT_GT(largest, 0.019);
  EXPECT_LE(largest_angle, 3.0 + 1e-9);
  EXPECT_GT(largest_angle, 2.9);
  EXPECT_NE(trial_seed(1, "cup", 0, 0), trial_seed(1, "cup", 0, 1));
  EXPECT_NE(trial_seed(1, "cup", 0, 0), trial_seed(1, "mouse", 0, 0));
  EXPECT_NE(trial_seed(1, "cup", 0, 0), trial_seed(2, "cup", 0, 0));
  EXPECT_EQ(trial_seed(1, "cup", 3, 2), trial_seed(1, "cup", 3, 2));
}

}  // namespace
}  // namespace ildvs::eval
