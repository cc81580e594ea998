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

#include "cli/args.hpp"
#include "demo/demo_task.hpp"
#include "demo/run_summary.hpp"
#include "demo_configs.hpp"
#include "demo_operator.hpp"
#include "demo_report.hpp"
#include "node_train/demo_csv.hpp"
#include "sim/scene_file.hpp"
#include "subcommands.hpp"
#include "supervised_process.hpp"
#include "topic_common.hpp"

namespace ildvs::tools {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using control::State;

std::string self_path() {
  std::error_code ec;
  const auto p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("ildvs") : p.string();
}

std::string log_tail(const std::string& path, std::size_t bytes = 1500) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return "";
  std::fseek(f, 0, SEEK_END);
  const long size = std::ftell(f);
  std::fseek(f, std::max(0L, size - static_cast<long>(bytes)), SEEK_SET);
  std::string text(static_cast<std::size_t>(std::min<long>(size, static_cast<long>(bytes))), '\0');
  text.resize(std::fread(text.data(), 1, text.size(), f));
  std::fclose(f);
  return text;
}

demo::StatusPoint to_point(const msg::Status& s, std::int64_t start_stamp_ns) {
  demo::StatusPoint p;
  p.t_s = static_cast<double>(s.stamp_ns - start_stamp_ns) * 1e-9;
  p.state = static_cast<State>(s.state);
  p.eta_px = s.eta_px;
  p.alpha = s.alpha;
  p.measured.position = Eigen::Vector3d(s.pose_measured[0], s.pose_measured[1], s.pose_measured[2]);
  p.measured.orientation =
      Eigen::Quaterniond(s.pose_measured[3], s.pose_measured[4], s.pose_measured[5], s.pose_measured[6]);
  p.fault_bits = s.fault_bits;
  p.state_reason = msg::text(s.state_reason);
  return p;
}

// The least distance of the desired box from the image border the demo accepts: a few frames of overshoot at
// the approach speed near the goal (the mouse task's closest is 126 px).
constexpr double kMinGoalMarginPx = 10.0;

struct Options {
  std::string task = "mouse";
  int demo = 0;
  int start_step = 0;
  std::string scheme = "ildvs";
  std::string sigma_split = "full";
  std::string model;
  std::string out = "out/demo";
  std::string source_dir = ILDVS_SOURCE_DIR;
  std::string controld = ILDVS_CONTROLD_PATH;
  std::string perception = ILDVS_PERCEPTION_PATH;
  double timeout_s = 60.0;
  double settle_s = 1.0;
  bool quiet = false;
};

// Starts, waits, reports. Returns the exit code.
int run(const Options& o, const topic::DdsOptions& dds_options) {
  // The task: demonstrations and the world fitted to them.
  const std::string demos_file = o.source_dir + "/data/demos/" + o.task + "_train.csv";
  const std::string world_file = fs::absolute(o.source_dir + "/config/sim/" + o.task + ".yaml").string();
  node::DemoSet demos;
  sim::SimWorld world;
  try {
    demos = node::load_demo_csv(demos_file);
    world = sim::load_sim_world(world_file);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ildvs demo: %s\n", e.what());
    return 2;
  }
  const auto& cam = world.camera.intrinsics;
  demo::DemoTask task;
  try {
    task = demo::make_demo_task(demos, o.demo, cam.width, cam.height, o.start_step);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "ildvs demo: --demo/--start-step: %s\n", e.what());
    return 2;
  }
  // A goal on the image border cannot be servoed to: any overshoot, or squaring a box the border clips, puts
  // a corner outside the image, and the controller rightly rejects such features and holds until the timeout.
  // The shipped cup demonstrations all end with the cup cut by the right and bottom edges (margins 0.3, -50,
  // -33, -25 px); the mouse ones end at least 126 px inside. Refuse instead of running a demo that holds on
  // the first overshoot (IL-DVS: at 3.7 s; plain DVS reaches the image goal but 249 mm / 106 deg off the
  // pose).
  if (const double margin = demo::goal_margin_px(task, cam.width, cam.height); margin < kMinGoalMarginPx) {
    std::fprintf(
        stderr,
        "ildvs demo: task %s, demonstration %d cannot be reproduced: its final box (the desired features) "
        "%s %.1f px %s the image, at least %.0f px inside are needed.\n"
        "  The object ends cut off by the image border, so the goal sits on the border: the controller "
        "rejects features whose corners leave the image and holds on the first overshoot.\n"
        "  Needed: demonstrations whose final view keeps the whole object in the image (README: the cup "
        "task).\n",
        o.task.c_str(), o.demo, margin >= 0.0 ? "lies" : "reaches", std::abs(margin),
        margin >= 0.0 ? "inside" : "outside", kMinGoalMarginPx);
    return 2;
  }
  fs::create_directories(o.out);
  const std::string out = fs::absolute(o.out).lexically_normal().string();
  fs::remove_all(fs::path(out) / "frames");

  // The NODE model: trained by our own trainer when it is missing.
  std::string model;
  if (o.scheme != "dvs") {
    model = fs::absolute(o.model.empty() ? "models/" + o.task + ".node" : o.model).string();
    if (!fs::exists(model)) {
      std::fprintf(stderr, "ildvs demo: no NODE model at %s: training one (ildvs train %s)\n", model.c_str(),
                   demos_file.c_str());
      fs::create_directories(fs::path(model).parent_path());
      SupervisedProcess train("ildvs train", {self_path(), "train", demos_file, "--out", model, "--quiet"},
                              out + "/train.log");
      const auto code = train.wait(10min);
      if (code != 0 || !fs::exists(model)) {
        std::fprintf(stderr, "ildvs demo: training failed (exit %d); log %s:\n%s\n", code.value_or(-1),
                     train.log_path().c_str(), log_tail(train.log_path()).c_str());
        return 1;
      }
    }
  }

  DemoConfigInputs in;
  in.out_dir = out;
  in.config_dir = o.source_dir + "/config";
  in.dds_settings = dds_options.settings_path;
  in.domain = dds_options.domain;
  in.world_file = world_file;
  in.world = world;
  in.task = task;
  in.class_name = o.task;
  in.scheme = o.scheme;
  in.sigma_split = o.sigma_split;
  in.model_file = model;
  const DemoConfigFiles files = write_demo_configs(in);
  const dds::Settings settings = dds::load_settings(files.dds);
  std::printf(
      "ildvs demo: task %s, demonstration %d from step %d, scheme %s (sigma split %s)%s%s\n"
      "  configs: %s, %s\n",
      o.task.c_str(), o.demo, o.start_step, o.scheme.c_str(), o.sigma_split.c_str(),
      model.empty() ? "" : ", model ", model.c_str(), files.controld.c_str(), files.perception.c_str());
  std::fflush(stdout);

  DemoOperator op(settings, out + "/status.jsonl");
  const auto fail = [&](const std::string& what, const SupervisedProcess* p) {
    std::fprintf(stderr, "ildvs demo: %s\n", what.c_str());
    if (p)
      std::fprintf(stderr, "--- %s (%s):\n%s\n", p->name().c_str(), p->log_path().c_str(),
                   log_tail(p->log_path()).c_str());
    return 1;
  };

  auto controld = std::make_unique<SupervisedProcess>(
      "ildvs-controld", std::vector<std::string>{o.controld, "--config", files.controld},
      out + "/controld.log");
  if (!op.wait_status([](const msg::Status&) { return true; }, 15s)) {
    return fail(
        controld->poll_exit() ? "ildvs-controld exited at start-up" : "no status from ildvs-controld in 15 s",
        controld.get());
  }
  auto perception = std::make_unique<SupervisedProcess>(
      "ildvs-perception", std::vector<std::string>{o.perception, "--config", files.perception},
      out + "/perception.log");
  if (!op.wait_valid_features(20s)) {
    return fail(perception->poll_exit() ? "ildvs-perception exited at start-up"
                                        : "no valid features (the target in view) in 20 s",
                perception.get());
  }
  // The controller starts only on features it has accepted within its timeout: wait until its status says so
  // (a start refused because freshness lapsed in between is retried on the next such status).
  const auto controller_has_features = [&](const msg::Status& s) {
    return s.perception_alive && s.last_feature_seq > 0 && s.feature_age_s < files.features_timeout_s;
  };
  const auto arm = op.command("arm", 5s);
  if (!arm || arm->ack_result != ildvs_msgs_msg_Status_Constants_ACK_ACCEPTED) {
    return fail("arm: " + (arm ? "rejected: " + std::string(msg::text(arm->ack_reason))
                               : "no acknowledgement in 5 s"),
                controld.get());
  }
  std::optional<msg::Status> started;
  for (int attempt = 0; attempt < 3 && !started; ++attempt) {
    op.mark();
    if (!op.wait_status(controller_has_features, 10s))
      return fail("the controller reports no fresh features in 10 s", perception.get());
    const auto ack = op.command("start", 5s);
    if (!ack) return fail("start: no acknowledgement in 5 s", controld.get());
    if (ack->ack_result == ildvs_msgs_msg_Status_Constants_ACK_ACCEPTED) {
      started = ack;
    } else if (attempt == 2) {
      return fail("start: rejected: " + std::string(msg::text(ack->ack_reason)), controld.get());
    }
  }
  const std::int64_t start_stamp = started->stamp_ns;
  std::printf("ildvs demo: servoing (timeout %.0f s)\n", o.timeout_s);
  std::fflush(stdout);

  // Wait for the end: converged (plus a short settle to show it holds), a fault, a process gone, or the
  // timeout.
  std::string outcome = "timeout";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.timeout_s);
  std::optional<std::chrono::steady_clock::time_point> converged_at;
  double last_print = -1.0;
  while (!topic::stop_requested()) {
    op.pump(100ms);
    const auto now = std::chrono::steady_clock::now();
    const msg::Status& s = op.history().back().status;
    const double t = static_cast<double>(s.stamp_ns - start_stamp) * 1e-9;
    if (!o.quiet && t - last_print >= 1.0) {
      std::printf("  t = %5.1f s  %-9s  eta %7.2f px  alpha %.2f\n", t,
                  std::string(control::to_string(static_cast<State>(s.state))).c_str(), s.eta_px, s.alpha);
      std::fflush(stdout);
      last_print = t;
    }
    if (s.state == ildvs_msgs_msg_Status_Constants_STATE_FAULT) {
      outcome = "fault: " + std::string(msg::text(s.fault_reason));
      break;
    }
    if (s.state == ildvs_msgs_msg_Status_Constants_STATE_CONVERGED && !converged_at) converged_at = now;
    if (converged_at && now - *converged_at >= std::chrono::duration<double>(o.settle_s)) {
      outcome = "converged";
      break;
    }
    if (controld->poll_exit() || perception->poll_exit()) {
      outcome = (controld->poll_exit() ? "ildvs-controld" : "ildvs-perception") + std::string(" exited");
      break;
    }
    if (now >= deadline) break;
  }
  if (topic::stop_requested()) outcome = "interrupted";

  // Stop: the controller first (it decelerates and disables the robot), then perception. The summary is of
  // the run up to here; the shutdown's samples stay in the recording.
  op.pump(0ms);
  const std::size_t run_samples = op.history().size();
  bool killed_c = false, killed_p = false;
  const int code_c = controld->stop(10s, killed_c);
  const int code_p = perception->stop(5s, killed_p);
  op.pump(0ms);
  std::printf("ildvs demo: %s; ildvs-controld exit %d%s, ildvs-perception exit %d%s\n", outcome.c_str(),
              code_c, killed_c ? " (killed)" : "", code_p, killed_p ? " (killed)" : "");

  std::vector<demo::StatusPoint> points;
  for (std::size_t i = 0; i < run_samples; ++i)
    points.push_back(to_point(op.history()[i].status, start_stamp));
  const demo::RunSummary summary = demo::summarise_run(points, task.goal);
  std::printf("\n%s", demo::format_summary(summary).c_str());

  DemoPlotInputs plot;
  plot.title = "ildvs demo: " + o.task + " task, demonstration " + std::to_string(o.demo) + ", " + o.scheme;
  plot.e0_px = files.e0_px;
  plot.e1_px = files.e1_px;
  plot.converge_eta_px = files.converge_eta_px;
  write_demo_png(out + "/demo.png", points, task, plot);
  const bool frames = write_frames_png(out + "/frames.png", files.frames_dir);
  std::printf("\nwrote %s/demo.png%s, %s/status.jsonl, logs in %s\n", out.c_str(),
              frames ? (", " + out + "/frames.png").c_str() : "", out.c_str(), out.c_str());
  const bool clean = outcome == "converged" && summary.faults == 0 && code_c == 0 && code_p == 0;
  return clean ? 0 : 1;
}

}  // namespace

int demo_main(int argc, char** argv) {
  Options o;
  topic::DdsOptions dds_options;
  cli::ArgParser args(
      "ildvs demo",
      "The whole closed loop on a real demonstration task: simulated camera -> ildvs-perception -> "
      "DDS -> ildvs-controld (IL-DVS, NODE) -> robot -> camera pose. Writes out/demo/.");
  args.choice("--task", o.task, {"mouse", "cup"},
              "demonstration task (data/demos/<task>_train.csv, config/sim/<task>.yaml); cup is refused: its "
              "demonstrations end with the cup cut by the image border")
      .option("--demo", o.demo, "which demonstration to reproduce: start pose and desired box (0-based)")
      .option("--start-step", o.start_step,
              "start the robot at this sample of the demonstration instead of its first (a shorter run)")
      .choice("--scheme", o.scheme, {"ildvs", "dvs", "iil"}, "control scheme")
      .choice("--sigma-split", o.sigma_split, {"full", "paper"},
              "full: the 6-D NODE twist is projected; paper: only its linear part, the angular part goes "
              "straight to the robot")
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
  topic::add_dds_options(args, dds_options);
  if (auto code = args.parse(argc, argv)) return *code;
  if (o.demo < 0 || !(o.timeout_s > 0.0) || o.settle_s < 0.0) {
    std::fprintf(stderr, "ildvs demo: --demo must be >= 0, --timeout > 0, --settle >= 0\n");
    return 2;
  }
  topic::install_stop_handlers();
  return run(o, dds_options);
}

}  // namespace ildvs::tools
