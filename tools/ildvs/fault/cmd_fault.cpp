// `ildvs fault`: the fault-injection suite over the real processes. `list` prints the faults; `run` injects
// them one at a time, each into a fresh rig (ildvs-controld, ildvs-perception or the scripted features
// writer, ildvs-simrobot on UDP where the bus is the subject), and writes faults.md and faults.csv.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#include "cli/args.hpp"
#include "cli/progress.hpp"
#include "common/dds_options.hpp"
#include "config/config_location.hpp"
#include "fault_catalog.hpp"
#include "fault_report.hpp"
#include "fileio/atomic_file.hpp"
#include "subcommands.hpp"
#include "topic/topic_common.hpp"
#include "verb_table.hpp"

namespace ildvs::tools {
namespace {

namespace fs = std::filesystem;

// Nothing failed, but a fault could not be injected here: not a pass (ctest's SKIP_RETURN_CODE).
constexpr int kSkippedExit = 77;

int list_main(int argc, char** argv) {
  bool quick = false, names = false;
  cli::ArgParser args("ildvs fault list", "The faults `ildvs fault run` injects and what each must cause.");
  args.flag("--quick", quick, "only those of `run --quick`")
      .flag("--names", names,
            "only the names, one a line (for scripts: the suite's ctest list is checked on it)");
  if (auto code = args.parse(argc, argv)) return *code;
  for (const auto& f : fault::all_faults()) {
    if (quick && !f.quick) continue;
    if (names) {
      std::printf("%s\n", std::string(f.name).c_str());
      continue;
    }
    char bound[48] = "";
    if (!std::isnan(f.bound_ms)) std::snprintf(bound, sizeof bound, " (within %.0f ms)", f.bound_ms);
    std::printf("%-24s %-10s %s%s\n%-24s %-10s -> %s%s\n", std::string(f.name).c_str(),
                std::string(f.group).c_str(), std::string(f.injects).c_str(),
                f.quick ? "" : "  (not in --quick)", "", "", std::string(f.expected).c_str(), bound);
  }
  return 0;
}

int run_main(int argc, char** argv) {
  bool quick = false;
  std::string only, out;
  std::string source_dir = ILDVS_SOURCE_DIR;
  DdsOptions dds_options;
  cli::ArgParser args("ildvs fault run",
                      "Inject each fault into its own set of real processes, measure the reaction, write "
                      "faults.md and faults.csv.");
  args.flag("--quick", quick, "the faults CI runs (ildvs fault list --quick)")
      .option("--only", only, "comma-separated fault names (ildvs fault list)")
      .option("--out", out, "output folder (required): the report and every fault's configs and logs")
      .option("--source-dir", source_dir, "the checkout (config/, data/demos)");
  add_dds_options(args, dds_options);
  args.epilog(
      "Exit codes: 0 every fault met its expectation, 1 one did not (or its rig failed), 77 none failed but\n"
      "some could not be injected on this host (skipped, the reason said: ctest's SKIP_RETURN_CODE), 2 bad\n"
      "arguments.");
  if (auto code = args.parse(argc, argv)) return *code;
  if (out.empty()) {
    std::fprintf(stderr, "ildvs fault run: --out DIR is required\n");
    return 2;
  }
  std::set<std::string> wanted;
  for (std::stringstream s(only); std::getline(s, only, ',');)
    if (!only.empty()) wanted.insert(only);
  const bool by_name = !wanted.empty();
  std::vector<const fault::Fault*> chosen;
  for (const auto& f : fault::all_faults()) {
    if (by_name ? wanted.erase(std::string(f.name)) > 0 : !quick || f.quick) chosen.push_back(&f);
  }
  if (!wanted.empty()) {
    std::fprintf(stderr, "ildvs fault run: --only: unknown fault '%s' (ildvs fault list)\n",
                 wanted.begin()->c_str());
    return 2;
  }

  fault::FaultEnv env;
  try {
    env = fault::make_fault_env(source_dir, dds_options.settings_path, dds_options.domain);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ildvs fault run: %s\n", e.what());
    return 2;
  }
  env.controld = ILDVS_CONTROLD_PATH;
  env.perception = ILDVS_PERCEPTION_PATH;
  env.simrobot = ILDVS_SIMROBOT_PATH;
  env.ildvs = config::self_executable("ildvs");
  fs::create_directories(out);
  const std::string out_dir = fs::absolute(out).lexically_normal().string();
  topic::install_stop_handlers();

  std::vector<fault::FaultRun> runs;
  cli::ProgressBar progress("faults", chosen.size());
  for (const fault::Fault* f : chosen) {
    if (topic::stop_requested()) break;
    const std::string dir = out_dir + "/" + std::string(f->name);
    fs::remove_all(dir);
    const auto t0 = std::chrono::steady_clock::now();
    fault::FaultRun run{f, f->run(env, dir), 0.0};
    fault::judge_reaction_time(*f, run.result);
    run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const fault::FaultResult& r = run.result;
    const std::string v = fault::verdict(r);
    if (!progress.interactive() || v != "pass") {
      std::printf("%-24s %-7s  %s%s\n", std::string(f->name).c_str(), v.c_str(),
                  !r.error.empty()     ? r.error.c_str()
                  : !r.skipped.empty() ? r.skipped.c_str()
                                       : r.measured.c_str(),
                  r.motion_judged && !r.motion.within ? ("; motion: " + r.motion.exceeded).c_str() : "");
      std::fflush(stdout);
    }
    runs.push_back(std::move(run));
    progress.update(runs.size(), f->name);
  }
  progress.finish();

  std::ostringstream header;
  header << "`ildvs fault run" << (quick ? " --quick" : "") << "`, " << runs.size()
         << " faults, the mouse task's "
         << "configuration (DVS), every process real; each fault's configs and logs are in its folder.";
  try {
    fileio::write_file_atomically(out_dir + "/faults.md", fault::report_markdown(runs, header.str()));
    fileio::write_file_atomically(out_dir + "/faults.csv", fault::report_csv(runs));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ildvs fault run: %s\n", e.what());
    return 1;
  }
  int passed = 0, skipped = 0;
  for (const auto& r : runs) {
    passed += fault::verdict(r.result) == std::string_view("pass");
    skipped += fault::verdict(r.result) == std::string_view("skipped");
  }
  std::printf("ildvs fault run: %d of %zu faults met their expectation, %d skipped; %s/faults.md\n", passed,
              runs.size(), skipped, out_dir.c_str());
  if (topic::stop_requested()) return 1;
  if (passed + skipped != static_cast<int>(runs.size())) return 1;
  return skipped > 0 ? kSkippedExit : 0;
}

constexpr Verb kVerbs[] = {
    {"list", "the faults and what each must cause", list_main},
    {"run", "inject them, measure the reactions, write faults.md and faults.csv", run_main},
};

}  // namespace

int fault_main(int argc, char** argv) {
  return run_verb("fault",
                  "usage: ildvs fault <verb> [options]   (ildvs fault <verb> --help for its options)\n\n"
                  "Fault injection over the real processes (docs/faults.md).\n",
                  kVerbs, argc, argv);
}

}  // namespace ildvs::tools
