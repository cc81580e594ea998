// The faults `ildvs fault` injects, one at a time, each into its own rig of real processes (fault_rig.hpp),
// and what each must cause. A fault's run returns what was measured: the reaction (state and reason) and its
// time from the injection, the commanded motion against the gate's limits, whether the controller was alive
// after, and the recovery where one is safe. docs/faults.md explains every expectation.
#pragma once

#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <string_view>

#include "fault_rig.hpp"
#include "motion_check.hpp"

namespace ildvs::tools::fault {

struct FaultResult {
  bool pass = false;
  std::string measured;               // what happened, in words
  double reaction_ms = std::nan("");  // from the injection to the reaction; NaN: none to time
  bool motion_judged = false;         // the fault ran while the robot moved
  MotionVerdict motion;
  bool alive_after = true;  // the controller still ran (or exited as expected)
  std::string recovery;     // what a reset (or nothing) gave back; empty: not tried
  std::string error;        // the rig could not be set up: not a verdict on the fault
  std::string skipped;      // why the fault could not be injected here (a privilege, a kernel feature)
};

// A fault whose reaction is not timed (a start-up refusal, a file check, "nothing happens").
inline constexpr double kUntimed = std::numeric_limits<double>::quiet_NaN();

struct Fault {
  std::string_view name;
  std::string_view group;     // features | perception | commands | robot | controller | files
  std::string_view injects;   // what is done
  std::string_view expected;  // what must follow
  bool quick;                 // part of `--quick` (CI)
  FaultResult (*run)(const FaultEnv& env, const std::string& dir);
  // The reaction must come within this long of the injection (FaultResult::reaction_ms), or the fault
  // fails: a watchdog that fires eventually is not one an integrator can sign off. kUntimed: none to time.
  double bound_ms = kUntimed;
};

std::span<const Fault> all_faults();

// The verdict's time bound: a timed fault without a measured reaction, or with one past its bound, fails,
// and `measured` says so. Called once per run, after the fault's own checks.
void judge_reaction_time(const Fault& fault, FaultResult& result);

}  // namespace ildvs::tools::fault
