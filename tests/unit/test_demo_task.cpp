// The demo task's goal margin: how far the desired box (the demonstration's last box, squared) lies inside
// the image. The shipped mouse task ends well inside; the cup task ends with the cup cut by the image border.
#include <gtest/gtest.h>

#include "demo/demo_task.hpp"

namespace ildvs::demo {
namespace {

node::DemoSet one_demo_ending_at(const Eigen::Vector4d& bbox_normalised) {
  node::DemoSet set;
  set.source = "synthetic.csv";
  node::Demonstration d;
  node::DemoSample s;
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
  const node::DemoSet cup = node::load_demo_csv(ILDVS_DATA_DIR "/demos/cup_train.csv");
  const node::DemoSet mouse = node::load_demo_csv(ILDVS_DATA_DIR "/demos/mouse_train.csv");
  for (int d = 0; d < 4; ++d) {
    EXPECT_LT(goal_margin_px(make_demo_task(cup, d, 640, 480), 640, 480), 1.0) << "cup demo " << d;
    EXPECT_GT(goal_margin_px(make_demo_task(mouse, d, 640, 480), 640, 480), 100.0) << "mouse demo " << d;
  }
}

}  // namespace
}  // namespace ildvs::demo
