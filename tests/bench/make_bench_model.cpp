// make_bench_model: writes a NODE model file of the paper's size (10-256-256-10, ReLU) for the control-loop
// benchmark (tools/scripts/bench-controld) while no trained model ships with the repository. The hidden
// layers have small pseudo-random weights and the output layer is zero: every layer is still evaluated each
// step, so the cost is that of a trained model of this size, while σ = 0 keeps the benchmark's closed loop in
// view for as long as it runs (timing only; never use it to move a robot).
#include <cmath>
#include <cstdio>
#include <random>

#include "cli/args.hpp"
#include "node/model.hpp"

int main(int argc, char** argv) {
  using namespace ildvs;
  std::string out;
  int hidden = 256;
  ildvs::cli::ArgParser args("make_bench_model",
                             "Write a random NODE model of the paper's size, for timing only.");
  args.positional("OUT", out, "model file to write");
  args.option("--hidden", hidden, "width of the two hidden layers");
  if (auto code = args.parse(argc, argv)) return *code;
  node::NodeModel m;
  m.network = node::MlpParams<float>({node::kStateSize, hidden, hidden, node::kStateSize});
  std::mt19937 rng(7);
  for (int l = 0; l + 1 < m.network.layer_count(); ++l) {
    const float bound = 0.1f / std::sqrt(static_cast<float>(m.network.sizes()[l]));
    std::uniform_real_distribution<float> u(-bound, bound);
    auto w = m.network.weight(l);
    for (Eigen::Index i = 0; i < w.size(); ++i)
      w.data()[i] = u(rng);
  }
  m.desired_box_px = {220.0, 140.0, 420.0, 340.0};
  m.training.dataset = "random hidden weights, zero output: benchmark only";
  node::save_model(m, out);
  std::printf("%s: %s\n", out.c_str(), node::describe(m).c_str());
  return 0;
}
