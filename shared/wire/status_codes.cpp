#include "wire/status_codes.hpp"

#include <iterator>

namespace ildvs::wire {
namespace {

// Every enumerator listed once, in enum order, and mapped to a distinct code.
template <typename Enum, std::size_t N>
constexpr bool one_code_each(const std::array<Enum, N>& all, std::uint8_t (*to_wire)(Enum)) {
  for (std::size_t i = 0; i < N; ++i) {
    if (static_cast<std::size_t>(all[i]) != i) return false;
    for (std::size_t j = 0; j < i; ++j) {
      if (to_wire(all[i]) == to_wire(all[j])) return false;
    }
    if (enum_from_wire(to_wire(all[i]), all, to_wire) != all[i]) return false;
  }
  return true;
}
static_assert(one_code_each(all_states, state_to_wire));
static_assert(one_code_each(all_schemes, scheme_to_wire));
static_assert(one_code_each(all_splits, split_to_wire));
static_assert(static_cast<std::size_t>(control::State::fault) + 1 == all_states.size());
static_assert(static_cast<std::size_t>(Scheme::ildvs) + 1 == all_schemes.size());
static_assert(static_cast<std::size_t>(SigmaSplit::full) + 1 == all_splits.size());
static_assert(std::size(state_codes) == all_states.size());
static_assert(std::size(scheme_codes) == all_schemes.size());
static_assert(std::size(split_codes) == all_splits.size());

static_assert(control::fault_non_finite == ildvs_msgs_msg_Status_Constants_FAULT_NON_FINITE);
static_assert(control::fault_feedback_timeout ==
              ildvs_msgs_msg_Status_Constants_FAULT_ROBOT_FEEDBACK_TIMEOUT);
static_assert(control::fault_loop_timing == ildvs_msgs_msg_Status_Constants_FAULT_LOOP_TIMING);
static_assert(control::fault_measured_motion == ildvs_msgs_msg_Status_Constants_FAULT_MEASURED_MOTION);
static_assert(control::fault_bus == ildvs_msgs_msg_Status_Constants_FAULT_BUS_ERROR);
static_assert(control::fault_liveliness_lost ==
              ildvs_msgs_msg_Status_Constants_FAULT_PERCEPTION_LIVELINESS_LOST);
static_assert(control::fault_workspace == ildvs_msgs_msg_Status_Constants_FAULT_WORKSPACE);
static_assert(control::fault_internal == ildvs_msgs_msg_Status_Constants_FAULT_INTERNAL);

}  // namespace

std::string state_name_from_wire(std::uint8_t code) {
  if (const auto s = state_from_wire(code)) return std::string(control::to_string(*s));
  return "unknown state " + std::to_string(code);
}

}  // namespace ildvs::wire
