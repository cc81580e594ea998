// The RT path allocates nothing: RobotBus::send and poll of both engines, counted by the malloc-interposing
// alloc_counter over many cycles (after the first few, which may size nothing either, but are excluded to be
// fair to lazily initialised library state).
#include <gtest/gtest.h>

#include <cstdint>

#include "alloc_counter.hpp"
#include "fake_bus.hpp"
#include "kinematics/franka_panda.hpp"

namespace ildvs::bus {
namespace {

// Allocations made by `call` (this test runs one thread).
template <class Call>
long allocations_in(Call&& call) {
  const std::uint64_t before = ildvs::testing::allocation_count();
  call();
  return static_cast<long>(ildvs::testing::allocation_count() - before);
}

long allocations_in_rt_calls(const BusSettings& s) {
  testing::Rig rig(s);
  const Pose start = rig.robot->pose();
  long total = 0;
  for (int k = 0; k < 2000; ++k) {
    RobotCommand c;
    c.enabled = true;
    c.target = start;
    c.target.position.x() += 0.01 * std::sin(k * 1e-3 * 5.0);
    const bool measure = k >= 10;
    const long in_send = allocations_in([&] { rig.bus->send(c); });
    rig.deliver();  // the simulated robot may allocate: not measured
    testing::FakeClock::now_ns += 1'000'000;
    rig.robot->tick(testing::FakeClock::now_ns, rig.out);
    rig.flush();
    const long in_poll = allocations_in([&] { rig.bus->poll(rig.feedback); });
    if (measure && total == 0 && in_send + in_poll > 0) {
      ADD_FAILURE() << "first allocation in cycle " << k << ": " << in_send << " in send, " << in_poll
                    << " in poll";
    }
    if (measure) total += in_send + in_poll;
  }
  EXPECT_EQ(rig.bus->health().faults, bus_fault_none);
  return total;
}

TEST(BusRtPath, PoseModeSendAndPollAllocateNothing) {
  BusSettings s;
  EXPECT_EQ(allocations_in_rt_calls(s), 0);
  s.can_fd = true;
  s.bitrates = {1e6, 5e6};
  EXPECT_EQ(allocations_in_rt_calls(s), 0);
}

TEST(BusRtPath, JointModeWithIkAllocatesNothing) {
  BusSettings s;
  s.protocol = Protocol::joint;
  s.can_fd = true;
  s.bitrates = {1e6, 5e6};
  s.joint.chain = kinematics::franka_panda();
  s.joint.node_ids = {1, 2, 3, 4, 5, 6, 7};
  EXPECT_EQ(allocations_in_rt_calls(s), 0);
}

}  // namespace
}  // namespace ildvs::bus
