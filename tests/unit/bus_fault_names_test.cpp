// The names of the bus fault bits: what status, the logs and the --expect-fault options show.
#include <gtest/gtest.h>

#include "bus/fault_names.hpp"
#include "bus/robot_bus.hpp"

namespace ildvs::bus {
namespace {

TEST(BusFaultNames, EveryNamedBitRoundTripsAndTheUnnamedOnesSayUnknown) {
  int named = 0;
  for (std::uint32_t bit = 1; bit != 0; bit <<= 1) {
    const std::string_view name = fault_name(bit);
    if (name == "unknown") {
      EXPECT_FALSE(fault_bit(name).has_value());
      continue;
    }
    ++named;
    ASSERT_TRUE(fault_bit(name).has_value()) << name;
    EXPECT_EQ(*fault_bit(name), bit) << name;
    EXPECT_EQ(fault_names(bit), name);
  }
  EXPECT_EQ(named, 10);
  EXPECT_EQ(fault_names(bus_fault_none), "none");
  EXPECT_EQ(fault_names(bus_fault_heartbeat_lost | bus_fault_feedback_timeout),
            "heartbeat_lost|feedback_timeout");
  EXPECT_EQ(fault_name(bus_fault_bus_off | bus_fault_error_passive), "unknown") << "one bit at a time";
}

}  // namespace
}  // namespace ildvs::bus
