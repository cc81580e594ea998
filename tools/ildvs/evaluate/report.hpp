// What `ildvs evaluate` writes into its output folder: runs.csv (one row per run), table.md (the paper's
// Table 1 layout and the η / δ / ε means with 95 % confidence intervals, trained against novel positions),
// bars.png (the paper's bar charts), eta.png (η over time at the trained and two novel positions), paths.png
// (top and side views of every run against the demonstrations). Each file is written whole (temporary file,
// then rename), so a reader never sees half of one.
#pragma once

#include <string>
#include <vector>

#include "run_types.hpp"

namespace ildvs::tools::evaluate {

struct ReportContext {
  std::string task;
  std::string mode;  // inprocess | hil
  std::uint64_t seed = 0;
  int trials = 0;
  double horizon_s = 0.0;
  double lambda = 0.5;  // for the η panels' reference slope
  std::string sigma_split;
  std::string command;  // how the evaluation was invoked
};

struct SchemeSummary {
  std::string scheme;
  // Drop success, %: trained, novel, overall (NaN without runs there).
  double success_trained = 0.0, success_novel = 0.0, success_overall = 0.0;
  int runs_trained = 0, runs_novel = 0;
};

std::vector<SchemeSummary> summarise(const std::vector<RunResult>& results);

void write_runs_csv(const std::string& path, const std::vector<RunResult>& results, const std::string& mode);
// One run's trace (every 10 ms: time, measured pose, both η, state, α, σ weight) as <run_dir>/trace.csv.
void write_trace_csv(const RunResult& result);
void write_table_md(const std::string& path, const std::vector<RunResult>& results, const TaskSetup& setup,
                    const ReportContext& context);
void write_plots(const std::string& out_dir, const std::vector<RunResult>& results, const TaskSetup& setup,
                 const ReportContext& context);

// The terminal summary: Table 1's rows (cup) and the mean errors.
std::string format_summary(const std::vector<RunResult>& results, const TaskSetup& setup);

}  // namespace ildvs::tools::evaluate
