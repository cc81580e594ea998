// Demonstration CSV loading (every kind of bad input names file, line and column) and preprocessing into
// states.
#include <gtest/gtest.h>

#include <sstream>

#include "core/so3.hpp"
#include "error_message.hpp"
#include "node_train/demo_csv.hpp"
#include "node_train/preprocess.hpp"

namespace ildvs::node_train {
namespace {

const std::string kHeader =
    "demo,step,bbox_xmin,bbox_ymin,bbox_xmax,bbox_ymax,px_cm,py_cm,pz_cm,qw,qx,qy,qz\n";

std::string row(int demo, int step, const std::string& qw = "1") {
  return std::to_string(demo) + "," + std::to_string(step) + ",0.1,0.2,0.3,0.5,10,20,30," + qw + ",0,0,0\n";
}

std::string two_demos(int n) {
  std::string s = kHeader;
  for (int d = 0; d < 2; ++d) {
    for (int k = 0; k < n; ++k)
      s += row(d, k);
  }
  return s;
}

std::string error_of(const std::string& text) {
  std::istringstream in(text);
  return test::error_message<DemoFormatError>([&] { parse_demo_csv(in, "demos.csv"); }, "");
}

TEST(DemoCsv, LoadsTheShippedDemonstrations) {
  for (const char* name : {"cup_train.csv", "mouse_train.csv"}) {
    const DemoSet set = load_demo_csv(std::string(ILDVS_DATA_DIR "/demos/") + name);
    ASSERT_EQ(set.demos.size(), 4u) << name;
    EXPECT_EQ(set.samples_per_demo(), 500u);
    EXPECT_EQ(set.demos[3].first_line, 2u + 3 * 500);
  }
  // The first data line of cup_train.csv, value for value (positions converted from cm to m).
  const DemoSet cup = load_demo_csv(ILDVS_DATA_DIR "/demos/cup_train.csv");
  const DemoSample& s = cup.demos[0].samples[0];
  EXPECT_DOUBLE_EQ(s.bbox_normalised[0], 0.4626913037429127);
  EXPECT_DOUBLE_EQ(s.bbox_normalised[3], 0.9120746785517401);
  EXPECT_DOUBLE_EQ(s.position_m.x(), 41.806640377194334 / 100.0);
  // The recorded quaternions are unit to a few 1e-6; the loader normalises them.
  EXPECT_NEAR(s.orientation.w(), -0.4387220010326281, 1e-5);
  EXPECT_NEAR(s.orientation.z(), 0.5092467188696232, 1e-5);
  EXPECT_NEAR(s.orientation.norm(), 1.0, 1e-15);
}

TEST(DemoCsv, AcceptsColumnsInAnyOrderAndIgnoresExtraOnes) {
  const std::string text =
      "time,qz,qy,qx,qw,pz_cm,py_cm,px_cm,bbox_ymax,bbox_xmax,bbox_ymin,bbox_xmin,step,demo\n"
      "0.0,0,0,0,1,3,2,1,0.5,0.4,0.2,0.1,0,7\n"
      "0.1,0,0,0,1,3,2,1.5,0.5,0.4,0.2,0.1,1,7\n";
  std::istringstream in(text);
  const DemoSet set = parse_demo_csv(in, "x.csv");
  ASSERT_EQ(set.demos.size(), 1u);
  EXPECT_EQ(set.demos[0].id, 7);
  EXPECT_DOUBLE_EQ(set.demos[0].samples[1].position_m.x(), 0.015);
  EXPECT_DOUBLE_EQ(set.demos[0].samples[0].bbox_normalised[2], 0.4);
}

TEST(DemoCsv, EveryBadInputNamesFileLineAndColumn) {
  struct Case {
    std::string text, expected;
  };
  std::string missing = kHeader;
  missing.replace(missing.find(",qz"), 3, "");
  const std::vector<Case> cases{
      {"", "demos.csv:1: empty file"},
      {missing + "0,0,0.1,0.2,0.3,0.5,10,20,30,1,0,0\n", "demos.csv:1: header lacks column(s) qz"},
      {"demo,demo,step\n", "demos.csv:1:6: column 'demo' appears twice"},
      {kHeader, "no samples after the header"},
      {kHeader + "0,0,0.1,0.2,abc,0.5,10,20,30,1,0,0,0\n",
       "demos.csv:2:13: column 'bbox_xmax': 'abc' is not a number"},
      {kHeader + "0,0,0.1,0.2,0.3,0.5,10,nan,30,1,0,0,0\n",
       "demos.csv:2:24: column 'py_cm': 'nan' is not finite"},
      {kHeader + "0,0,0.1,0.2,0.3,0.5,10,20,,1,0,0,0\n", "demos.csv:2:27: column 'pz_cm' is empty"},
      {kHeader + "0,0,0.1,0.2,0.3,0.5,10,20,30,1,0,0\n", "demos.csv:2: 12 cells, the header has 13"},
      {kHeader + row(0, 0, "0.9"), "demos.csv:2:30: quaternion (qw, qx, qy, qz) has norm 0.900000, not 1"},
      {kHeader + "0,0,0.3,0.2,0.1,0.5,10,20,30,1,0,0,0\n", "demos.csv:2:5: empty or inverted bounding box"},
      {kHeader + row(0, 0) + row(0, 2), "demos.csv:3:3: demo 0: step 2, expected 1"},
      {kHeader + "0.5,0,0.1,0.2,0.3,0.5,10,20,30,1,0,0,0\n",
       "demos.csv:2:1: column 'demo': '0.5' is not an integer"},
      {kHeader + row(0, 0) + row(1, 0) + row(0, 1), "demos.csv:4:1: demo 0 continues here after other demos"},
      {kHeader + row(0, 0) + row(0, 1) + row(1, 0), "demos.csv:4: demo 1 has 1 samples, demo 0 has 2"},
  };
  for (const auto& c : cases) {
    const std::string msg = error_of(c.text);
    EXPECT_NE(msg.find(c.expected), std::string::npos)
        << "expected '" << c.expected << "', got '" << msg << "'";
  }
  EXPECT_EQ(error_of(two_demos(3)), "");
}

TEST(DemoCsv, MissingFileIsAnError) {
  EXPECT_THROW(load_demo_csv("/nonexistent/demos.csv"), DemoFormatError);
}

TEST(Preprocess, SquaresBoxesInPixelsAndScalesTheState) {
  std::istringstream in(kHeader +
                        "0,0,0.1,0.2,0.3,0.5,10,20,30,1,0,0,0\n0,1,0.1,0.2,0.3,0.5,11,20,30,1,0,0,0\n");
  const TrainingData data = preprocess(parse_demo_csv(in, "x.csv"), {});
  ASSERT_EQ(data.demo_count(), 1);
  const node::StateVector x = data.demos[0].col(0);
  // Box 64..192 × 96..240 px (128 × 144) → square of side 144 around (128, 168): u 56..200, v 96..240.
  EXPECT_NEAR(x[0], 100.0 * 56.0 / 640.0, 1e-12);
  EXPECT_NEAR(x[1], 100.0 * 96.0 / 480.0, 1e-12);
  EXPECT_NEAR(x[2], 100.0 * 200.0 / 640.0, 1e-12);
  EXPECT_NEAR(x[3], 100.0 * 240.0 / 480.0, 1e-12);
  EXPECT_NEAR(x[4], 10.0, 1e-12);  // centimetres
  EXPECT_NEAR(x[6], 30.0, 1e-12);
  EXPECT_NEAR(x.tail<3>().norm(), 0.0, 1e-12);  // at the goal orientation
  EXPECT_NEAR(data.desired_box_px.u_min, 56.0, 1e-9);
  EXPECT_NEAR(data.desired_box_px.v_max, 240.0, 1e-9);
}

TEST(Preprocess, GoalIsTheMeanFinalOrientationOrEachDemosOwn) {
  PreprocessOptions o;
  const DemoSet set = load_demo_csv(ILDVS_DATA_DIR "/demos/cup_train.csv");
  const TrainingData mean = preprocess(set, o);
  o.goal_mode = node::GoalMode::per_demo;
  const TrainingData own = preprocess(set, o);
  double max_final_r = 0.0;
  for (int i = 0; i < 4; ++i) {
    const auto& final_q = set.demos[static_cast<std::size_t>(i)].samples.back().orientation;
    // Per-demo goals: every demonstration ends at r = 0.
    EXPECT_NEAR(own.demos[static_cast<std::size_t>(i)].col(499).tail<3>().norm(), 0.0, 1e-9);
    // Mean goal: one physical orientation, one r; the final r are the demos' offsets from the mean.
    const double r = mean.demos[static_cast<std::size_t>(i)].col(499).tail<3>().norm();
    EXPECT_NEAR(r, 100.0 * orientation_error(final_q, mean.map.goal), 1e-9);
    max_final_r = std::max(max_final_r, r);
    // The state decodes back to the recorded pose.
    const Pose p =
        mean.demo_maps[static_cast<std::size_t>(i)].pose(mean.demos[static_cast<std::size_t>(i)].col(0));
    EXPECT_LT(angle_between_deg(p.orientation, set.demos[static_cast<std::size_t>(i)].samples[0].orientation),
              1e-9);
  }
  EXPECT_GT(max_final_r, 5.0);  // the cup demos end several degrees apart: the two modes differ
  EXPECT_EQ(own.demo_maps[1].goal.coeffs(), set.demos[1].samples.back().orientation.coeffs());
}

TEST(Preprocess, QuaternionSignDoesNotMatter) {
  std::istringstream a(kHeader +
                       "0,0,0.1,0.2,0.3,0.5,10,20,30,0.8,0.6,0,0\n0,1,0.1,0.2,0.3,0.5,10,20,30,1,0,0,0\n");
  std::istringstream b(kHeader +
                       "0,0,0.1,0.2,0.3,0.5,10,20,30,-0.8,-0.6,0,0\n0,1,0.1,0.2,0.3,0.5,10,20,30,1,0,0,0\n");
  const TrainingData da = preprocess(parse_demo_csv(a, "a.csv"), {});
  const TrainingData db = preprocess(parse_demo_csv(b, "b.csv"), {});
  EXPECT_LT((da.demos[0] - db.demos[0]).norm(), 1e-12);
  EXPECT_GT(da.demos[0].col(0).tail<3>().norm(), 50.0);  // 74° from the goal: r ≈ 100·0.64
}

}  // namespace
}  // namespace ildvs::node_train
