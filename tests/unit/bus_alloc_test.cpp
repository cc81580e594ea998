// The RT path allocates nothing: RobotBus::send and poll of both engines, counted with a replaced global
// operator new over many cycles (after the first few, which may size nothing either, but are excluded to be
// fair to lazily initialised library state).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "fake_bus.hpp"
#include "kinematics/franka_panda.hpp"

// GCC cannot see that the replaced operator new below also uses malloc.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace ildvs::bus {
namespace {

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
    allocations = 0;
    counting = measure;
    rig.bus->send(c);
    counting = false;
    const long in_send = allocations;
    rig.deliver();  // the simulated robot may allocate: not measured
    testing::FakeClock::now_ns += 1'000'000;
    rig.robot->tick(testing::FakeClock::now_ns, rig.out);
    rig.flush();
    allocations = 0;
    counting = measure;
    rig.bus->poll(rig.feedback);
    counting = false;
    if (measure && total == 0 && in_send + allocations > 0) {
      ADD_FAILURE() << "first allocation in cycle " << k << ": " << in_send << " in send, " << allocations
                    << " in poll";
    }
    if (measure) total += in_send + allocations;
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
