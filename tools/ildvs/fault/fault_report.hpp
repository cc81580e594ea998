// The fault suite's report: faults.md (fault -> injected -> expected -> measured, reaction time, motion
// against the gate's limits, pass) and faults.csv (the same, one row per fault), each written whole.
#pragma once

#include <string>
#include <vector>

#include "fault_catalog.hpp"

namespace ildvs::tools::fault {

struct FaultRun {
  const Fault* fault = nullptr;
  FaultResult result;
  double wall_s = 0.0;  // the whole fault, rig set-up included
};

// pass | FAIL | ERROR (the rig could not be set up) | skipped (the fault cannot be injected on this host).
const char* verdict(const FaultResult& result);

std::string report_markdown(const std::vector<FaultRun>& runs, const std::string& header);
std::string report_csv(const std::vector<FaultRun>& runs);

}  // namespace ildvs::tools::fault
