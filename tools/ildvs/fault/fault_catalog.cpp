#include "fault_catalog.hpp"

#include <cstdio>
#include <vector>

#include "fault_groups.hpp"

namespace ildvs::tools::fault {

std::span<const Fault> all_faults() {
  static const std::vector<Fault> faults = [] {
    std::vector<Fault> all;
    for (const auto group :
         {features_faults(), process_faults(), command_faults(), stop_faults(), bus_faults(), file_faults()})
      all.insert(all.end(), group.begin(), group.end());
    return all;
  }();
  return faults;
}

void judge_reaction_time(const Fault& fault, FaultResult& r) {
  if (std::isnan(fault.bound_ms) || !r.error.empty() || !r.skipped.empty()) return;
  char text[128];
  if (std::isnan(r.reaction_ms)) {
    std::snprintf(text, sizeof text, "; no reaction timed (bound %.0f ms)", fault.bound_ms);
    r.pass = false;
  } else if (r.reaction_ms > fault.bound_ms) {
    std::snprintf(text, sizeof text, "; reaction %.1f ms > its bound %.0f ms", r.reaction_ms, fault.bound_ms);
    r.pass = false;
  } else {
    return;
  }
  r.measured += text;
}

}  // namespace ildvs::tools::fault
