#include "report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "control/state.hpp"
#include "eval/metrics.hpp"
#include "fileio/atomic_file.hpp"
#include "fileio/csv_text.hpp"
#include "plot/plot.hpp"

namespace ildvs::tools::evaluate {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
const std::vector<std::string> kSchemeOrder{"dvs", "iil", "ildvs"};

std::string scheme_name(const std::string& s) {
  return s == "dvs" ? "DVS" : s == "iil" ? "IIL" : s == "ildvs" ? "IL-DVS" : s;
}

plot::Color scheme_colour(const std::string& s) {
  return s == "dvs"   ? plot::Color{127, 127, 127}
         : s == "iil" ? plot::Color{255, 127, 14}
                      : plot::Color{31, 119, 180};
}

std::string number(double v, int decimals) {
  if (!std::isfinite(v)) return "";
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

std::vector<const RunResult*> select(const std::vector<RunResult>& rs, const std::string& scheme, int novel) {
  std::vector<const RunResult*> out;
  for (const auto& r : rs) {
    if (r.spec.scheme != scheme) continue;
    if (novel == 0 && !r.spec.position.trained()) continue;
    if (novel == 1 && r.spec.position.trained()) continue;
    out.push_back(&r);
  }
  return out;
}

template <typename F>
eval::MeanCi stat(const std::vector<const RunResult*>& rs, F f) {
  std::vector<double> v;
  for (const auto* r : rs)
    v.push_back(r->completed ? f(*r) : kNan);
  return eval::mean_ci95(v);
}

std::string ci_text(const eval::MeanCi& m, int decimals) {
  if (m.n == 0) return "–";
  if (m.n == 1) return number(m.mean, decimals);
  return number(m.mean, decimals) + " ± " + number(m.half_width, decimals);
}

std::vector<std::string> schemes_in(const std::vector<RunResult>& rs) {
  std::vector<std::string> out;
  for (const auto& s : kSchemeOrder)
    for (const auto& r : rs)
      if (r.spec.scheme == s) {
        out.push_back(s);
        break;
      }
  return out;
}

double success_mean(const std::vector<const RunResult*>& rs) {
  if (rs.empty()) return kNan;
  double sum = 0.0;
  for (const auto* r : rs)
    sum += r->completed ? r->drop.score_pct : 0.0;
  return sum / static_cast<double>(rs.size());
}

std::string pct(double v) {
  return std::isfinite(v) ? number(v, 1) + " %" : "–";
}

}  // namespace

std::vector<SchemeSummary> summarise(const std::vector<RunResult>& rs) {
  std::vector<SchemeSummary> out;
  for (const auto& s : schemes_in(rs)) {
    SchemeSummary m;
    m.scheme = s;
    const auto trained = select(rs, s, 0), novel = select(rs, s, 1), all = select(rs, s, -1);
    m.success_trained = success_mean(trained);
    m.success_novel = success_mean(novel);
    m.success_overall = success_mean(all);
    m.runs_trained = static_cast<int>(trained.size());
    m.runs_novel = static_cast<int>(novel.size());
    out.push_back(m);
  }
  return out;
}

void write_runs_csv(const std::string& path, const std::vector<RunResult>& rs, const std::string& mode) {
  std::ostringstream o;
  o << "task,scheme,position,dx_m,dy_m,dyaw_deg,trial,seed,eta_px,delta_cm,epsilon_deg,success_pct,converged,"
       "t_converge_s,mode,start_demo,completed,end_state,converged_at_s,gate_interventions,frames,"
       "frames_without_features,drop_outcome,drop_offset_cm,failure,voided_attempts\n";
  for (const auto& r : rs) {
    const RunSpec& s = r.spec;
    const bool cup = r.drop.release.norm() > 0.0;
    o << s.task << ',' << s.scheme << ',' << fileio::csv_text(s.position.label) << ','
      << number(s.position.dx_m, 3) << ',' << number(s.position.dy_m, 3) << ','
      << number(s.position.dyaw_deg, 1) << ',' << s.trial << ',' << s.seed << ',' << number(r.eta_px, 2)
      << ',' << number(r.delta_cm, 2) << ',' << number(r.epsilon_deg, 2) << ','
      << (cup ? number(r.drop.score_pct, 0) : "") << ',' << (r.t_converge_s >= 0.0 ? "true" : "false") << ','
      << (r.t_converge_s >= 0.0 ? number(r.t_converge_s, 2) : "") << ',' << mode << ',' << s.start_demo << ','
      << (r.completed ? "true" : "false") << ',' << r.end_state << ','
      << (r.converged_at_s >= 0.0 ? number(r.converged_at_s, 2) : "") << ',' << r.gate_interventions << ','
      << r.frames << ',' << r.frames_without_features << ','
      << (cup ? std::string(eval::to_string(r.drop.outcome)) : "") << ','
      << (cup ? number(100.0 * r.drop.distance_m, 2) : "") << ',' << fileio::csv_text(r.failure) << ','
      << r.voided_attempts.size() << '\n';
  }
  fileio::write_file_atomically(path, o.str());
}

void write_trace_csv(const RunResult& r) {
  std::ostringstream o;
  o << "t_s,x_m,y_m,z_m,qw,qx,qy,qz,eta_controller_px,feature_age_s,eta_seen_px,state,alpha,sigma_weight\n";
  for (const auto& t : r.trace) {
    const auto& p = t.measured.position;
    const auto& q = t.measured.orientation;
    o << number(t.t_s, 3) << ',' << number(p.x(), 5) << ',' << number(p.y(), 5) << ',' << number(p.z(), 5)
      << ',' << number(q.w(), 6) << ',' << number(q.x(), 6) << ',' << number(q.y(), 6) << ','
      << number(q.z(), 6) << ',' << number(t.eta_px, 3) << ',' << number(t.feature_age_s, 3) << ','
      << number(t.eta_seen_px, 3) << ',' << control::to_string(t.state) << ',' << number(t.alpha, 3) << ','
      << number(t.sigma_weight, 3) << '\n';
  }
  fileio::write_file_atomically(r.spec.run_dir + "/trace.csv", o.str());
}

void write_table_md(const std::string& path, const std::vector<RunResult>& rs, const TaskSetup& setup,
                    const ReportContext& c) {
  std::ostringstream o;
  o << "# ildvs evaluate: the " << c.task << " task, " << c.mode << "\n\n"
    << "Seed " << c.seed << ", " << c.trials << " trial(s) per position, horizon " << number(c.horizon_s, 1)
    << " s (no early stop), sigma split `" << c.sigma_split << "`, goal: demonstration "
    << setup.goal_demo.demo_index << "'s final box. Command: `" << c.command << "`\n\n";
  int failed = 0;
  for (const auto& r : rs)
    failed += r.completed ? 0 : 1;
  std::size_t voided = 0;
  for (const auto& r : rs)
    voided += r.voided_attempts.size();
  if (voided > 0)
    o << voided << " attempt(s) were repeated because the host stalled (a robot-feedback or deadline fault "
      << "and nothing else: the machine, not the scheme; runs.csv, column `voided_attempts`).\n\n";
  if (failed > 0)
    o << "**" << failed
      << " run(s) did not complete** (runs.csv, column `failure`); they count as 0 % and are "
      << "left out of the error means.\n\n";
  if (setup.scores_drops) {
    o << "## Drop success (the paper's Table 1)\n\n"
      << "| scheme | trained | novel | overall | paper: trained / novel / overall |\n|---|---|---|---|---|\n";
    const std::map<std::string, std::string> paper{
        {"dvs", "0 / 0 / 0 %"}, {"iil", "83.3 / 0 / 16.7 %"}, {"ildvs", "100 / 95.83 / 96.67 %"}};
    for (const auto& m : summarise(rs)) {
      o << "| " << scheme_name(m.scheme) << " | " << pct(m.success_trained) << " (" << m.runs_trained
        << ") | " << pct(m.success_novel) << " (" << m.runs_novel << ") | " << pct(m.success_overall) << " | "
        << (paper.count(m.scheme) ? paper.at(m.scheme) : "") << " |\n";
    }
    o << "\nScoring: 100 % when the dropped object's footprint lands inside the cup's opening, 50 % when it "
         "touches the rim with its centre over the opening, 0 % otherwise (docs/paper.md).\n\n";
  }
  o << "## Final errors, mean ± 95 % confidence interval\n\n"
    << "| scheme | positions | runs | η [px] | δ [cm] | ε [deg] | converged | t converge [s] | gate "
       "interventions | frames without features |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& s : schemes_in(rs)) {
    for (int novel = 0; novel <= 1; ++novel) {
      const auto sel = select(rs, s, novel);
      if (sel.empty()) continue;
      int converged = 0;
      for (const auto* r : sel)
        converged += r->t_converge_s >= 0.0 ? 1 : 0;
      o << "| " << scheme_name(s) << " | " << (novel ? "novel" : "trained") << " | " << sel.size() << " | "
        << ci_text(stat(sel, [](const RunResult& r) { return r.eta_px; }), 1) << " | "
        << (novel ? "–" : ci_text(stat(sel, [](const RunResult& r) { return r.delta_cm; }), 1)) << " | "
        << ci_text(stat(sel, [](const RunResult& r) { return r.epsilon_deg; }), 1) << " | " << converged
        << "/" << sel.size() << " | "
        << ci_text(
               stat(sel, [](const RunResult& r) { return r.t_converge_s >= 0.0 ? r.t_converge_s : kNan; }), 1)
        << " | " << ci_text(stat(sel, [](const RunResult& r) { return double(r.gate_interventions); }), 0)
        << " | "
        << ci_text(stat(sel, [](const RunResult& r) { return double(r.frames_without_features); }), 0)
        << " |\n";
    }
  }
  o << "\nη: the controller's image error at the end (its filtered features against the desired ones; empty "
       "when it has no fresh features: the object left the view). δ: distance to the demonstrated final pose "
       "(trained position only). ε: the camera's orientation relative to the object against the demonstrated "
       "one, full angle. Converged: η stays below the controller's threshold from some time on.\n\n"
    << "## Per position\n\n| scheme | position | runs | success | η [px] | δ [cm] | ε [deg] "
       "|\n|---|---|---|---|---|---|---|\n";
  std::map<std::size_t, std::string> labels;
  for (const auto& r : rs)
    labels[r.spec.position_index] = r.spec.position.label;
  for (const auto& s : schemes_in(rs)) {
    for (const auto& [index, label] : labels) {
      std::vector<const RunResult*> sel;
      for (const auto& r : rs)
        if (r.spec.scheme == s && r.spec.position_index == index) sel.push_back(&r);
      o << "| " << scheme_name(s) << " | " << label << " | " << sel.size() << " | "
        << (setup.scores_drops ? pct(success_mean(sel)) : "–") << " | "
        << ci_text(stat(sel, [](const RunResult& r) { return r.eta_px; }), 1) << " | "
        << ci_text(stat(sel, [](const RunResult& r) { return r.delta_cm; }), 1) << " | "
        << ci_text(stat(sel, [](const RunResult& r) { return r.epsilon_deg; }), 1) << " |\n";
    }
  }
  fileio::write_file_atomically(path, o.str());
}

std::string format_summary(const std::vector<RunResult>& rs, const TaskSetup& setup) {
  std::ostringstream o;
  o << "            ";
  if (setup.scores_drops) o << "success: trained   novel  overall   ";
  o << "eta [px]  delta [cm]  eps trained  eps novel [deg]\n";
  for (const auto& m : summarise(rs)) {
    char line[256];
    const auto trained = select(rs, m.scheme, 0), novel = select(rs, m.scheme, 1);
    const auto e = stat(select(rs, m.scheme, -1), [](const RunResult& r) { return r.eta_px; });
    const auto d = stat(trained, [](const RunResult& r) { return r.delta_cm; });
    const auto et = stat(trained, [](const RunResult& r) { return r.epsilon_deg; });
    const auto en = stat(novel, [](const RunResult& r) { return r.epsilon_deg; });
    const auto shown = [](const eval::MeanCi& v) { return v.n > 0 ? number(v.mean, 1) : std::string("-"); };
    if (setup.scores_drops) {
      std::snprintf(line, sizeof line, "  %-8s %14s %7s %8s   ", scheme_name(m.scheme).c_str(),
                    pct(m.success_trained).c_str(), pct(m.success_novel).c_str(),
                    pct(m.success_overall).c_str());
      o << line;
    } else {
      o << "  " << scheme_name(m.scheme)
        << std::string(10 - std::min<std::size_t>(10, scheme_name(m.scheme).size()), ' ');
    }
    std::snprintf(line, sizeof line, "%8s  %10s  %11s  %9s\n", shown(e).c_str(), shown(d).c_str(),
                  shown(et).c_str(), shown(en).c_str());
    o << line;
  }
  return o.str();
}

void write_plots(const std::string& out, const std::vector<RunResult>& rs, const TaskSetup& setup,
                 const ReportContext& c) {
  const auto schemes = schemes_in(rs);
  // bars.png: η, δ, ε per scheme, trained against novel, with 95 % intervals (and the drop success).
  {
    plot::Figure fig;
    fig.title = "ildvs evaluate, " + c.task + " task (" + c.mode + "): means with 95 % confidence intervals";
    fig.columns = setup.scores_drops ? 4 : 3;
    fig.panel_width = 420;
    fig.panel_height = 360;
    struct Metric {
      std::string title, unit;
      std::function<double(const RunResult&)> f;
      bool trained_only;
    };
    std::vector<Metric> metrics{
        {"final image error eta", "eta [px]", [](const RunResult& r) { return r.eta_px; }, false},
        {"position error delta (trained)", "delta [cm]", [](const RunResult& r) { return r.delta_cm; }, true},
        {"orientation error epsilon", "epsilon [deg]", [](const RunResult& r) { return r.epsilon_deg; },
         false}};
    if (setup.scores_drops)
      metrics.push_back(
          {"drop success", "success [%]", [](const RunResult& r) { return r.drop.score_pct; }, false});
    for (const auto& m : metrics) {
      plot::Panel p;
      p.title = m.title;
      p.y_label = m.unit;
      const double group = static_cast<double>(schemes.size()) + 1.0;
      for (int novel = 0; novel <= (m.trained_only ? 0 : 1); ++novel)
        p.x_ticks.push_back(
            {novel * group + (static_cast<double>(schemes.size()) - 1.0) / 2.0, novel ? "novel" : "trained"});
      for (std::size_t k = 0; k < schemes.size(); ++k) {
        plot::Series s;
        s.label = scheme_name(schemes[k]);
        s.color = scheme_colour(schemes[k]);
        s.bar_width = 0.8;
        for (int novel = 0; novel <= (m.trained_only ? 0 : 1); ++novel) {
          const auto st = stat(select(rs, schemes[k], novel), m.f);
          s.x.push_back(novel * group + static_cast<double>(k));
          s.y.push_back(st.n > 0 ? st.mean : kNan);
          s.y_error.push_back(st.n > 1 ? st.half_width : kNan);
        }
        p.series.push_back(s);
      }
      fig.panels.push_back(p);
    }
    plot::save_png(fig, out + "/bars.png");
  }
  // eta.png: η over time at the trained position and two novel ones, each run a thin line, with the law's
  // e^(−λt) slope from the first trial's start.
  {
    std::vector<std::size_t> positions;
    for (const auto& r : rs) {
      if (std::find(positions.begin(), positions.end(), r.spec.position_index) == positions.end())
        positions.push_back(r.spec.position_index);
    }
    if (positions.size() > 3) positions.resize(3);
    plot::Figure fig;
    fig.title = "ildvs evaluate, " + c.task + " task: eta over time (dashed: the law's e^(-lambda t))";
    fig.columns = static_cast<int>(positions.size());
    fig.panel_width = 520;
    fig.panel_height = 400;
    for (const std::size_t pos : positions) {
      plot::Panel p;
      p.x_label = "time [s]";
      p.y_label = "eta [px]";
      p.log_y = true;
      p.y_lines = {2.0};
      double eta0 = kNan;
      std::set<std::string> labelled;
      for (const auto& r : rs) {
        if (r.spec.position_index != pos) continue;
        p.title = r.spec.position.label;
        plot::Series s;
        if (labelled.insert(r.spec.scheme).second) s.label = scheme_name(r.spec.scheme);
        s.color = scheme_colour(r.spec.scheme);
        s.thickness = 1;
        for (const auto& t : r.trace) {
          s.x.push_back(t.t_s);
          s.y.push_back(t.features_valid && t.feature_age_s >= 0.0 && t.feature_age_s <= r.feature_timeout_s
                            ? t.eta_px
                            : kNan);
        }
        if (!std::isfinite(eta0) && !r.trace.empty()) eta0 = r.trace.front().eta_px;
        p.series.push_back(s);
      }
      if (std::isfinite(eta0)) {
        plot::Series law;
        law.label = "e^(-lambda t)";
        law.color = plot::Color{40, 40, 40};
        law.dashed = true;
        law.thickness = 1;
        for (double t = 0.0; t <= c.horizon_s; t += 0.25) {
          law.x.push_back(t);
          law.y.push_back(eta0 * std::exp(-c.lambda * t));
        }
        p.series.push_back(law);
      }
      fig.panels.push_back(p);
    }
    plot::save_png(fig, out + "/eta.png");
  }
  // paths.png: top (x-y) and side (x-z) views of every run and the demonstrations.
  {
    plot::Figure fig;
    fig.title = "ildvs evaluate, " + c.task + " task: end-effector paths (grey dashed: demonstrations)";
    fig.columns = 2;
    fig.panel_width = 620;
    fig.panel_height = 520;
    plot::Panel top{"top view", "x [m]", "y [m]", {}, false, true, {}, {}};
    plot::Panel side{"side view", "x [m]", "z [m]", {}, false, true, {}, {}};
    for (std::size_t d = 0; d < setup.goal_demo.paths.size(); ++d) {
      plot::Series a{d == 0 ? "demonstrations" : "", {}, {}, plot::Color{150, 150, 150}, true, 1};
      plot::Series b = a;
      for (const auto& q : setup.goal_demo.paths[d]) {
        a.x.push_back(q.position.x());
        a.y.push_back(q.position.y());
        b.x.push_back(q.position.x());
        b.y.push_back(q.position.z());
      }
      top.series.push_back(a);
      side.series.push_back(b);
    }
    std::set<std::string> labelled;
    for (const auto& r : rs) {
      plot::Series a;
      if (labelled.insert(r.spec.scheme).second) a.label = scheme_name(r.spec.scheme);
      a.color = scheme_colour(r.spec.scheme);
      a.thickness = 1;
      plot::Series b = a;
      for (const auto& t : r.trace) {
        a.x.push_back(t.measured.position.x());
        a.y.push_back(t.measured.position.y());
        b.x.push_back(t.measured.position.x());
        b.y.push_back(t.measured.position.z());
      }
      top.series.push_back(a);
      side.series.push_back(b);
    }
    // The object at each position (its footprint centre).
    plot::Series objects{"object", {}, {}, plot::Color{214, 39, 40}, false, 2};
    for (const auto& r : rs) {
      objects.x.push_back(r.spec.base_T_object.position.x());
      objects.y.push_back(r.spec.base_T_object.position.y());
      objects.x.push_back(kNan);
      objects.y.push_back(kNan);
    }
    top.series.push_back(objects);
    fig.panels = {top, side};
    plot::save_png(fig, out + "/paths.png");
  }
}

}  // namespace ildvs::tools::evaluate
