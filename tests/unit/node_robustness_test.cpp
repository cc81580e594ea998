// Perturbed starts and robustness rollouts (issue 11, `ildvs node-check`): the start distribution, the box a
// start sees, and the outcome of each rollout (end error, envelope exits), with hand-built models whose flow
// is known: a linear attractor towards the task goal and the same field reversed.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../integration/attractor_model.hpp"
#include "core/so3.hpp"
#include "node_train/demo_csv.hpp"
#include "node_train/demo_envelope.hpp"
#include "node_train/perturbed_starts.hpp"
#include "node_train/preprocess.hpp"
#include "node_train/robustness.hpp"

namespace ildvs::node_train {
namespace {

const DemoSet& cup_set() {
  static const DemoSet set = load_demo_csv(ILDVS_DATA_DIR "/demos/cup_train.csv");
  return set;
}

// A stand-in for the sim camera: the box moves 400 px per metre of end-effector motion in x and y and
// 300 px per radian of rotation about the end effector's x and y axes; invisible above z = 0.2 m.
std::optional<Box> fake_box(const Pose& p) {
  if (p.position.z() > 0.2) return std::nullopt;
  const Eigen::Vector3d phi = rotation_vector(p.orientation);
  const double du = 400.0 * p.position.x() + 300.0 * phi.y(), dv = 400.0 * p.position.y() + 300.0 * phi.x();
  return Box{100.0 + du, 100.0 + dv, 180.0 + du, 200.0 + dv};
}

// The cup demonstrations' perturbed starts as a 640×480 fake camera sees them.
PerturbedStarts cup_starts(const PerturbationOptions& o, const BoxFromPose& box = fake_box) {
  return perturbed_starts(cup_set(), 640, 480, box, o);
}

// The first sample of the demonstration `start` perturbs.
const DemoSample& first_sample(const PerturbedStart& start) {
  return cup_set().demos[static_cast<std::size_t>(start.demo)].samples.front();
}

Box recorded(const DemoSample& s) {
  return {s.bbox_normalised[0] * 640, s.bbox_normalised[1] * 480, s.bbox_normalised[2] * 640,
          s.bbox_normalised[3] * 480};
}

TEST(PerturbedStarts, AnUnperturbedStartIsTheDemonstrationsOwnFirstSample) {
  PerturbationOptions o;
  o.starts_per_demo = 3;
  o.position_radius_m = 0.0;
  o.angle_deg = 0.0;
  const PerturbedStarts s = cup_starts(o);
  ASSERT_EQ(s.starts.size(), 12u);
  EXPECT_EQ(s.rejected, 0);
  for (const auto& start : s.starts) {
    const DemoSample& first = first_sample(start);
    EXPECT_EQ(start.base_T_ee.position, first.position_m);
    EXPECT_NEAR(angle_between_deg(start.base_T_ee.orientation, first.orientation), 0.0, 1e-9);
    const Box r = recorded(first);
    EXPECT_NEAR(start.box_px.u_min, r.u_min, 1e-9);
    EXPECT_NEAR(start.box_px.v_max, r.v_max, 1e-9);
  }
}

TEST(PerturbedStarts, OffsetsAreUniformInTheBallsAndTheBoxMovesWithThePose) {
  PerturbationOptions o;
  o.starts_per_demo = 500;
  o.seed = 7;
  const PerturbedStarts s = cup_starts(o);
  ASSERT_EQ(s.starts.size(), 2000u);
  double mean_cm = 0.0, mean_deg = 0.0, max_cm = 0.0, max_deg = 0.0;
  for (const auto& start : s.starts) {
    const DemoSample& first = first_sample(start);
    const double cm = 100.0 * (start.base_T_ee.position - first.position_m).norm();
    const double deg = angle_between_deg(start.base_T_ee.orientation, first.orientation);
    EXPECT_NEAR(cm, start.offset_cm, 1e-9);
    EXPECT_NEAR(deg, start.offset_deg, 1e-6);
    mean_cm += cm / 2000.0, mean_deg += deg / 2000.0;
    max_cm = std::max(max_cm, cm), max_deg = std::max(max_deg, deg);
    // Recorded box + (fake box at the start − fake box at the demonstration's pose).
    const Box r = recorded(first);
    const Box a = *fake_box(start.base_T_ee), b = *fake_box({first.position_m, first.orientation});
    EXPECT_NEAR(start.box_px.u_min, r.u_min + a.u_min - b.u_min, 1e-9);
    EXPECT_NEAR(start.box_px.v_min, r.v_min + a.v_min - b.v_min, 1e-9);
  }
  // Uniform in a ball of radius R: the mean radius is 3R/4.
  EXPECT_LE(max_cm, 5.0);
  EXPECT_LE(max_deg, 15.0 + 1e-9);
  EXPECT_NEAR(mean_cm, 3.75, 0.1);
  EXPECT_NEAR(mean_deg, 11.25, 0.3);
  EXPECT_GT(max_cm, 4.9);
  EXPECT_GT(max_deg, 14.7);
  // The same seed gives the same starts; another seed others.
  const PerturbedStarts again = cup_starts(o);
  EXPECT_EQ(again.starts[1234].base_T_ee.position, s.starts[1234].base_T_ee.position);
  o.seed = 8;
  EXPECT_NE(cup_starts(o).starts[0].base_T_ee.position, s.starts[0].base_T_ee.position);
}

TEST(PerturbedStarts, StartsThatSeeNoObjectAreDrawnAgain) {
  // The cup demos start at z ≈ 5-6 cm: with a 20 cm ball, the fake camera loses the object above 20 cm.
  PerturbationOptions o;
  o.starts_per_demo = 100;
  o.position_radius_m = 0.2;
  const PerturbedStarts s = cup_starts(o);
  EXPECT_EQ(s.starts.size(), 400u);
  EXPECT_GT(s.rejected, 10);
  for (const auto& start : s.starts)
    EXPECT_LE(start.base_T_ee.position.z(), 0.2);
  const BoxFromPose blind = [](const Pose&) -> std::optional<Box> { return std::nullopt; };
  EXPECT_THROW(cup_starts(o, blind), std::invalid_argument);
  o.starts_per_demo = 0;
  EXPECT_THROW(cup_starts(o), std::invalid_argument);
}

// A model whose flow is the linear attractor towards the task goal. Of the envelope only the position block
// is bounded (the demonstrations' range, 10 cm margin), so a runaway is known to leave through it.
node::NodeModel attractor(double k_per_tau) {
  const TrainingData data = preprocess(cup_set(), {});
  node::NodeModel m = test::attractor_model(data.desired_box_px, task_goal(cup_set()), k_per_tau);
  m.demo_samples = 500;
  m.demo_rate_hz = 40.0;
  const node::StateEnvelope demos = demo_envelope(data, {25.0, 10.0, 20.0});
  for (int i = node::kPositionOffset; i < node::kOrientationOffset; ++i) {
    m.envelope.lower[i] = demos.lower[i];
    m.envelope.upper[i] = demos.upper[i];
    m.envelope.margin[i] = demos.margin[i];
  }
  return m;
}

TEST(Robustness, AnAttractorReachesTheTaskGoalFromEveryStart) {
  PerturbationOptions po;
  po.starts_per_demo = 10;
  const PerturbedStarts s = cup_starts(po);
  RobustnessOptions ro;
  ro.common_goal = task_goal(cup_set());
  const node::NodeModel model = attractor(8.0);  // e^-8: the offsets shrink to 3e-4 by tau = 1
  const auto outcomes = run_starts(model, cup_set(), s.starts, ro);
  ASSERT_EQ(outcomes.size(), 40u);
  for (const auto& o : outcomes) {
    EXPECT_TRUE(o.reached);
    EXPECT_LT(o.end.position_cm, 0.05);
    EXPECT_LT(o.end.angle_deg, 0.1);
    EXPECT_FALSE(o.left_envelope);
    EXPECT_FALSE(o.failed);
  }
  const RobustnessSummary all = summarise(outcomes);
  EXPECT_EQ(all.starts, 40);
  EXPECT_EQ(all.reached, 40);
  EXPECT_EQ(all.unflagged, 0);
  EXPECT_EQ(summarise(outcomes, 2).starts, 10);
  // Against each demonstration's own final pose the same ends are off by that pose's distance from the goal.
  ro.common_goal.reset();
  const auto own = run_starts(model, cup_set(), s.starts, ro);
  const Pose goal = task_goal(cup_set());
  for (std::size_t i = 0; i < own.size(); ++i) {
    const DemoSample& last = cup_set().demos[static_cast<std::size_t>(s.starts[i].demo)].samples.back();
    EXPECT_NEAR(own[i].end.position_cm, 100.0 * (last.position_m - goal.position).norm(), 0.06);
  }
}

TEST(Robustness, ARunawayFlowLeavesTheEnvelopeAndIsFlagged) {
  PerturbationOptions po;
  po.starts_per_demo = 5;
  const PerturbedStarts s = cup_starts(po);
  RobustnessOptions ro;
  ro.common_goal = task_goal(cup_set());
  const auto outcomes = run_starts(attractor(-3.0), cup_set(), s.starts, ro);
  for (const auto& o : outcomes) {
    EXPECT_FALSE(o.reached);
    EXPECT_TRUE(o.left_envelope);
    EXPECT_EQ(o.min_weight, 0.0);
    EXPECT_EQ(o.left_block, node::StateBlock::position);
    EXPECT_GT(o.left_at_s, 0.0);
    EXPECT_LT(o.left_at_s, 12.5);
  }
  const RobustnessSummary all = summarise(outcomes);
  EXPECT_EQ(all.left, 20);
  EXPECT_EQ(all.unflagged, 0);
  EXPECT_EQ(all.reached, 0);
}

TEST(Robustness, OutcomesDoNotDependOnThreadsOrPeriod) {
  PerturbationOptions po;
  po.starts_per_demo = 7;
  const PerturbedStarts s = cup_starts(po);
  RobustnessOptions one, three;
  one.threads = 1;
  three.threads = 3;
  const node::NodeModel model = attractor(2.0);
  const auto a = run_starts(model, cup_set(), s.starts, one);
  const auto b = run_starts(model, cup_set(), s.starts, three);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].end.position_cm, b[i].end.position_cm);
    EXPECT_EQ(a[i].end.angle_deg, b[i].end.angle_deg);
  }
  // At 1 kHz the Euler flow of the linear field is closer to e^-2 than at the demonstration rate: the ends
  // differ a little, the outcome not.
  RobustnessOptions fine = one;
  fine.dt_s = 0.001;
  const auto c = run_starts(model, cup_set(), s.starts, fine);
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_NEAR(c[i].end.position_cm, a[i].end.position_cm, 0.05 * a[i].end.position_cm + 0.01);
  fine.dt_s = 10.0;  // more than 64 demonstration periods
  EXPECT_THROW(run_starts(model, cup_set(), s.starts, fine), std::invalid_argument);
}

}  // namespace
}  // namespace ildvs::node_train
