// The status codes on the wire: each enumerator has its own code, every code back gives the enumerator, and
// every code no enumerator has (all 256 of a uint8 are tried) is rejected rather than cast.
#include "wire/status_codes.hpp"

#include <gtest/gtest.h>

#include <set>

namespace ildvs::wire {
namespace {

template <typename Enum, std::size_t N, typename FromWire>
void expect_bijection(const std::array<Enum, N>& all, std::uint8_t (*to_wire)(Enum), FromWire from_wire) {
  std::set<int> codes;
  for (Enum e : all) {
    codes.insert(to_wire(e));
    ASSERT_TRUE(from_wire(to_wire(e)).has_value());
    EXPECT_EQ(*from_wire(to_wire(e)), e);
  }
  EXPECT_EQ(codes.size(), N);
  for (int code = 0; code <= 255; ++code) {
    const auto e = from_wire(static_cast<std::uint8_t>(code));
    EXPECT_EQ(e.has_value(), codes.count(code) == 1) << code;
  }
}

TEST(StatusCodes, StatesMatchTheWireConstantsAndUnknownCodesAreRejected) {
  EXPECT_EQ(state_to_wire(control::State::idle), ildvs_msgs_msg_Status_Constants_STATE_IDLE);
  EXPECT_EQ(state_to_wire(control::State::armed), ildvs_msgs_msg_Status_Constants_STATE_ARMED);
  EXPECT_EQ(state_to_wire(control::State::servoing), ildvs_msgs_msg_Status_Constants_STATE_SERVOING);
  EXPECT_EQ(state_to_wire(control::State::converged), ildvs_msgs_msg_Status_Constants_STATE_CONVERGED);
  EXPECT_EQ(state_to_wire(control::State::hold), ildvs_msgs_msg_Status_Constants_STATE_HOLD);
  EXPECT_EQ(state_to_wire(control::State::fault), ildvs_msgs_msg_Status_Constants_STATE_FAULT);
  expect_bijection(all_states, state_to_wire, state_from_wire);
  EXPECT_FALSE(state_from_wire(6).has_value());
  EXPECT_FALSE(state_from_wire(255).has_value());
  EXPECT_EQ(state_name_from_wire(ildvs_msgs_msg_Status_Constants_STATE_SERVOING), "servoing");
  EXPECT_EQ(state_name_from_wire(7), "unknown state 7");
}

TEST(StatusCodes, SchemesAndSplitsMatchTheWireConstants) {
  EXPECT_EQ(scheme_to_wire(Scheme::dvs), ildvs_msgs_msg_Status_Constants_SCHEME_DVS);
  EXPECT_EQ(scheme_to_wire(Scheme::iil), ildvs_msgs_msg_Status_Constants_SCHEME_IIL);
  EXPECT_EQ(scheme_to_wire(Scheme::ildvs), ildvs_msgs_msg_Status_Constants_SCHEME_ILDVS);
  EXPECT_EQ(split_to_wire(SigmaSplit::paper), ildvs_msgs_msg_Status_Constants_SPLIT_PAPER);
  EXPECT_EQ(split_to_wire(SigmaSplit::full), ildvs_msgs_msg_Status_Constants_SPLIT_FULL);
  expect_bijection(all_schemes, scheme_to_wire, scheme_from_wire);
  expect_bijection(all_splits, split_to_wire, split_from_wire);
}

TEST(StatusCodes, FaultBitsOutsideTheKnownOnesAreRejected) {
  EXPECT_EQ(fault_bits_from_wire(0), 0u);
  EXPECT_EQ(fault_bits_from_wire(control::fault_bus | control::fault_internal),
            control::fault_bus | control::fault_internal);
  EXPECT_EQ(fault_bits_from_wire(known_fault_bits), known_fault_bits);
  EXPECT_FALSE(fault_bits_from_wire(1u << 7).has_value());
  EXPECT_FALSE(fault_bits_from_wire(control::fault_bus | (1u << 30)).has_value());
}

}  // namespace
}  // namespace ildvs::wire
