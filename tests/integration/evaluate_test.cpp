// `ildvs evaluate`'s claims, checked on the rendered sim: the large-projection phase decays at the rate the
// law promises, the paper's ordering of the three schemes holds on the cup task (reduced: fewer trials and
// positions), and the real processes (hil) reach the same verdict as the in-process loop on the same trials.
// One process runs every case: the NODE models (the default recipe) are trained once, at the start.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <numeric>
#include <stdexcept>

#include "eval/metrics.hpp"
#include "evaluate/hil_run.hpp"
#include "evaluate/inprocess_run.hpp"
#include "evaluate/plan.hpp"
#include "evaluate/report.hpp"
#include "node/model.hpp"
#include "node_train/demo_csv.hpp"
#include "node_train/trainer.hpp"
#include "runs/model_cache.hpp"
#include "support/test_domain.hpp"

namespace ildvs::tools::evaluate {
namespace {

namespace fs = std::filesystem;

const fs::path kWork = fs::path(ILDVS_TEST_WORK_DIR);

// The default training recipe on a task's demonstrations, once per run of this binary.
std::string model_for(const std::string& task) {
  fs::create_directories(kWork);
  const std::string path = (kWork / (task + ".node")).string();
  try {
    if (fs::exists(path)) {
      (void)node::load_model(path);
      return path;
    }
  } catch (const node::ModelFormatError&) {
    // a model of an older format from an earlier build: train again
  }
  const node_train::DemoSet demos =
      node_train::load_demo_csv(std::string(ILDVS_SOURCE_DIR) + "/data/demos/" + task + "_train.csv");
  const node_train::TrainResult r =
      node_train::train(node_train::preprocess(demos, {}), node_train::TrainOptions{});
  node::save_model(r.model, path);
  return path;
}

PlanOptions options(const std::string& task, const std::string& positions, int trials,
                    const std::string& out) {
  PlanOptions o;
  o.task = task;
  o.config = load_evaluate_config(std::string(ILDVS_SOURCE_DIR) + "/config/evaluate.yaml");
  o.positions = eval::parse_positions(positions);
  o.trials = trials;
  o.horizon_s = o.config.horizon_s;
  o.source_dir = ILDVS_SOURCE_DIR;
  o.out_dir = (kWork / out).string();
  o.model_file = model_for(task);
  o.dds_settings = std::string(ILDVS_SOURCE_DIR) + "/config/dds.yaml";
  o.domain = test::test_domain_id();
  return o;
}

std::vector<RunResult> run_in_process_all(std::vector<RunSpec>& runs, const TaskSetup& setup,
                                          const PlanOptions& o) {
  std::vector<RunResult> out;
  for (auto& s : runs) {
    write_run_files(s, setup, o, "loopback");
    out.push_back(run_in_process(s, setup, {o.config.perception_latency_s, 30.0}));
  }
  return out;
}

// The η decay rate (1/s) of a trace while the large projection alone acts (α = 1), from a log-linear fit.
double large_projection_rate(const RunResult& r) {
  std::vector<double> t, l;
  for (const auto& s : r.trace) {
    if (s.alpha < 1.0 || !(s.eta_px > 0.0)) continue;
    if (!t.empty() && s.t_s - t.back() > 0.05) break;  // the first stretch of α = 1 only
    t.push_back(s.t_s);
    l.push_back(std::log(s.eta_px));
  }
  const double n = static_cast<double>(t.size());
  const double mt = std::accumulate(t.begin(), t.end(), 0.0) / n,
               ml = std::accumulate(l.begin(), l.end(), 0.0) / n;
  double stl = 0, stt = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    stl += (t[i] - mt) * (l[i] - ml);
    stt += (t[i] - mt) * (t[i] - mt);
  }
  return t.size() < 50 ? 0.0 : -stl / stt;
}

TEST(Evaluate, TheRenderedLargeProjectionPhaseDecaysAtLambda) {
  PlanOptions o = options("mouse", "trained", 1, "decay");
  o.schemes = {"dvs", "ildvs"};
  const TaskSetup setup = load_task(o);
  auto runs = make_plan(setup, o);
  const auto results = run_in_process_all(runs, setup, o);
  for (const auto& r : results) {
    ASSERT_TRUE(r.completed) << r.failure;
    const double rate = large_projection_rate(r);
    // λ = 0.5 (config/controld.yaml): within 30 %, with the NODE's σ projected (ildvs) as without (dvs).
    EXPECT_NEAR(rate, 0.5, 0.15) << r.spec.scheme;
    std::printf("%s: large-projection decay rate %.3f /s (lambda 0.5)\n", r.spec.scheme.c_str(), rate);
  }
}

const SchemeSummary& summary_of(const std::vector<SchemeSummary>& all, const std::string& scheme) {
  for (const auto& s : all)
    if (s.scheme == scheme) return s;
  throw std::runtime_error("no summary for " + scheme);
}

double mean_of(const std::vector<RunResult>& results, const std::string& scheme, bool trained,
               double RunResult::*field) {
  double sum = 0.0;
  int n = 0;
  for (const auto& r : results) {
    if (r.spec.scheme != scheme || r.spec.position.trained() != trained) continue;
    const double v = r.*field;
    if (!std::isfinite(v)) continue;
    sum += v;
    ++n;
  }
  return n == 0 ? std::nan("") : sum / n;
}

// The paper's claim with the margins, reduced to two trials at the trained and the four novel cup
// positions (30 runs): DVS reaches the image goal at the wrong pose and drops nothing into the cup, IIL
// imitates at the trained position and misses the moved cups, IL-DVS does both. The full protocol (3 trials)
// measures IL-DVS at 100 % novel with seeds 1 and 3 and at six other layouts with seed 7 (docs/paper.md); one
// failed novel trial of eight would still pass.
TEST(Evaluate, ThePapersOrderingHoldsOnTheCup) {
  PlanOptions o = options("cup", "trained;paper", 2, "ordering");
  const TaskSetup setup = load_task(o);
  auto runs = make_plan(setup, o);
  ASSERT_EQ(runs.size(), 30u);
  const auto results = run_in_process_all(runs, setup, o);
  for (const auto& r : results)
    ASSERT_TRUE(r.completed) << r.spec.scheme << " " << r.failure;
  std::printf("%s", format_summary(results, setup).c_str());
  const auto all = summarise(results);
  const SchemeSummary &dvs = summary_of(all, "dvs"), &iil = summary_of(all, "iil"),
                      &ildvs = summary_of(all, "ildvs");
  EXPECT_EQ(ildvs.success_trained, 100.0);
  EXPECT_GE(ildvs.success_novel, 80.0);
  EXPECT_LE(mean_of(results, "ildvs", false, &RunResult::eta_px), 5.0);
  EXPECT_EQ(iil.success_trained, 100.0);
  EXPECT_LE(iil.success_novel, 40.0);
  EXPECT_LE(dvs.success_overall, 10.0);
  // DVS: the right image (η small) at the wrong pose; IL-DVS: the right image and the demonstrated pose.
  EXPECT_LT(mean_of(results, "dvs", true, &RunResult::eta_px), 5.0);
  EXPECT_GT(mean_of(results, "dvs", true, &RunResult::delta_cm), 10.0);
  EXPECT_LT(mean_of(results, "ildvs", true, &RunResult::delta_cm), 2.0);
  EXPECT_LT(mean_of(results, "ildvs", true, &RunResult::eta_px), 5.0);
  EXPECT_GT(mean_of(results, "dvs", false, &RunResult::epsilon_deg),
            3.0 * mean_of(results, "ildvs", false, &RunResult::epsilon_deg));
}

// The same IL-DVS trial at a novel position over the real processes (ildvs-perception, ildvs-controld at 1
// kHz, ildvs-simrobot on UDP, in real time) and in process: the same verdict, the final poses close.
TEST(Evaluate, TheRealProcessesReachTheInProcessVerdict) {
  PlanOptions o = options("cup", "-0.15,0", 1, "hil");
  o.schemes = {"ildvs"};
  const TaskSetup setup = load_task(o);
  auto runs = make_plan(setup, o);
  ASSERT_EQ(runs.size(), 1u);
  const RunResult in_process = run_in_process_all(runs, setup, o).at(0);
  ASSERT_TRUE(in_process.completed) << in_process.failure;
  PlanOptions h = o;
  h.out_dir = (kWork / "hil_real").string();
  auto hil_runs = make_plan(setup, h);
  const RunResult hil =
      run_hil(hil_runs.at(0), setup, h, HilPrograms{ILDVS_CONTROLD, ILDVS_PERCEPTION, ILDVS_SIMROBOT});
  ASSERT_TRUE(hil.completed) << hil.failure;
  std::printf(
      "in process: drop %.0f %% at %.1f cm, eps %.1f deg; hil: drop %.0f %% at %.1f cm, eps %.1f deg\n",
      in_process.drop.score_pct, 100 * in_process.drop.distance_m, in_process.epsilon_deg, hil.drop.score_pct,
      100 * hil.drop.distance_m, hil.epsilon_deg);
  EXPECT_EQ(in_process.drop.score_pct, 100.0);
  EXPECT_EQ(hil.drop.score_pct, 100.0);
  EXPECT_LT((in_process.final_pose.position - hil.final_pose.position).norm(), 0.02);
  EXPECT_LT(std::abs(in_process.epsilon_deg - hil.epsilon_deg), 5.0);
}

}  // namespace
}  // namespace ildvs::tools::evaluate
