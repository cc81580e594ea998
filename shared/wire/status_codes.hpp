// The integer codes of the status wire type (Status_Constants in shared/dds/idl/ildvs_msgs.idl) and the enums
// they stand for: the controller's state, the scheme, the sigma split and the fault bits. Every reader of a
// status sample converts through here, never with a cast: a code this build does not know (a newer
// controller, a corrupt or forged sample) is rejected, not turned into an enumerator that does not exist.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "control/state.hpp"
#include "core/schemes.hpp"
#include "dds/msgs.hpp"

namespace ildvs::wire {

inline constexpr std::array<control::State, 6> all_states{control::State::idle,     control::State::armed,
                                                          control::State::servoing, control::State::converged,
                                                          control::State::hold,     control::State::fault};
inline constexpr std::array<Scheme, 3> all_schemes{Scheme::dvs, Scheme::iil, Scheme::ildvs};
inline constexpr std::array<SigmaSplit, 2> all_splits{SigmaSplit::paper, SigmaSplit::full};

// Each enumerator's code, indexed by its value (status_codes.cpp asserts one distinct code each).
inline constexpr std::uint8_t state_codes[] = {
    ildvs_msgs_msg_Status_Constants_STATE_IDLE,     ildvs_msgs_msg_Status_Constants_STATE_ARMED,
    ildvs_msgs_msg_Status_Constants_STATE_SERVOING, ildvs_msgs_msg_Status_Constants_STATE_CONVERGED,
    ildvs_msgs_msg_Status_Constants_STATE_HOLD,     ildvs_msgs_msg_Status_Constants_STATE_FAULT};
inline constexpr std::uint8_t scheme_codes[] = {ildvs_msgs_msg_Status_Constants_SCHEME_DVS,
                                                ildvs_msgs_msg_Status_Constants_SCHEME_IIL,
                                                ildvs_msgs_msg_Status_Constants_SCHEME_ILDVS};
inline constexpr std::uint8_t split_codes[] = {ildvs_msgs_msg_Status_Constants_SPLIT_PAPER,
                                               ildvs_msgs_msg_Status_Constants_SPLIT_FULL};

// The code of `e`; `fallback` for a value outside the table (a corrupted enumerator).
template <typename Enum, std::size_t N>
constexpr std::uint8_t code_of(const std::uint8_t (&codes)[N], Enum e, std::uint8_t fallback) {
  const auto i = static_cast<std::size_t>(e);
  return i < N ? codes[i] : fallback;
}
constexpr std::uint8_t state_to_wire(control::State s) {
  return code_of(state_codes, s, ildvs_msgs_msg_Status_Constants_STATE_FAULT);
}
constexpr std::uint8_t scheme_to_wire(Scheme s) {
  return code_of(scheme_codes, s, ildvs_msgs_msg_Status_Constants_SCHEME_DVS);
}
constexpr std::uint8_t split_to_wire(SigmaSplit s) {
  return code_of(split_codes, s, ildvs_msgs_msg_Status_Constants_SPLIT_FULL);
}

// nullopt for a code no enumerator has.
template <typename Enum, std::size_t N>
constexpr std::optional<Enum> enum_from_wire(std::uint8_t code, const std::array<Enum, N>& all,
                                             std::uint8_t (*to_wire)(Enum)) {
  for (Enum e : all) {
    if (to_wire(e) == code) return e;
  }
  return std::nullopt;
}
constexpr std::optional<control::State> state_from_wire(std::uint8_t code) {
  return enum_from_wire(code, all_states, state_to_wire);
}
constexpr std::optional<Scheme> scheme_from_wire(std::uint8_t code) {
  return enum_from_wire(code, all_schemes, scheme_to_wire);
}
constexpr std::optional<SigmaSplit> split_from_wire(std::uint8_t code) {
  return enum_from_wire(code, all_splits, split_to_wire);
}

// The fault bits are defined once, on the wire; control::FaultBit mirrors them (status_codes.cpp asserts it).
inline constexpr std::uint32_t known_fault_bits =
    control::fault_non_finite | control::fault_feedback_timeout | control::fault_loop_timing |
    control::fault_bus | control::fault_liveliness_lost | control::fault_workspace |
    control::fault_measured_motion | control::fault_internal;
// nullopt when `bits` holds a bit no fault has.
constexpr std::optional<std::uint32_t> fault_bits_from_wire(std::uint32_t bits) {
  if ((bits & ~known_fault_bits) != 0) return std::nullopt;
  return bits;
}

// For tools' text output: "servoing", or "unknown state 7".
std::string state_name_from_wire(std::uint8_t code);

}  // namespace ildvs::wire
