// `ildvs rollout`: integrates a NODE model open-loop from a demonstration's first sample or from given
// features and pose, and writes the belief trajectory and σ as CSV and PNG (issue 3).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "core/box_features.hpp"
#include "core/so3.hpp"
#include "node/model.hpp"
#include "node/node_cli.hpp"
#include "node/node_integrator.hpp"
#include "node/node_plots.hpp"
#include "node_train/demo_csv.hpp"
#include "node_train/evaluation.hpp"
#include "node_train/preprocess.hpp"
#include "subcommands.hpp"

namespace ildvs::tools {
namespace {

namespace fs = std::filesystem;

struct Run {
  std::string name;
  node::StateMap map;
  node::StateVector x0;
  std::optional<Pose> demonstrated_end;  // for demonstrations
  std::vector<Pose> demonstrated;
  std::vector<double> t;
  std::vector<node::NodeStep> steps;
};

struct RolloutOptions {
  std::string model_path;
  std::string demos_csv;
  std::string start_text;
  std::string out = "out/rollout";
  int demo = -1;
  double duration = 0.0;  // 0: the demonstrations' length
  double dt = 0.0;        // 0: one demonstration sample
};

// nullopt to go on; else the exit code (--help, or bad arguments).
std::optional<int> parse_options(int argc, char** argv, RolloutOptions& o) {
  cli::ArgParser args(
      "ildvs rollout",
      "Rolls a NODE model out open-loop, as IL-DVS does at run time, from a demonstration's first\n"
      "sample (--demos) or from given values (--start), and writes the belief and sigma as CSV and PNG.");
  args.positional("model.node", o.model_path, "model file written by ildvs train")
      .option("--demos", o.demos_csv, "demonstration CSV to start from (and compare with)")
      .option("--demo", o.demo, "which demonstration of --demos (-1: all)")
      .option("--start", o.start_text,
              "start instead: f1,f2,f3,f4,x,y,z,qw,qx,qy,qz (NODE features, metres, unit q)")
      .option("--duration", o.duration, "seconds to integrate (default: the demonstrations' length)")
      .option("--dt", o.dt,
              "integration period in seconds (default: one demonstration sample; 0.001 as the 1 kHz loop)")
      .option("--out", o.out, "output prefix: writes <out>.csv and <out>.png");
  return args.parse(argc, argv);
}

// Fills in the defaults of --dt and --duration from the model and checks both; throws std::invalid_argument.
void resolve_timing(const node::NodeModel& model, RolloutOptions& o) {
  if (o.dt == 0.0) o.dt = 1.0 / model.demo_rate_hz;
  if (o.duration == 0.0) o.duration = (model.demo_samples - 1.0) / model.demo_rate_hz;
  if (!(o.dt > 0.0) ||
      o.dt * model.tau_per_second() > node::NodeIntegrator::kMaxSubsteps * model.tau_step()) {
    throw std::invalid_argument("--dt must be in (0, " +
                                std::to_string(node::NodeIntegrator::kMaxSubsteps / model.demo_rate_hz) +
                                "] s");
  }
  if (!(o.duration > 0.0) || o.duration / o.dt > 1e7)
    throw std::invalid_argument("--duration must be positive and at most 1e7 periods");
}

// The run from --start; throws std::invalid_argument.
Run start_run(const node::NodeModel& model, const std::string& start_text) {
  const auto v = parse_numbers(start_text, 11, "--start");
  const Eigen::Quaterniond q(v[7], v[8], v[9], v[10]);
  if (std::abs(q.norm() - 1.0) > 1e-3) throw std::invalid_argument("--start: quaternion is not unit");
  const Pose pose{Eigen::Vector3d(v[4], v[5], v[6]), q.normalized()};
  return {"start", model.state, model.state.to_state(NodeFeatures(v[0], v[1], v[2], v[3]), pose), {}, {},
          {},      {}};
}

// One run per chosen demonstration of --demos, from its first sample; throws on a bad file or --demo.
std::vector<Run> demo_runs(const node::NodeModel& model, const std::string& demos_csv, int demo) {
  const node_train::DemoSet set = node_train::load_demo_csv(demos_csv);
  const int count = static_cast<int>(set.demos.size());
  if (demo < -1 || demo >= count) {
    throw std::invalid_argument("--demo must be -1 or in [0, " + std::to_string(count - 1) + "]");
  }
  // The state of a start is relative to the model's goal q_g, as at run time. Only a per-demo-goal model
  // on its own training file uses each demonstration's stored goal (the rollouts of the training
  // summary). Goals recomputed from another file would rotate every start: from the shipped mouse
  // validation start, 5.7 degrees, enough to send a model 1.6 m away (docs/node.md, issue 11).
  const auto& t = model.training;
  const bool own_goals = t.goal_mode == node::GoalMode::per_demo &&
                         fs::path(demos_csv).filename().string() == t.dataset &&
                         t.demo_goals.size() == set.demos.size();
  std::vector<Run> runs;
  for (int i = 0; i < count; ++i) {
    if (demo != -1 && demo != i) continue;
    const auto& samples = set.demos[static_cast<std::size_t>(i)].samples;
    node::StateMap map = model.state;
    if (own_goals) map.goal = t.demo_goals[static_cast<std::size_t>(i)];
    const Box box = node_train::squared_box_px(samples.front(), model.image_width, model.image_height);
    const Pose start{samples.front().position_m, samples.front().orientation};
    Run r{"demo " + std::to_string(i),
          map,
          map.to_state(node_features(box, model.image_width, model.image_height), start),
          {},
          {},
          {},
          {}};
    for (const auto& s : samples)
      r.demonstrated.push_back(Pose{s.position_m, s.orientation});
    r.demonstrated_end = r.demonstrated.back();
    runs.push_back(std::move(r));
  }
  return runs;
}

// Integrates `periods` steps of `dt` into r.steps and r.t and prints where the run ends. 0, or the exit code
// after saying why on stderr.
int integrate(const node::NodeModel& model, Run& r, double dt, long periods) {
  node::NodeIntegrator node(model, r.map);
  if (node.reset_state(r.x0) != Status::ok) {
    std::fprintf(stderr, "ildvs rollout: %s: start is not finite\n", r.name.c_str());
    return 2;
  }
  node::NodeStep first;
  first.belief_base_T_ee = r.map.pose(r.x0);
  first.belief_features = r.map.features(r.x0);
  r.steps.push_back(first);
  r.t.push_back(0.0);
  for (long k = 1; k <= periods; ++k) {
    r.steps.push_back(node.step(dt));
    r.t.push_back(static_cast<double>(k) * dt);
    if (r.steps.back().status != Status::ok) {
      std::fprintf(stderr, "ildvs rollout: %s: step %ld failed: %s\n", r.name.c_str(), k,
                   std::string(to_string(r.steps.back().status)).c_str());
      return 1;
    }
  }
  const Pose& end = r.steps.back().belief_base_T_ee;
  std::printf("%s: after %.3f s (tau %.4f) at p = (%.2f, %.2f, %.2f) cm, %.1f deg from the goal",
              r.name.c_str(), r.t.back(), r.steps.back().tau, 100 * end.position.x(), 100 * end.position.y(),
              100 * end.position.z(), angle_between_deg(end.orientation, model.state.goal));
  if (r.demonstrated_end) {
    const auto e = node_train::final_pose_error(end, *r.demonstrated_end);
    std::printf("; demonstration ends %.2f cm and %.2f deg away", e.position_cm, e.angle_deg);
  }
  std::printf("\n");
  return 0;
}

// <out>.csv: one row per step of every run. False after saying why on stderr.
bool write_csv(const std::string& out, const std::vector<Run>& runs) {
  std::ofstream csv(out + ".csv");
  if (!csv) {
    std::fprintf(stderr, "ildvs rollout: cannot write '%s.csv'\n", out.c_str());
    return false;
  }
  csv << "run,t_s,tau,f1,f2,f3,f4,x_m,y_m,z_m,qw,qx,qy,qz,vx_mps,vy_mps,vz_mps,wx_radps,wy_radps,wz_"
         "radps\n";
  csv.precision(10);
  for (const auto& r : runs) {
    for (std::size_t k = 0; k < r.steps.size(); ++k) {
      const auto& s = r.steps[k];
      const auto& p = s.belief_base_T_ee;
      csv << r.name << ',' << r.t[k] << ',' << s.tau;
      for (int i = 0; i < 4; ++i)
        csv << ',' << s.belief_features[i];
      csv << ',' << p.position.x() << ',' << p.position.y() << ',' << p.position.z() << ','
          << p.orientation.w() << ',' << p.orientation.x() << ',' << p.orientation.y() << ','
          << p.orientation.z();
      for (int i = 0; i < 6; ++i)
        csv << ',' << s.sigma_base[i];
      csv << '\n';
    }
  }
  return true;
}

// <out>.png: every rollout beside the demonstration it started from.
void write_png(const std::string& out, const std::string& model_path, const node::NodeModel& model,
               const std::vector<Run>& runs) {
  std::vector<PoseTrack> tracks;
  Eigen::Vector3d goal_position = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto& r = runs[i];
    PoseTrack rolled{r.name + " rollout", r.t, {}, i, true};
    for (const auto& s : r.steps)
      rolled.poses.push_back(s.belief_base_T_ee);
    goal_position += rolled.poses.back().position / static_cast<double>(runs.size());
    if (!r.demonstrated.empty()) {
      PoseTrack shown{r.name, {}, r.demonstrated, i, false};
      for (std::size_t k = 0; k < r.demonstrated.size(); ++k)
        shown.time_s.push_back(static_cast<double>(k) / model.demo_rate_hz);
      tracks.push_back(std::move(shown));
    }
    tracks.push_back(std::move(rolled));
  }
  save_pose_tracks_png(out + ".png", "ildvs rollout " + fs::path(model_path).filename().string(), tracks,
                       model.state.goal, goal_position);
}

}  // namespace

int rollout_main(int argc, char** argv) {
  RolloutOptions o;
  if (const auto rc = parse_options(argc, argv, o)) return *rc;

  node::NodeModel model;
  std::vector<Run> runs;
  try {
    model = node::load_model(o.model_path);
    if (o.demos_csv.empty() == o.start_text.empty())
      throw std::invalid_argument("give exactly one of --demos and --start");
    resolve_timing(model, o);
    if (!o.start_text.empty()) {
      runs.push_back(start_run(model, o.start_text));
    } else {
      runs = demo_runs(model, o.demos_csv, o.demo);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ildvs rollout: %s\n", e.what());
    return 2;
  }
  std::printf("%s\n%s\n", o.model_path.c_str(), node::describe(model).c_str());

  const long periods = std::lround(o.duration / o.dt);
  for (auto& r : runs) {
    if (const int rc = integrate(model, r, o.dt, periods); rc != 0) return rc;
  }

  const fs::path parent = fs::path(o.out).parent_path();
  if (!parent.empty()) fs::create_directories(parent);
  if (!write_csv(o.out, runs)) return 1;
  write_png(o.out, o.model_path, model, runs);
  std::printf("wrote %s.csv and %s.png\n", o.out.c_str(), o.out.c_str());
  return 0;
}

}  // namespace ildvs::tools
