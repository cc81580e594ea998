// `ildvs train`: trains the NODE on a demonstration file and writes the model with its loss curve and a
// picture of the demonstrations against open-loop rollouts (issue 3).
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "cli/args.hpp"
#include "cli/progress.hpp"
#include "core/so3.hpp"
#include "node/model.hpp"
#include "node/node_cli.hpp"
#include "node/node_plots.hpp"
#include "node_train/demo_csv.hpp"
#include "node_train/evaluation.hpp"
#include "node_train/trainer.hpp"
#include "subcommands.hpp"

namespace ildvs::tools {
namespace {

namespace fs = std::filesystem;

// out/x.node → out/x<suffix>.
std::string sibling(const std::string& model_path, const std::string& suffix) {
  fs::path p(model_path);
  return (p.parent_path() / (p.stem().string() + suffix)).string();
}

void write_loss_csv(const std::string& path, const std::vector<float>& loss) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
  out << "iteration,loss\n";
  for (std::size_t i = 0; i < loss.size(); ++i)
    out << i + 1 << ',' << loss[i] << '\n';
  if (!out) throw std::runtime_error("error writing '" + path + "'");
}

void write_rollout_png(const std::string& path, const node::NodeModel& model,
                       const node_train::TrainingData& data) {
  std::vector<PoseTrack> tracks;
  const double dt = 1.0 / model.demo_rate_hz;
  Eigen::Vector3d goal_position = Eigen::Vector3d::Zero();
  for (int i = 0; i < data.demo_count(); ++i) {
    const auto& demo = data.demos[static_cast<std::size_t>(i)];
    const auto& map = data.demo_maps[static_cast<std::size_t>(i)];
    PoseTrack shown{"demo " + std::to_string(i), {}, {}, static_cast<std::size_t>(i), false};
    PoseTrack rolled{i == 0 ? "rollouts (dashed)" : "", {}, {}, static_cast<std::size_t>(i), true};
    const auto traj = node_train::rollout(model, map, demo.col(0), static_cast<int>(demo.cols()));
    for (Eigen::Index k = 0; k < demo.cols(); ++k) {
      shown.time_s.push_back(static_cast<double>(k) * dt);
      shown.poses.push_back(map.pose(demo.col(k)));
      rolled.time_s.push_back(static_cast<double>(k) * dt);
      rolled.poses.push_back(traj[static_cast<std::size_t>(k)].belief_base_T_ee);
    }
    goal_position += shown.poses.back().position / data.demo_count();
    tracks.push_back(std::move(shown));
    tracks.push_back(std::move(rolled));
  }
  save_pose_tracks_png(
      path, "NODE " + model.training.dataset + ": demonstrations (solid) and open-loop rollouts (dashed)",
      tracks, model.state.goal, goal_position);
}

}  // namespace

int train_main(int argc, char** argv) {
  cli::ArgParser args(
      "ildvs train",
      "Trains the NODE of IL-DVS on kinesthetic demonstrations (a CSV as in data/demos/) and writes\n"
      "the model file, the loss curve (CSV, PNG) and demonstrations against open-loop rollouts (PNG).");
  const node_train::TrainOptions defaults;
  auto triple = [](double a, double b, double c) {
    char text[96];
    std::snprintf(text, sizeof text, "%g,%g,%g", a, b, c);
    return std::string(text);
  };
  std::string csv, out, hidden = "256,256", method = "euler", goal = "mean";
  std::string noise = triple(defaults.start_noise.features, defaults.start_noise.position_cm,
                             defaults.start_noise.orientation_deg);
  std::string margins =
      triple(defaults.envelope.features, defaults.envelope.position_cm, defaults.envelope.orientation_deg);
  int goal_hold = defaults.goal_hold;
  double lr_decay = defaults.lr_decay;
  std::uint64_t iterations = 20000, seed = 200;
  int segment = 30, threads = 2;
  double lr = 5e-4, width = 640, height = 480, rate = 40;
  bool quiet = false;
  args.positional("demos.csv", csv, "demonstration file (header: demo,step,bbox_*,p*_cm,q*)")
      .option("--out", out, "model file to write (default: models/<task>.node, <task> from the CSV name)")
      .option("--iterations", iterations, "training iterations")
      .option("--segment", segment, "segment length T_s in samples")
      .option("--lr", lr, "Adam learning rate")
      .option("--seed", seed, "random seed (initial weights and segment starts)")
      .option("--threads", threads, "threads (the demonstrations are split between them)")
      .option("--hidden", hidden, "hidden layer widths, comma-separated")
      .choice("--method", method, {"euler", "rk4"}, "fixed-step integration scheme")
      .choice("--goal", goal, {"mean", "per-demo"},
              "orientation goal q_g: mean of the demos' final orientations, or each demo's own last one")
      .option("--noise", noise,
              "start noise F,CM,DEG: segment starts off the demonstration by up to F feature units, CM per "
              "axis, DEG per orientation axis (0,0,0: the authors' recipe)")
      .option(
          "--lr-decay", lr_decay,
          "share of the iterations at the end over which the learning rate falls linearly to 0 (0: constant)")
      .option("--goal-hold", goal_hold, "samples of the final state appended to each demonstration")
      .option("--envelope-margin", margins,
              "F,CM,DEG: how far beyond the demonstrations' range the model's envelope fades to zero")
      .option("--image-width", width, "detector image width of the data, pixels")
      .option("--image-height", height, "detector image height, pixels")
      .option("--rate", rate, "demonstration sampling rate, Hz")
      .flag("--quiet", quiet, "no progress bar")
      .epilog(
          "Training is reproducible: the same data, options, seed and thread count give the same model "
          "bytes.");
  if (auto rc = args.parse(argc, argv)) return *rc;
  if (out.empty()) out = "models/" + task_name(csv) + ".node";

  node_train::TrainOptions options;
  node_train::TrainingData data;
  try {
    options.hidden = parse_widths(hidden, "--hidden");
    options.method = method == "euler" ? node::OdeMethod::euler : node::OdeMethod::rk4;
    options.segment_length = segment;
    options.iterations = iterations;
    options.learning_rate = lr;
    options.seed = seed;
    options.threads = threads;
    if (iterations < 1) throw std::invalid_argument("--iterations must be at least 1");
    const auto n = parse_numbers(noise, 3, "--noise");
    if (n[0] < 0 || n[1] < 0 || n[2] < 0) throw std::invalid_argument("--noise: amplitudes must be >= 0");
    options.start_noise = {n[0], n[1], n[2]};
    if (goal_hold < 0 || goal_hold > 100000)
      throw std::invalid_argument("--goal-hold must be in [0, 100000]");
    options.goal_hold = goal_hold;
    if (!(lr_decay >= 0.0) || !(lr_decay <= 1.0)) throw std::invalid_argument("--lr-decay must be in [0, 1]");
    options.lr_decay = lr_decay;
    const auto m = parse_numbers(margins, 3, "--envelope-margin");
    if (!(m[0] > 0) || !(m[1] > 0) || !(m[2] > 0))
      throw std::invalid_argument("--envelope-margin: margins must be positive");
    options.envelope = {m[0], m[1], m[2]};
    node_train::PreprocessOptions pre;
    pre.image_width = width;
    pre.image_height = height;
    pre.rate_hz = rate;
    pre.goal_mode = goal == "mean" ? node::GoalMode::task_mean : node::GoalMode::per_demo;
    data = node_train::preprocess(node_train::load_demo_csv(csv), pre);
    if (segment < 2 || segment > data.samples()) {
      throw std::invalid_argument("--segment must be in [2, " + std::to_string(data.samples()) + "]");
    }
    if (threads < 1) throw std::invalid_argument("--threads must be at least 1");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ildvs train: %s\n", e.what());
    return 2;
  }

  std::vector<int> network_sizes{node::kStateSize};
  network_sizes.insert(network_sizes.end(), options.hidden.begin(), options.hidden.end());
  network_sizes.push_back(node::kStateSize);
  double spread = 0.0;
  for (const auto& d : data.demos) {
    spread =
        std::max(spread, angle_between_deg(data.map.pose(d.col(d.cols() - 1)).orientation, data.map.goal));
  }
  std::printf(
      "%s: %d demonstrations x %d samples at %g Hz, image %gx%g px; goal %s (final orientations within %.1f "
      "deg "
      "of the mean)\n",
      csv.c_str(), data.demo_count(), data.samples(), rate, width, height, goal.c_str(), spread);
  std::printf("network %s, %s, segment %d, %llu iterations, lr %g, seed %llu, %d thread(s)\n",
              node::describe_sizes(network_sizes).c_str(), method.c_str(), segment,
              static_cast<unsigned long long>(iterations), lr, static_cast<unsigned long long>(seed),
              std::min(threads, data.demo_count()));
  std::printf("start noise %s (features, cm, deg), goal hold %d samples; envelope margin %s\n", noise.c_str(),
              goal_hold, margins.c_str());
  std::fflush(stdout);

  node_train::TrainResult result;
  {
    std::FILE* bar_stream = quiet ? nullptr : stderr;
    std::optional<cli::ProgressBar> bar;
    if (bar_stream) bar.emplace("training", iterations, bar_stream);
    double running = 0.0;
    char detail[64];
    result =
        node_train::train(data, options, [&](std::uint64_t done, double loss, const node::MlpParams<float>&) {
          running = done == 1 ? loss : 0.99 * running + 0.01 * loss;
          if (!bar) return;
          std::snprintf(detail, sizeof detail, "loss %.4g", running);
          bar->update(done, detail);
        });
    if (bar) bar->finish(detail);
  }
  const auto& t = result.model.training;
  std::printf("trained in %.1f s (%.3f ms per iteration)\n", result.seconds,
              1e3 * result.seconds / static_cast<double>(iterations));
  std::printf("mean segment loss over all %d starts: %.6g untrained -> %.6g trained (%.1fx lower)\n",
              data.samples() - segment + 1, t.initial_loss, t.final_loss, t.initial_loss / t.final_loss);
  print_rollout_errors(node_train::demo_rollout_errors(result.model, data));

  const fs::path parent = fs::path(out).parent_path();
  if (!parent.empty()) fs::create_directories(parent);
  node::save_model(result.model, out);
  write_loss_csv(sibling(out, "_loss.csv"), result.loss);
  save_loss_png(sibling(out, "_loss.png"), "NODE training on " + t.dataset, result.loss);
  write_rollout_png(sibling(out, "_rollouts.png"), result.model, data);
  std::printf("wrote %s (%ju bytes), %s, %s, %s\n", out.c_str(),
              static_cast<std::uintmax_t>(fs::file_size(out)), sibling(out, "_loss.csv").c_str(),
              sibling(out, "_loss.png").c_str(), sibling(out, "_rollouts.png").c_str());
  return 0;
}

}  // namespace ildvs::tools
