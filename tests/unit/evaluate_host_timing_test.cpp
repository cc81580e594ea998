// Which failed hil runs `ildvs evaluate` repeats (host_timing.hpp): only those that ended on host-timing
// faults alone; a scheme's own failure is never repeated into a success.
#include <gtest/gtest.h>

#include "control/state.hpp"
#include "evaluate/host_timing.hpp"

namespace ildvs::tools::evaluate {
namespace {

RunResult failed_with(std::uint32_t fault_bits) {
  RunResult r;
  r.completed = false;
  r.failure = "fault";
  r.fault_bits = fault_bits;
  return r;
}

TEST(EvaluateHostTiming, AFeedbackTimeoutOrAnOverrunStreakAloneVoidsTheRun) {
  EXPECT_TRUE(voided_by_host_timing(failed_with(control::fault_feedback_timeout)));
  EXPECT_TRUE(voided_by_host_timing(failed_with(control::fault_loop_timing)));
  EXPECT_TRUE(
      voided_by_host_timing(failed_with(control::fault_feedback_timeout | control::fault_loop_timing)));
}

TEST(EvaluateHostTiming, TheSchemesOwnFaultsAreNeverVoided) {
  for (const std::uint32_t bit :
       {control::fault_non_finite, control::fault_bus, control::fault_liveliness_lost,
        control::fault_workspace, control::fault_internal}) {
    EXPECT_FALSE(voided_by_host_timing(failed_with(bit))) << bit;
    EXPECT_FALSE(voided_by_host_timing(failed_with(bit | control::fault_feedback_timeout))) << bit;
  }
}

TEST(EvaluateHostTiming, ACompletedRunOrOneThatFailedWithoutAFaultIsNotVoided) {
  RunResult completed = failed_with(control::fault_feedback_timeout);
  completed.completed = true;
  EXPECT_FALSE(voided_by_host_timing(completed));
  EXPECT_FALSE(voided_by_host_timing(failed_with(0)));  // e.g. a process that did not start
}

}  // namespace
}  // namespace ildvs::tools::evaluate
