// Training on the shipped demonstrations with a reduced schedule (3000 iterations, the CI recipe):
// the mean segment loss must fall at least 2× below the untrained network's, and open-loop rollouts from each
// demonstration's first sample must end within 10 cm and 20° of its final pose. The demos move 20–35 cm and
// turn 80–106°, so a broken gradient, a units mistake or a wrong time scale fails here. (PyTorch, same
// recipe: 3.0× cup, 7.5× mouse.)
#include <gtest/gtest.h>

#include "node_train/demo_csv.hpp"
#include "node_train/evaluation.hpp"
#include "node_train/preprocess.hpp"
#include "node_train/trainer.hpp"

namespace ildvs::node {
namespace {

void train_and_check(const std::string& name) {
  const TrainingData data = preprocess(load_demo_csv(std::string(ILDVS_DATA_DIR "/demos/") + name), {});
  TrainOptions
      o;  // the default recipe (10-256-256-10, Euler, segment 30, lr 5e-4, seed 200), fewer iterations
  o.iterations = 3000;
  o.threads = 2;
  const TrainResult r = train(data, o);
  const auto& t = r.model.training;
  EXPECT_GT(t.initial_loss / t.final_loss, 2.0) << name << ": " << t.initial_loss << " -> " << t.final_loss;
  const auto errors = demo_rollout_errors(r.model, data);
  ASSERT_EQ(errors.size(), 4u);
  for (std::size_t i = 0; i < errors.size(); ++i) {
    EXPECT_LT(errors[i].position_cm, 10.0) << name << " demo " << i;
    EXPECT_LT(errors[i].angle_deg, 20.0) << name << " demo " << i;
    std::printf("%s demo %zu: %.2f cm, %.2f deg\n", name.c_str(), i, errors[i].position_cm,
                errors[i].angle_deg);
  }
  std::printf("%s: mean segment loss %.1f -> %.1f (%.1fx), %.1f s\n", name.c_str(), t.initial_loss,
              t.final_loss, t.initial_loss / t.final_loss, r.seconds);
}

TEST(NodeTraining, CupReducedScheduleLearnsTheDemonstrations) {
  train_and_check("cup_train.csv");
}
TEST(NodeTraining, MouseReducedScheduleLearnsTheDemonstrations) {
  train_and_check("mouse_train.csv");
}

}  // namespace
}  // namespace ildvs::node
