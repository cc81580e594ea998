// `ildvs node-check`: how a NODE model behaves off its demonstrations (issue 11). Open-loop rollouts, as the
// run time integrates them, from seeded perturbed starts around each demonstration's first sample (pose
// offset plus the box the sim camera predicts for it), each compared with that demonstration's final pose and
// checked against the model's envelope at every step.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>

#include "cli/args.hpp"
#include "cli/progress.hpp"
#include "core/frames.hpp"
#include "node/model.hpp"
#include "node/node_cli.hpp"
#include "node_train/demo_csv.hpp"
#include "node_train/perturbed_starts.hpp"
#include "node_train/robustness.hpp"
#include "sim/scene_file.hpp"
#include "subcommands.hpp"

namespace ildvs::tools {
namespace {

namespace fs = std::filesystem;

// The sim camera's box for an end-effector pose, in pixels of the model's image (the world's image may be
// another size with the same field of view).
node_train::BoxFromPose sim_box(const sim::SimWorld& world, double image_width, double image_height) {
  return [&world, image_width, image_height](const Pose& base_T_ee) -> std::optional<Box> {
    const auto& c = world.camera;
    const auto box = sim::visible_box(world.scene, c.intrinsics, compose(base_T_ee, c.ee_T_cam));
    if (!box) return std::nullopt;
    const double su = image_width / c.intrinsics.width, sv = image_height / c.intrinsics.height;
    return Box{box->u_min * su, box->v_min * sv, box->u_max * su, box->v_max * sv};
  };
}

void print_row(const std::string& name, const node_train::RobustnessSummary& s) {
  std::printf(
      "| %s | %d | %.1f %% (%d) | %d | %d | %.2f cm, %.2f deg | %.2f cm, %.2f deg | %.2f cm, %.2f deg |\n",
      name.c_str(), s.starts, 100.0 * s.reached_fraction(), s.reached, s.left, s.unflagged, s.median_cm,
      s.median_deg, s.p95_cm, s.p95_deg, s.max_cm, s.max_deg);
}

void write_outcomes_csv(const std::string& path, const std::vector<node_train::PerturbedStart>& starts,
                        const std::vector<node_train::StartOutcome>& outcomes) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
  out << "demo,index,offset_cm,offset_deg,u_min_px,v_min_px,u_max_px,v_max_px,end_x_cm,end_y_cm,end_z_cm,"
         "end_cm,end_deg,reached,min_weight,outside_bounds,left_envelope,left_at_s,left_block\n";
  out.precision(6);
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const auto& s = starts[i];
    const auto& o = outcomes[i];
    const Eigen::Vector3d end_cm = 100.0 * o.end_pose.position;
    out << s.demo << ',' << s.index << ',' << s.offset_cm << ',' << s.offset_deg << ',' << s.box_px.u_min
        << ',' << s.box_px.v_min << ',' << s.box_px.u_max << ',' << s.box_px.v_max << ',' << end_cm.x() << ','
        << end_cm.y() << ',' << end_cm.z() << ',' << o.end.position_cm << ',' << o.end.angle_deg << ','
        << o.reached << ',' << o.min_weight << ',' << o.outside_bounds << ',' << o.left_envelope << ','
        << (o.left_envelope ? o.left_at_s : -1.0) << ',' << node::to_string(o.left_block) << '\n';
  }
  if (!out) throw std::runtime_error("error writing '" + path + "'");
}

}  // namespace

int node_check_main(int argc, char** argv) {
  cli::ArgParser args(
      "ildvs node-check",
      "Rolls a NODE model out open-loop from seeded perturbed starts around each demonstration's first\n"
      "sample (a pose offset and the box the sim camera predicts for it) and reports how many end near\n"
      "the demonstration's final pose and whether the belief left the model's envelope on the way.");
  std::string model_path, demos_csv, world_path, out;
  int starts = 200, threads = 2;
  std::uint64_t seed = 1;
  double radius_cm = 5.0, angle_deg = 15.0, dt = 0.0, duration = 0.0, max_cm = 5.0, max_deg = 10.0;
  double min_reached = 0.0;
  std::string goal = "demo";
  bool quiet = false;
  args.positional("model.node", model_path, "model file written by ildvs train")
      .option("--demos", demos_csv,
              "demonstration CSV whose starts are perturbed and whose ends are the goals")
      .option("--world", world_path, "sim world that predicts the boxes (default: config/sim/<task>.yaml)")
      .option("--starts", starts, "perturbed starts per demonstration")
      .option("--seed", seed, "seed of the perturbations")
      .option("--radius-cm", radius_cm, "position offset: uniform in a ball of this radius, cm")
      .option("--angle-deg", angle_deg, "orientation offset: rotation vector uniform in a ball of this angle")
      .option("--dt", dt, "integration period, s; 0: one demonstration sample (0.001: the 1 kHz loop)")
      .option("--duration", duration, "seconds to integrate; 0: the demonstrations' length")
      .choice("--goal", goal, {"demo", "task"},
              "compare each end with its demonstration's final pose, or with the task goal (mean final "
              "position, mean final orientation)")
      .option("--max-cm", max_cm, "a rollout reaches the goal within this distance ...")
      .option("--max-deg", max_deg, "... and this angle of its demonstration's final pose")
      .option("--min-reached", min_reached,
              "exit 1 when fewer than this fraction of the perturbed rollouts reach the goal")
      .option("--threads", threads, "threads for the rollouts (results do not depend on it)")
      .option("--out", out, "also write every start's outcome to this CSV")
      .flag("--quiet", quiet, "no progress bar")
      .epilog(
          "A rollout leaves the envelope when its belief goes past the demonstrations' range by the model's\n"
          "margin in some dimension (envelope weight 0); 'missed, not flagged' counts rollouts that end "
          "away\n"
          "from the goal without ever leaving it. Unperturbed rollouts from the training starts are "
          "reported\n"
          "too.");
  if (auto rc = args.parse(argc, argv)) return *rc;

  node::NodeModel model;
  node_train::DemoSet demos;
  sim::SimWorld world;
  try {
    if (demos_csv.empty()) throw std::invalid_argument("--demos is required");
    if (starts < 1) throw std::invalid_argument("--starts must be at least 1");
    if (threads < 1) throw std::invalid_argument("--threads must be at least 1");
    if (!(radius_cm >= 0.0) || !(angle_deg >= 0.0) || !(angle_deg <= 180.0))
      throw std::invalid_argument("--radius-cm and --angle-deg must be non-negative (angle at most 180)");
    if (!(max_cm > 0.0) || !(max_deg > 0.0))
      throw std::invalid_argument("--max-cm and --max-deg must be positive");
    if (!(min_reached >= 0.0) || !(min_reached <= 1.0))
      throw std::invalid_argument("--min-reached must be in [0, 1]");
    if (dt < 0.0 || duration < 0.0) throw std::invalid_argument("--dt and --duration must not be negative");
    model = node::load_model(model_path);
    if (dt > 0.0 && dt * model.tau_per_second() > node::NodeIntegrator::kMaxSubsteps * model.tau_step()) {
      throw std::invalid_argument("--dt must be at most " +
                                  std::to_string(node::NodeIntegrator::kMaxSubsteps / model.demo_rate_hz) +
                                  " s");
    }
    demos = node_train::load_demo_csv(demos_csv);
    if (world_path.empty())
      world_path = std::string(ILDVS_SOURCE_DIR) + "/config/sim/" + task_name(demos_csv) + ".yaml";
    world = sim::load_sim_world(world_path);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ildvs node-check: %s\n", e.what());
    return 2;
  }

  const node_train::BoxFromPose box_at = sim_box(world, model.image_width, model.image_height);
  node_train::PerturbationOptions po;
  po.starts_per_demo = starts;
  po.position_radius_m = radius_cm / 100.0;
  po.angle_deg = angle_deg;
  po.seed = seed;
  node_train::PerturbationOptions unperturbed;
  unperturbed.starts_per_demo = 1;
  unperturbed.position_radius_m = 0.0;
  unperturbed.angle_deg = 0.0;
  node_train::RobustnessOptions ro;
  ro.dt_s = dt;
  ro.duration_s = duration;
  ro.max_position_cm = max_cm;
  ro.max_angle_deg = max_deg;
  ro.threads = threads;
  if (goal == "task") ro.common_goal = node_train::task_goal(demos);

  node_train::PerturbedStarts perturbed, own;
  try {
    perturbed = node_train::perturbed_starts(demos, model.image_width, model.image_height, box_at, po);
    own = node_train::perturbed_starts(demos, model.image_width, model.image_height, box_at, unperturbed);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ildvs node-check: %s (world %s)\n", e.what(), world_path.c_str());
    return 2;
  }
  const auto& t = model.training;
  std::printf("%s: trained on '%s', seed %llu, %llu iterations\n%s\n", model_path.c_str(), t.dataset.c_str(),
              static_cast<unsigned long long>(t.seed), static_cast<unsigned long long>(t.iterations),
              node::describe_envelope(model.envelope).c_str());
  std::printf(
      "%d starts around each of %zu demonstrations of %s (seed %llu): position uniform in a %.3g cm ball, "
      "orientation a rotation uniform in a %.3g deg ball, box from %s (%d draws refused: object not in "
      "view)\n",
      starts, demos.demos.size(), demos_csv.c_str(), static_cast<unsigned long long>(seed), radius_cm,
      angle_deg, world_path.c_str(), perturbed.rejected);
  std::fflush(stdout);

  std::vector<node_train::StartOutcome> outcomes, own_outcomes;
  try {
    std::optional<cli::ProgressBar> bar;
    if (!quiet) bar.emplace("rollouts", perturbed.starts.size());
    outcomes = node_train::run_starts(model, demos, perturbed.starts, ro, [&](std::size_t done) {
      if (bar) bar->update(done);
    });
    if (bar) bar->finish();
    own_outcomes = node_train::run_starts(model, demos, own.starts, ro);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ildvs node-check: %s\n", e.what());
    return 2;
  }

  std::printf("reached: within %.3g cm and %.3g deg of %s\n", max_cm, max_deg,
              goal == "task" ? "the task goal (mean final pose)" : "the demonstration's final pose");
  std::printf(
      "| starts | n | reached | left envelope | missed, not flagged | median end error | p95 | max |\n"
      "|---|---|---|---|---|---|---|---|\n");
  for (int d = 0; d < static_cast<int>(demos.demos.size()); ++d)
    print_row("demo " + std::to_string(d), node_train::summarise(outcomes, d));
  const node_train::RobustnessSummary all = node_train::summarise(outcomes);
  print_row("all", all);
  std::printf("training starts (unperturbed):");
  double mean_cm = 0.0, mean_deg = 0.0;
  for (const auto& o : own_outcomes) {
    std::printf(" %.2f cm %.2f deg%s;", o.end.position_cm, o.end.angle_deg, o.left_envelope ? " (left)" : "");
    mean_cm += o.end.position_cm / static_cast<double>(own_outcomes.size());
    mean_deg += o.end.angle_deg / static_cast<double>(own_outcomes.size());
  }
  std::printf(" mean %.2f cm %.2f deg\n", mean_cm, mean_deg);
  if (all.failed) std::printf("%d rollouts stopped on a failed step (non-finite belief)\n", all.failed);
  if (!out.empty()) {
    try {
      const fs::path parent = fs::path(out).parent_path();
      if (!parent.empty()) fs::create_directories(parent);
      write_outcomes_csv(out, perturbed.starts, outcomes);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "ildvs node-check: %s\n", e.what());
      return 1;
    }
    std::printf("wrote %s\n", out.c_str());
  }
  if (all.reached_fraction() < min_reached) {
    std::printf("%.1f %% reached the goal, below --min-reached %.3g\n", 100.0 * all.reached_fraction(),
                min_reached);
    return 1;
  }
  return 0;
}

}  // namespace ildvs::tools
