// `ildvs evaluate`: the paper's comparison (Table 1 and its figures) for any object layout: DVS, IIL and
// IL-DVS, the same seeded trials for each, in process (faster than real time, both cores) or over the real
// processes (hil). Writes runs.csv, table.md, bars.png, eta.png and paths.png into --out.
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <opencv2/core.hpp>
#include <sstream>
#include <thread>

#include "cli/args.hpp"
#include "cli/progress.hpp"
#include "common/dds_options.hpp"
#include "config/yaml_config.hpp"
#include "control/feature_screen.hpp"
#include "hil_run.hpp"
#include "host_timing.hpp"
#include "inprocess_run.hpp"
#include "plan.hpp"
#include "report.hpp"
#include "runs/model_cache.hpp"
#include "subcommands.hpp"
#include "topic/topic_common.hpp"

namespace ildvs::tools {
namespace {

namespace fs = std::filesystem;
using namespace evaluate;

std::vector<std::string> split_schemes(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string s;
  while (std::getline(in, s, ',')) {
    if (s != "dvs" && s != "iil" && s != "ildvs")
      throw std::invalid_argument("--schemes: unknown scheme '" + s + "' (dvs, iil, ildvs)");
    if (std::find(out.begin(), out.end(), s) != out.end())
      throw std::invalid_argument("--schemes: '" + s + "' is given twice");
    out.push_back(s);
  }
  if (out.empty()) throw std::invalid_argument("--schemes: no scheme given");
  return out;
}

// A hil run until it is not voided by the host (host_timing.hpp), at most 1 + retries times; each voided
// attempt's folder is kept beside the run's as <run_dir>-voided-<n>.
RunResult run_hil_repeating_host_stalls(RunSpec& s, const TaskSetup& setup, const PlanOptions& plan,
                                        const HilPrograms& programs, int retries) {
  std::vector<std::string> voided;
  for (int attempt = 0;; ++attempt) {
    RunResult r = run_hil(s, setup, plan, programs);
    if (!voided_by_host_timing(r) || attempt >= retries) {
      r.voided_attempts = std::move(voided);
      return r;
    }
    voided.push_back(r.failure);
    std::error_code ec;
    const std::string kept = s.run_dir + "-voided-" + std::to_string(attempt + 1);
    fs::remove_all(kept, ec);
    fs::rename(s.run_dir, kept, ec);
  }
}

std::vector<RunResult> run_all(std::vector<RunSpec>& runs, const TaskSetup& setup, const PlanOptions& plan,
                               const std::string& mode, int workers, const HilPrograms& programs,
                               int host_retries) {
  std::vector<RunResult> results(runs.size());
  cli::ProgressBar bar("evaluate " + plan.task + " (" + mode + ")", runs.size());
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex report;
  InProcessOptions ip;
  ip.perception_latency_s = plan.config.perception_latency_s;
  const auto work = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < runs.size();) {
      RunSpec& s = runs[i];
      if (mode == "inprocess") {
        write_run_files(s, setup, plan, "loopback");
        results[i] = run_in_process(s, setup, ip);
      } else {
        results[i] = run_hil_repeating_host_stalls(s, setup, plan, programs, host_retries);
      }
      if (!results[i].trace.empty()) write_trace_csv(results[i]);
      const std::lock_guard lock(report);
      const RunResult& r = results[i];
      char detail[160];
      std::snprintf(
          detail, sizeof detail, "%s %s t%d: %s", s.scheme.c_str(), s.position.label.c_str(), s.trial,
          !r.completed              ? ("failed: " + r.failure.substr(0, 60)).c_str()
          : std::isfinite(r.eta_px) ? ("eta " + std::to_string(std::lround(r.eta_px)) + " px").c_str()
                                    : "no features at the end");
      bar.update(++done, detail);
    }
  };
  if (mode == "inprocess" && workers > 1) {
    cv::setNumThreads(1);  // one OpenCV thread per worker: the workers are the parallelism
    std::vector<std::thread> pool;
    for (int w = 0; w < workers; ++w)
      pool.emplace_back(work);
    for (auto& t : pool)
      t.join();
  } else {
    work();
  }
  bar.finish();
  return results;
}

}  // namespace

int evaluate_main(int argc, char** argv) {
  std::string task = "cup", schemes = "dvs,iil,ildvs", positions, mode = "inprocess", out = "out/evaluate";
  std::string config_file = std::string(ILDVS_SOURCE_DIR) + "/config/evaluate.yaml", model;
  std::string sigma_split = "paper", depth = "table-plane", interaction;
  std::string source_dir = ILDVS_SOURCE_DIR;
  int trials = -1, workers = -1, host_retries = 2;
  std::uint64_t seed = 1;
  double horizon_s = -1.0;
  bool print_config = false;
  DdsOptions dds_options;
  cli::ArgParser args(
      "ildvs evaluate",
      "The paper's comparison of DVS, IIL and IL-DVS (Table 1, its bar charts and eta over time) "
      "on seeded trials at any object layout, in process or over the real processes.");
  args.choice("--task", task, {"mouse", "cup"}, "demonstration task (the drop success is scored for the cup)")
      .option("--schemes", schemes, "comma-separated schemes: dvs, iil, ildvs")
      .option(
          "--positions", positions,
          "object layouts, ';'-separated: trained, paper (the four novel positions 15 cm along x and y) or "
          "dx,dy[,dyaw_deg] in metres and degrees (default: the config's, trained;paper)")
      .option("--trials", trials, "trials per position (default: the config's, 3)")
      .option("--seed", seed, "base seed: the trials' start perturbations and detector faults")
      .option("--horizon-s", horizon_s,
              "seconds of servoing per run, no early stop (default: the config's, 17.5)")
      .choice("--mode", mode, {"inprocess", "hil"},
              "inprocess: the controller, perception and a simulated robot in this process, faster than real "
              "time; hil: ildvs-perception, ildvs-controld and ildvs-simrobot over DDS and UDP in real time")
      .option("--out", out, "output folder (runs.csv, table.md, bars.png, eta.png, paths.png, runs/)")
      .option("--config", config_file, "evaluation protocol and models (config/evaluate.yaml)")
      .option("--model", model, "NODE model (default models/<task>.node; trained when missing)")
      .choice("--sigma-split", sigma_split, {"paper", "full"},
              "how IL-DVS uses the NODE's twist (ildvs demo --help)")
      .choice(
          "--interaction", interaction, {"corner_points", "squared_box"},
          "the interaction model (default: config/controld.yaml's control.interaction; ildvs demo --help)")
      .choice("--depth", depth, {"object-size", "constant", "table-plane"},
              "the interaction matrix's depth (ildvs demo --help)")
      .option("--workers", workers, "in-process runs in parallel (default: the config's, 2)")
      .option("--host-retries", host_retries,
              "hil: repeat a run up to N times when it failed only on a host-timing fault (robot feedback "
              "timeout, deadline overruns: the machine stalled, not the scheme); reported in table.md")
      .option("--source-dir", source_dir, "the checkout (data/demos, config/)")
      .flag("--print-config", print_config, "print the effective evaluation config and exit")
      .epilog(
          "Exit codes: 0 every run completed, 1 a run failed (its row in runs.csv says why), 2 bad arguments "
          "or input.");
  add_dds_options(args, dds_options);
  if (auto code = args.parse(argc, argv)) return *code;

  PlanOptions plan;
  try {
    plan.config = load_evaluate_config(config_file);
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "ildvs evaluate: %s\n", e.what());
    return 2;
  }
  if (print_config) {
    std::printf("%s", effective_config_yaml(plan.config).c_str());
    return 0;
  }
  try {
    plan.schemes = split_schemes(schemes);
    plan.positions = eval::parse_positions(positions.empty() ? plan.config.positions : positions);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "ildvs evaluate: %s\n", e.what());
    return 2;
  }
  if (trials == 0 || trials < -1 || (horizon_s != -1.0 && !(horizon_s > 0.0)) || workers == 0 ||
      workers < -1 || host_retries < 0 || host_retries > 10) {
    std::fprintf(stderr,
                 "ildvs evaluate: --trials and --workers must be at least 1, --horizon-s positive, "
                 "--host-retries 0..10\n");
    return 2;
  }
  plan.task = task;
  plan.trials = trials > 0 ? trials : plan.config.trials;
  plan.horizon_s = horizon_s > 0.0 ? horizon_s : plan.config.horizon_s;
  plan.seed = seed;
  plan.sigma_split = sigma_split;
  plan.depth = depth;
  plan.interaction = interaction;
  plan.source_dir = source_dir;
  plan.out_dir = fs::absolute(out).lexically_normal().string();
  plan.model_file = fs::absolute(model.empty() ? "models/" + task + ".node" : model).string();
  plan.dds_settings = dds_options.settings_path;
  plan.domain = dds_options.domain;
  fs::create_directories(plan.out_dir);

  TaskSetup setup;
  std::vector<RunSpec> runs;
  try {
    setup = load_task(plan);
    runs = make_plan(setup, plan);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ildvs evaluate: %s\n", e.what());
    return 2;
  }
  const bool needs_model = std::find_if(plan.schemes.begin(), plan.schemes.end(),
                                        [](const auto& s) { return s != "dvs"; }) != plan.schemes.end();
  if (needs_model) {
    const std::string error = ensure_model(
        plan.model_file, plan.source_dir + "/data/demos/" + task + "_train.csv", plan.out_dir + "/train.log");
    if (!error.empty()) {
      std::fprintf(stderr, "ildvs evaluate: %s\n", error.c_str());
      return 1;
    }
  }
  const Box& goal = setup.goal_demo.desired_box_px;
  const auto& cam = setup.world.camera.intrinsics;
  const std::uint8_t borders = control::borders_touched(goal, cam.width, cam.height, 0.5);
  std::printf(
      "ildvs evaluate: goal: demonstration %d's final view (%s), squared box [%.1f, %.1f, %.1f, %.1f] "
      "px%s%s\n",
      plan.config.goal_demo, plan.config.goal_box.c_str(), goal.u_min, goal.v_min, goal.u_max, goal.v_max,
      borders ? ", at or beyond the image border: " : "",
      borders ? control::border_names(borders).c_str() : "");
  std::printf(
      "ildvs evaluate: task %s, %zu runs (%zu schemes x %zu positions x %d trials), %s, horizon %.1f s, "
      "seed %llu\n",
      task.c_str(), runs.size(), plan.schemes.size(), plan.positions.size(), plan.trials, mode.c_str(),
      plan.horizon_s, static_cast<unsigned long long>(seed));
  std::fflush(stdout);

  topic::install_stop_handlers();
  const HilPrograms programs{ILDVS_CONTROLD_PATH, ILDVS_PERCEPTION_PATH, ILDVS_SIMROBOT_PATH};
  const auto started = std::chrono::steady_clock::now();
  std::vector<RunResult> results;
  try {
    results =
        run_all(runs, setup, plan, mode, workers > 0 ? workers : plan.config.workers, programs, host_retries);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ildvs evaluate: %s\n", e.what());
    return 1;
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  std::ostringstream command;
  for (int i = 0; i < argc; ++i)
    command << (i ? " " : "ildvs ") << argv[i];
  ReportContext context{task, mode, seed, plan.trials, plan.horizon_s, 0.5, sigma_split, command.str()};
  write_runs_csv(plan.out_dir + "/runs.csv", results, mode);
  write_table_md(plan.out_dir + "/table.md", results, setup, context);
  write_plots(plan.out_dir, results, setup, context);
  int failed = 0;
  for (const auto& r : results) {
    for (const auto& why : r.voided_attempts)
      std::fprintf(stderr, "ildvs evaluate: run %s %s trial %d repeated: the host stalled (%s)\n",
                   r.spec.scheme.c_str(), r.spec.position.label.c_str(), r.spec.trial, why.c_str());
    if (!r.completed) {
      ++failed;
      std::fprintf(stderr, "ildvs evaluate: run %s %s trial %d did not complete: %s\n", r.spec.scheme.c_str(),
                   r.spec.position.label.c_str(), r.spec.trial, r.failure.c_str());
    }
  }
  std::printf("\n%s\nwrote %s/{runs.csv, table.md, bars.png, eta.png, paths.png} in %s\n",
              format_summary(results, setup).c_str(), plan.out_dir.c_str(),
              cli::format_duration(wall_s).c_str());
  return failed == 0 ? 0 : 1;
}

}  // namespace ildvs::tools
