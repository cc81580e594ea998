#include "demo/run_summary.hpp"

#include <cstdio>
#include <stdexcept>

#include "core/so3.hpp"

namespace ildvs::demo {

RunSummary summarise_run(const std::vector<StatusPoint>& points, const Pose& goal) {
  RunSummary s;
  const StatusPoint* last = nullptr;
  const StatusPoint* previous = nullptr;
  for (const auto& p : points) {
    if (previous && p.state != previous->state) {
      s.events.push_back({p.t_s, p.state, p.state_reason});
      if (p.state == control::State::hold) ++s.holds;
      if (p.state == control::State::fault) ++s.faults;
      if (p.state == control::State::converged && p.t_s >= 0.0 && !s.converge_time_s)
        s.converge_time_s = p.t_s;
    }
    previous = &p;
    if (p.t_s >= 0.0) last = &p;
  }
  if (!last) throw std::invalid_argument("summarise_run: no status sample after the start");
  s.converged = last->state == control::State::converged;
  s.duration_s = last->t_s;
  s.final_eta_px = last->eta_px;
  s.final_position_error_m = (last->measured.position - goal.position).norm();
  s.final_angle_deg = angle_between_deg(last->measured.orientation, goal.orientation);
  s.final_epsilon_rad = orientation_error(last->measured.orientation, goal.orientation);
  return s;
}

std::string format_summary(const RunSummary& s) {
  std::string out;
  char line[256];
  const auto row = [&](const char* name, const char* value) {
    std::snprintf(line, sizeof line, "  %-37s %s\n", name, value);
    out += line;
  };
  char v[96];
  row("converged", s.converged ? "yes" : "no");
  if (s.converge_time_s) {
    std::snprintf(v, sizeof v, "%.2f s", *s.converge_time_s);
  } else {
    std::snprintf(v, sizeof v, "-");
  }
  row("time to converge", v);
  std::snprintf(v, sizeof v, "%.2f px", s.final_eta_px);
  row("final eta", v);
  std::snprintf(v, sizeof v, "%.1f mm", s.final_position_error_m * 1e3);
  row("final position error to demo goal", v);
  std::snprintf(v, sizeof v, "%.1f deg (epsilon %.3f rad)", s.final_angle_deg, s.final_epsilon_rad);
  row("final orientation error to demo goal", v);
  std::snprintf(v, sizeof v, "%d hold, %d fault", s.holds, s.faults);
  row("hold / fault events", v);
  std::snprintf(v, sizeof v, "%.2f s", s.duration_s);
  row("servoing time recorded", v);
  // The first and last events in full; a run that flapped between hold and servoing (a stalled perception on
  // a loaded machine) would otherwise print hundreds of lines.
  constexpr std::size_t kShown = 12;
  for (std::size_t i = 0; i < s.events.size(); ++i) {
    if (s.events.size() > kShown && i == kShown - 2) {
      std::snprintf(line, sizeof line, "  ... %zu more events (status.jsonl has them all)\n",
                    s.events.size() - kShown);
      out += line;
      i = s.events.size() - 2;
    }
    const auto& e = s.events[i];
    std::snprintf(line, sizeof line, "  t = %7.2f s  -> %-9s %s\n", e.t_s,
                  std::string(control::to_string(e.state)).c_str(), e.reason.c_str());
    out += line;
  }
  return out;
}

}  // namespace ildvs::demo
