#include "host_timing.hpp"

#include "control/state.hpp"

namespace ildvs::tools::evaluate {

bool voided_by_host_timing(const RunResult& r) {
  constexpr std::uint32_t host_timing = control::fault_feedback_timeout | control::fault_loop_timing;
  return !r.completed && r.fault_bits != 0 && (r.fault_bits & ~host_timing) == 0;
}

}  // namespace ildvs::tools::evaluate
