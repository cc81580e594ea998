// The demo task's goal margin: how far the desired box (the demonstration's last box, squared) lies inside
// the image. The shipped mouse task ends well inside; the cup task ends with the cup cut by the image border.
#include "demo/demo_task.hpp"

#include <gtest/gtest.h>

namespace ildvs::demo {
namespace {

node_train::DemoSet one_demo_ending_at(const Eigen::Vector4d& bbox_normalised) {
  node_train::DemoSet set;
  set.source = "synthetic.csv";
  node_train::Demonstration d;
  node_train::DemoSample s;
  s.bbox_normalised = Eigen::Vector4d(0.4, 0.4, 0.6, 0.6);
  d.samples.push_back(s);
  s.bbox_normalised = bbox_normalised;
  d.samples.push_back(s);
  set.demos.push_back(d);
  return set;
}

TEST(DemoTask, GoalMarginIsTheSquaredBoxsDistanceToTheNearestImageEdge) {
  // 640 × 480: box u 300..400, v 200..260 squares to u 300..400, v 180..280; distances left 300, right 240,
  // top 180, bottom 200.
  const DemoTask t =
      make_demo_task(one_demo_ending_at({300.0 / 640, 200.0 / 480, 400.0 / 640, 260.0 / 480}), 0, 640, 480);
  EXPECT_NEAR(goal_margin_px(t, 640, 480), 180.0, 1e-9);
}

TEST(DemoTask, GoalMarginIsNegativeWhenTheSquaredBoxReachesOutside) {
  // A box clipped by the bottom edge, wider than tall: squaring to 200 × 200 about its centre (v 430)
  // extends it 50 px below the image.
  const DemoTask t =
      make_demo_task(one_demo_ending_at({400.0 / 640, 380.0 / 480, 600.0 / 640, 480.0 / 480}), 0, 640, 480);
  EXPECT_NEAR(goal_margin_px(t, 640, 480), -50.0, 1e-9);
}

TEST(DemoTask, ShippedCupDemonstrationsEndOnTheImageBorderAndTheMouseOnesInside) {
  const node_train::DemoSet cup = node_train::load_demo_csv(ILDVS_DATA_DIR "/demos/cup_train.csv");
  const node_train::DemoSet mouse = node_train::load_demo_csv(ILDVS_DATA_DIR "/demos/mouse_train.csv");
  for (int d = 0; d < 4; ++d) {
    EXPECT_LT(goal_margin_px(make_demo_task(cup, d, 640, 480), 640, 480), 1.0) << "cup demo " << d;
    EXPECT_GT(goal_margin_px(make_demo_task(mouse, d, 640, 480), 640, 480), 100.0) << "mouse demo " << d;
  }
}

// Seven samples whose x position is their step (cm) and whose box u_min is 10 px per step.
node_train::DemoSet seven_steps() {
  node_train::DemoSet set;
  node_train::Demonstration d;
  for (int i = 0; i < 7; ++i) {
    node_train::DemoSample s;
    s.position_m = Eigen::Vector3d(0.01 * i, 0.0, 0.3);
    s.bbox_normalised = Eigen::Vector4d(10.0 * i / 640, 0.25, 0.75, 0.75);
    d.samples.push_back(s);
  }
  set.demos = {d, d};
  return set;
}

TEST(DemoTask, ViewSamplesTakeEveryStrideThSampleAndTheLast) {
  const auto views = view_samples(seven_steps(), 640, 480, 3);
  ASSERT_EQ(views.size(), 6u);  // steps 0, 3, 6 of each demonstration
  EXPECT_EQ(views[1].step, 3);
  EXPECT_EQ(views[4].demo, 1);
  EXPECT_NEAR(views[1].box_px.u_min, 30.0, 1e-9);
  EXPECT_NEAR(views[1].box_px.v_min, 120.0, 1e-9);
  EXPECT_NEAR(views[1].base_T_ee.position.x(), 0.03, 1e-12);
  EXPECT_EQ(view_samples(seven_steps(), 640, 480, 4).size(), 6u);  // steps 0, 4 and the last, 6, of each
  EXPECT_THROW(view_samples(seven_steps(), 640, 480, 0), std::invalid_argument);
}

TEST(DemoTask, ViewSamplesPairBoxesWithEarlierPosesForAPoseLag) {
  // Lag 2: the box of step 3 with the pose of step 1; before step 2 the first pose, a negative lag the later
  // pose, clamped to the last.
  const auto lagged = view_samples(seven_steps(), 640, 480, 3, 2);
  EXPECT_NEAR(lagged[1].box_px.u_min, 30.0, 1e-9);
  EXPECT_NEAR(lagged[1].base_T_ee.position.x(), 0.01, 1e-12);
  EXPECT_NEAR(lagged[0].base_T_ee.position.x(), 0.0, 1e-12);
  const auto leading = view_samples(seven_steps(), 640, 480, 3, -2);
  EXPECT_NEAR(leading[1].base_T_ee.position.x(), 0.05, 1e-12);
  EXPECT_NEAR(leading[2].base_T_ee.position.x(), 0.06, 1e-12);
}

}  // namespace
}  // namespace ildvs::demo
