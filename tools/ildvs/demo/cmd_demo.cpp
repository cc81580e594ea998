// `ildvs demo`: the whole closed loop on the built-in default. The simulated camera (ildvs-perception, `sim`
// source, colour detector) sees the world fitted to a real demonstration task; its features go over DDS to
// ildvs-controld (IL-DVS with the task's NODE model, loopback robot), whose measured pose moves the camera.
// This command is the operator: it writes the run's configs, trains the NODE if its model is missing, starts
// both processes, arms and starts over rt/ildvs/command, waits on rt/ildvs/status until converged (or a
// fault, or the timeout), stops everything with SIGTERM and reports: a table, out/demo/demo.png, frames.png
// and the status recording.
#include <signal.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "cli/args.hpp"
#include "common/dds_options.hpp"
#include "control/feature_screen.hpp"
#include "dds/wire_pose.hpp"
#include "demo/demo_report.hpp"
#include "demo/demo_task.hpp"
#include "demo/run_summary.hpp"
#include "eval/drop_model.hpp"
#include "evaluate/evaluate_config.hpp"
#include "node_train/demo_csv.hpp"
#include "runs/demo_configs.hpp"
#include "runs/live_run.hpp"
#include "runs/model_cache.hpp"
#include "sim/scene_file.hpp"
#include "subcommands.hpp"
#include "topic/topic_common.hpp"
#include "wire/status_codes.hpp"

namespace ildvs::tools {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using control::State;

// nullopt for a state code this build does not know (a controller it does not match, a corrupt sample).
std::optional<demo::StatusPoint> to_point(const msg::Status& s, std::int64_t start_stamp_ns) {
  const std::optional<State> state = wire::state_from_wire(s.state);
  if (!state) return std::nullopt;
  demo::StatusPoint p;
  p.t_s = static_cast<double>(s.stamp_ns - start_stamp_ns) * 1e-9;
  p.state = *state;
  p.eta_px = s.eta_px;
  p.alpha = s.alpha;
  p.measured = dds::pose_from_wire(s.pose_measured);
  p.fault_bits = s.fault_bits;
  p.state_reason = msg::text(s.state_reason);
  return p;
}

struct Options {
  std::string task = "mouse";
  int demo = 0;
  int start_step = 0;
  std::string scheme = "ildvs";
  std::string sigma_split = "paper";
  std::string depth = "table-plane";
  std::string goal = "rendered";
  std::string interaction;  // empty: the controld template's
  std::string model;
  std::string out = "out/demo";
  std::string source_dir = ILDVS_SOURCE_DIR;
  std::string controld = ILDVS_CONTROLD_PATH;
  std::string perception = ILDVS_PERCEPTION_PATH;
  double timeout_s = 60.0;
  double settle_s = 1.0;
  bool quiet = false;
};

// The task: demonstrations, the world fitted to them, and the demonstration to reproduce.
struct DemoInputs {
  std::string demos_file;
  std::string world_file;
  node_train::DemoSet demos;
  sim::SimWorld world;
  demo::DemoTask task;
};

// nullopt after saying why on stderr (bad input: exit 2).
std::optional<DemoInputs> load_task(const Options& o) {
  DemoInputs in;
  in.demos_file = o.source_dir + "/data/demos/" + o.task + "_train.csv";
  in.world_file = fs::absolute(o.source_dir + "/config/sim/" + o.task + ".yaml").string();
  try {
    in.demos = node_train::load_demo_csv(in.demos_file);
    in.world = sim::load_sim_world(in.world_file);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ildvs demo: %s\n", e.what());
    return std::nullopt;
  }
  const auto& cam = in.world.camera.intrinsics;
  try {
    in.task = demo::make_demo_task(in.demos, o.demo, cam.width, cam.height, o.start_step);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "ildvs demo: --demo/--start-step: %s\n", e.what());
    return std::nullopt;
  }
  if (o.goal == "rendered") {
    const auto box = demo::rendered_goal_box(in.task, in.world);
    if (!box) {
      std::fprintf(
          stderr,
          "ildvs demo: --goal rendered: the object is not in view from demonstration %d's final pose\n",
          o.demo);
      return std::nullopt;
    }
    in.task.desired_box_px = *box;
  }
  // A goal cut by the image border is the shipped cup task's (every demonstration ends with the cup at the
  // right and bottom edges): accepted, and said, since its squared box reaches beyond the image.
  if (const auto borders = control::borders_touched(in.task.final_raw_box_px, cam.width, cam.height, 2.0)) {
    std::printf("ildvs demo: the goal's detector box touches the image border (%s): a truncated goal\n",
                control::border_names(borders).c_str());
  }
  return in;
}

// The output folder, absolute, without a previous run's frames.
std::string prepare_out_dir(const std::string& out_option) {
  fs::create_directories(out_option);
  const std::string out = fs::absolute(out_option).lexically_normal().string();
  fs::remove_all(fs::path(out) / "frames");
  return out;
}

// The NODE model's path ("" for the dvs scheme, which has none), trained by our own trainer when it is
// missing or cannot be used; nullopt after saying why on stderr.
std::optional<std::string> demo_model(const Options& o, const std::string& demos_file,
                                      const std::string& out) {
  if (o.scheme == "dvs") return std::string();
  const std::string model = fs::absolute(o.model.empty() ? "models/" + o.task + ".node" : o.model).string();
  if (const std::string error = ensure_model(model, demos_file, out + "/train.log"); !error.empty()) {
    std::fprintf(stderr, "ildvs demo: %s\n", error.c_str());
    return std::nullopt;
  }
  return model;
}

DemoConfigFiles write_configs(const Options& o, const DdsOptions& dds_options, const DemoInputs& task,
                              const std::string& out, const std::string& model) {
  DemoConfigInputs in =
      demo_config_inputs(out, o.source_dir, dds_options.settings_path, dds_options.domain, task.world_file,
                         task.world, task.task, o.task, o.scheme, o.sigma_split);
  in.depth = o.depth;
  in.interaction = o.interaction;
  in.model_file = model;
  const DemoConfigFiles files = write_demo_configs(in);
  std::printf(
      "ildvs demo: task %s, demonstration %d from step %d, scheme %s (sigma split %s)%s%s\n"
      "  configs: %s, %s\n",
      o.task.c_str(), o.demo, o.start_step, o.scheme.c_str(), o.sigma_split.c_str(),
      model.empty() ? "" : ", model ", model.c_str(), files.controld.c_str(), files.perception.c_str());
  std::fflush(stdout);
  return files;
}

// Both processes over DDS until converged, a fault or the timeout, with a progress line a second.
LiveRunResult servo(const Options& o, const DemoConfigFiles& files, const std::string& out) {
  LiveRunConfig live;
  live.files = files;
  live.out_dir = out;
  live.controld = o.controld;
  live.perception = o.perception;
  live.duration_s = o.timeout_s;
  live.settle_s = o.settle_s;
  double last_print = -1.0;
  live.on_status = [&](const msg::Status& s, double t) {
    if (o.quiet || t - last_print < 1.0) return;
    std::printf("  t = %5.1f s  %-9s  eta %7.2f px  alpha %.2f\n", t,
                wire::state_name_from_wire(s.state).c_str(), s.eta_px, s.alpha);
    std::fflush(stdout);
    last_print = t;
  };
  std::printf("ildvs demo: servoing (timeout %.0f s)\n", o.timeout_s);
  std::fflush(stdout);
  return run_live(live);
}

// The run's status history as summary points; samples with a state code this build does not know are left
// out, and counted on stderr.
std::vector<demo::StatusPoint> status_points(const LiveRunResult& run) {
  std::vector<demo::StatusPoint> points;
  std::size_t unknown_states = 0;
  for (const auto& received : run.history) {
    if (auto point = to_point(received.status, run.start_stamp_ns)) {
      points.push_back(*point);
    } else {
      ++unknown_states;
    }
  }
  if (unknown_states > 0) {
    std::fprintf(stderr,
                 "ildvs demo: %zu status samples with an unknown state code left out of the summary\n",
                 unknown_states);
  }
  return points;
}

// The cup task's measure: where the held object would fall if the gripper opened now (ildvs evaluate's drop
// model, config/evaluate.yaml). Nothing for a world without a cup or a run without status.
void print_drop_score(const Options& o, const sim::SimWorld& world,
                      const std::vector<demo::StatusPoint>& points) {
  const auto opening = sim::cup_opening(world.scene);
  if (!opening || points.empty()) return;
  try {
    const auto ec = evaluate::load_evaluate_config(o.source_dir + "/config/evaluate.yaml");
    const eval::DropModel m{opening->radius_m, opening->rim_width_m,
                            opening->centre_m.z() - world.scene.table.height_m, ec.object_radius_m,
                            ec.tool_offset_m};
    const eval::DropResult d =
        eval::score_drop(points.back().measured, opening->centre_m.head<2>(), world.scene.table.height_m, m);
    std::printf(
        "  a dropped object would land %.1f cm from the cup's axis (opening radius %.1f cm): %s, %g %%\n",
        100.0 * d.distance_m, 100.0 * m.cup_inner_radius_m, std::string(eval::to_string(d.outcome)).c_str(),
        d.score_pct);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ildvs demo: no drop score: %s\n", e.what());
  }
}

// out/demo/demo.png and, when the perception process wrote frames, frames.png.
void write_plots(const Options& o, const demo::DemoTask& task, const DemoConfigFiles& files,
                 const std::vector<demo::StatusPoint>& points, const std::string& out) {
  DemoPlotInputs plot;
  plot.title = "ildvs demo: " + o.task + " task, demonstration " + std::to_string(o.demo) + ", " + o.scheme;
  plot.e0_px = files.e0_px;
  plot.e1_px = files.e1_px;
  plot.converge_eta_px = files.converge_eta_px;
  plot.lambda_per_s = files.lambda_per_s;
  write_demo_png(out + "/demo.png", points, task, plot);
  const bool frames = write_frames_png(out + "/frames.png", files.frames_dir);
  std::printf("\nwrote %s/demo.png%s, %s/status.jsonl, logs in %s\n", out.c_str(),
              frames ? (", " + out + "/frames.png").c_str() : "", out.c_str(), out.c_str());
}

// Sets up, servos, reports. Returns the exit code.
int run(const Options& o, const DdsOptions& dds_options) {
  const std::optional<DemoInputs> task = load_task(o);
  if (!task) return 2;
  const std::string out = prepare_out_dir(o.out);
  const std::optional<std::string> model = demo_model(o, task->demos_file, out);
  if (!model) return 1;
  const DemoConfigFiles files = write_configs(o, dds_options, *task, out, *model);

  const LiveRunResult run = servo(o, files, out);
  if (!run.started) {
    std::fprintf(stderr, "ildvs demo: %s\n", run.error.c_str());
    return 1;
  }
  const std::string outcome = run.outcome == "duration" ? "timeout" : run.outcome;
  std::printf("ildvs demo: %s; ildvs-controld exit %d, ildvs-perception exit %d%s\n", outcome.c_str(),
              run.controld_exit, run.perception_exit, run.killed ? " (a process had to be killed)" : "");

  const std::vector<demo::StatusPoint> points = status_points(run);
  const demo::RunSummary summary = demo::summarise_run(points, task->task.goal);
  std::printf("\n%s", demo::format_summary(summary).c_str());
  print_drop_score(o, task->world, points);
  write_plots(o, task->task, files, points, out);
  const bool clean =
      outcome == "converged" && summary.faults == 0 && run.controld_exit == 0 && run.perception_exit == 0;
  return clean ? 0 : 1;
}

}  // namespace

int demo_main(int argc, char** argv) {
  Options o;
  DdsOptions dds_options;
  cli::ArgParser args(
      "ildvs demo",
      "The whole closed loop on a real demonstration task: simulated camera -> ildvs-perception -> "
      "DDS -> ildvs-controld (IL-DVS, NODE) -> robot -> camera pose. Writes out/demo/.");
  args.choice("--task", o.task, {"mouse", "cup"},
              "demonstration task (data/demos/<task>_train.csv, config/sim/<task>.yaml)")
      .option("--demo", o.demo, "which demonstration to reproduce: start pose and desired box (0-based)")
      .option("--start-step", o.start_step,
              "start the robot at this sample of the demonstration instead of its first (a shorter run)")
      .choice("--scheme", o.scheme, {"ildvs", "dvs", "iil"}, "control scheme")
      .choice("--sigma-split", o.sigma_split, {"paper", "full"},
              "paper: the orientation is the NODE's, the primary task moves the camera's translation and "
              "sigma's linear part is projected; full: the 6-D NODE twist is projected into the 6-D law")
      .choice(
          "--interaction", o.interaction, {"corner_points", "squared_box"},
          "corner_points: the squared box's corners move like points on the object (the paper); squared_box: "
          "the detector box's edges do, a border-clipped edge stays put, and the corners follow the squaring")
      .choice("--goal", o.goal, {"rendered", "recorded"},
              "the desired box: as the sim camera sees it from the demonstration's final pose (consistent "
              "with the "
              "simulated world), or the demonstration's last recorded detector box (the authors')")
      .choice("--depth", o.depth, {"object-size", "constant", "table-plane"},
              "the corners' depth in the interaction matrix: from the object's size and the box, the "
              "authors' constant 0.17 m, or where the ray through the box centre meets the object's "
              "mid-height plane (needs the camera pose; unaffected by a border-clipped box)")
      .option("--model", o.model,
              "NODE model (default models/<task>.node; trained with ildvs train when missing)")
      .option("--timeout", o.timeout_s, "give up after this many seconds of servoing")
      .option("--settle", o.settle_s, "keep recording this long after convergence")
      .option("--out", o.out, "output folder")
      .option("--source-dir", o.source_dir, "the checkout (data/demos, config/)")
      .option("--controld", o.controld, "ildvs-controld executable")
      .option("--perception", o.perception, "ildvs-perception executable")
      .flag("--quiet", o.quiet, "no progress lines")
      .epilog(
          "Exit codes: 0 converged without a fault and both processes exited cleanly, 1 otherwise, 2 bad "
          "arguments or input.");
  add_dds_options(args, dds_options);
  if (auto code = args.parse(argc, argv)) return *code;
  if (o.demo < 0 || !(o.timeout_s > 0.0) || o.settle_s < 0.0) {
    std::fprintf(stderr, "ildvs demo: --demo must be >= 0, --timeout > 0, --settle >= 0\n");
    return 2;
  }
  topic::install_stop_handlers();
  return run(o, dds_options);
}

}  // namespace ildvs::tools
