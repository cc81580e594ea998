// Training on the shipped demonstrations with a reduced schedule (5000 of the default 20000 iterations, the
// default recipe otherwise, 2 threads), one model per task shared by the tests below.
//
// Learning: the mean segment loss must fall at least 2× below the untrained network's, and open-loop rollouts
// from each demonstration's first sample must end within 10 cm of its final position and 10° of the task's
// goal orientation q_g. The demos move 20–35 cm and turn 80–106°, so a broken gradient, a units mistake or a
// wrong time scale fails here. (Orientation against q_g, not each demo's own: the cup demos end up to 23°
// apart and a model trained with start noise ends them all near the mean.)
//
// Robustness (issue 11, a reduced `ildvs node-check`): 20 perturbed starts per demonstration (5 cm ball,
// 15° ball, the box from config/sim/<task>.yaml). At least 70 % of rollouts must end within 5 cm and 10° (of
// each demo's final pose for mouse, of the task goal for cup): well above the authors' recipe without start
// noise, well below what this schedule reaches (the figures are in docs/node.md, Tests). A rollout that
// reaches the goal may have left the envelope only at its start (a box at the image border, beyond the
// margin).
#include <gtest/gtest.h>

#include <map>

#include "core/frames.hpp"
#include "core/so3.hpp"
#include "node_train/demo_csv.hpp"
#include "node_train/evaluation.hpp"
#include "node_train/perturbed_starts.hpp"
#include "node_train/preprocess.hpp"
#include "node_train/robustness.hpp"
#include "node_train/trainer.hpp"
#include "sim/scene_file.hpp"

namespace ildvs::node_train {
namespace {

struct Trained {
  DemoSet set;
  TrainingData data;
  TrainResult result;
};

const Trained& trained(const std::string& task) {
  static std::map<std::string, Trained> cache;
  if (auto it = cache.find(task); it != cache.end()) return it->second;
  Trained t;
  t.set = load_demo_csv(std::string(ILDVS_DATA_DIR "/demos/") + task + "_train.csv");
  t.data = preprocess(t.set, {});
  TrainOptions o;  // the default recipe (10-256-256-10, Euler, segment 30, noise, goal hold, lr decay)
  o.iterations = 5000;
  o.threads = 2;
  t.result = train(t.data, o);
  return cache.emplace(task, std::move(t)).first->second;
}

void check_learning(const std::string& task) {
  const Trained& t = trained(task);
  const auto& info = t.result.model.training;
  EXPECT_GT(info.initial_loss / info.final_loss, 2.0)
      << task << ": " << info.initial_loss << " -> " << info.final_loss;
  const auto errors = demo_rollout_errors(t.result.model, t.data);
  ASSERT_EQ(errors.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    const StateTrajectory& demo = t.data.demos[static_cast<std::size_t>(i)];
    const auto rolled = rollout(t.result.model, t.data.map, demo.col(0), static_cast<int>(demo.cols()));
    const double to_goal_deg =
        angle_between_deg(rolled.back().belief_base_T_ee.orientation, t.result.model.state.goal);
    EXPECT_LT(errors[static_cast<std::size_t>(i)].position_cm, 10.0) << task << " demo " << i;
    EXPECT_LT(to_goal_deg, 10.0) << task << " demo " << i;
    std::printf("%s demo %d: %.2f cm from its final position, %.2f deg from q_g (%.2f from its own)\n",
                task.c_str(), i, errors[static_cast<std::size_t>(i)].position_cm, to_goal_deg,
                errors[static_cast<std::size_t>(i)].angle_deg);
  }
  std::printf("%s: mean segment loss %.1f -> %.1f (%.1fx), %.1f s\n", task.c_str(), info.initial_loss,
              info.final_loss, info.initial_loss / info.final_loss, t.result.seconds);
}

void check_robustness(const std::string& task, bool against_task_goal) {
  const Trained& t = trained(task);
  const node::NodeModel& model = t.result.model;
  const sim::SimWorld world = sim::load_sim_world(std::string(ILDVS_CONFIG_DIR "/sim/") + task + ".yaml");
  const BoxFromPose box_at = [&](const Pose& base_T_ee) -> std::optional<Box> {  // as ildvs node-check
    const auto& c = world.camera;
    const auto box = sim::visible_box(world.scene, c.intrinsics, compose(base_T_ee, c.ee_T_cam));
    if (!box) return std::nullopt;
    const double su = model.image_width / c.intrinsics.width, sv = model.image_height / c.intrinsics.height;
    return Box{box->u_min * su, box->v_min * sv, box->u_max * su, box->v_max * sv};
  };
  PerturbationOptions po;
  po.starts_per_demo = 20;
  const PerturbedStarts starts = perturbed_starts(t.set, model.image_width, model.image_height, box_at, po);
  ASSERT_EQ(starts.starts.size(), 80u);
  RobustnessOptions ro;
  if (against_task_goal) ro.common_goal = task_goal(t.set);
  const auto outcomes = run_starts(model, t.set, starts.starts, ro);
  const RobustnessSummary all = summarise(outcomes);
  EXPECT_GE(all.reached_fraction(), 0.7) << task;
  EXPECT_EQ(all.failed, 0);
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    const auto& o = outcomes[i];
    if (!o.left_envelope || !o.reached) continue;
    // Reached the goal and still left the envelope: only when the start itself was beyond it.
    node::NodeIntegrator node(model);
    const auto& s = starts.starts[i];
    ASSERT_EQ(node.reset(node_features(square(s.box_px), model.image_width, model.image_height), s.base_T_ee),
              Status::ok);
    EXPECT_EQ(node::check_envelope(model.envelope, node.state()).weight, 0.0) << task << " start " << i;
    EXPECT_EQ(o.left_at_s, 0.0) << task << " start " << i;
  }
  std::printf(
      "%s: %d of %d perturbed starts reach %s within 5 cm and 10 deg (median %.2f cm, %.2f deg), %d "
      "left the envelope, %d draws refused\n",
      task.c_str(), all.reached, all.starts,
      against_task_goal ? "the task goal" : "their demonstration's end", all.median_cm, all.median_deg,
      all.left, starts.rejected);
}

TEST(NodeTraining, CupReducedScheduleLearnsTheDemonstrations) {
  check_learning("cup");
}
TEST(NodeTraining, MouseReducedScheduleLearnsTheDemonstrations) {
  check_learning("mouse");
}
// The cup's demonstrations end up to 23° apart from starts a few degrees apart: which end a perturbed start
// belongs to is not in the start, so the cup is judged against its task goal (docs/node.md).
TEST(NodeTraining, CupReducedScheduleReachesTheGoalFromPerturbedStarts) {
  check_robustness("cup", true);
}
TEST(NodeTraining, MouseReducedScheduleReachesTheGoalFromPerturbedStarts) {
  check_robustness("mouse", false);
}

}  // namespace
}  // namespace ildvs::node_train
