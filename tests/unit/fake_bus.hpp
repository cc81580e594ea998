// FakeBus: an in-process stand-in for a CAN bus between the controller's engine and a simulated robot, for
// unit tests only. Two FrameTransport ends joined back to back through fixed-size rings (no allocation), a
// fake clock, and a Rig that runs controller cycles against a robot_sim::SimRobot. The real transports are
// tested on vcan (tests/socketcan) and UDP (tests/integration).
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "bus/frame_transport.hpp"
#include "bus/joint_bus.hpp"
#include "bus/pose_bus.hpp"
#include "robot_sim/sim_robot.hpp"

namespace ildvs::bus::testing {

struct FakeClock {
  static inline std::int64_t now_ns = 1'000'000'000;
  static std::int64_t read() noexcept { return now_ns; }
};

class FakeEnd final : public FrameTransport {
 public:
  void connect(FakeEnd* peer) { peer_ = peer; }
  TxResult send(const CanFrame& f) noexcept override {
    if (queue_full) return TxResult::queue_full;
    CanFrame g = f;
    g.stamp_ns = FakeClock::read();
    return peer_->push(g) ? TxResult::sent : TxResult::queue_full;
  }
  RxResult receive(CanFrame& out) noexcept override {
    if (head_ == tail_) return RxResult::empty;
    out = ring_[head_++ % ring_.size()];
    return RxResult::frame;
  }
  bool wait_readable(int) noexcept override { return head_ != tail_; }
  bool fd_capable() const noexcept override { return true; }
  bool push(const CanFrame& f) noexcept {
    if (tail_ - head_ >= ring_.size()) return false;
    ring_[tail_++ % ring_.size()] = f;
    return true;
  }
  bool queue_full = false;

 private:
  FakeEnd* peer_ = nullptr;
  std::array<CanFrame, 4096> ring_{};
  std::size_t head_ = 0, tail_ = 0;
};

// One controller engine and one simulated robot on a FakeBus, stepped one 1 ms cycle at a time.
struct Rig {
  explicit Rig(const BusSettings& s) : settings(s) {
    controller.connect(&robot_end);
    robot_end.connect(&controller);
    robot_sim::SimSettings sim;
    sim.bus = s;
    sim.cycle_s = 1.0 / s.cycle_rate_hz;
    robot = robot_sim::make_sim_robot(sim);
    if (s.protocol == Protocol::joint) {
      bus = std::make_unique<JointBus>(controller, s, FakeClock::read);
    } else {
      bus = std::make_unique<PoseBus>(controller, s, FakeClock::read);
    }
  }

  // The robot handles what reached it, time advances one cycle, the controller polls.
  bool cycle(const RobotCommand& command) {
    sent_ok = bus->send(command);
    deliver();
    FakeClock::now_ns += static_cast<std::int64_t>(1e9 / settings.cycle_rate_hz);
    robot->tick(FakeClock::now_ns, out);
    flush();
    return bus->poll(feedback);
  }
  void deliver() {
    CanFrame f;
    while (robot_end.receive(f) == RxResult::frame)
      robot->on_frame(f, out);
    flush();
  }
  void flush() {
    for (const auto& f : out)
      robot_end.send(f);
    out.clear();
  }

  BusSettings settings;
  FakeEnd controller, robot_end;
  std::unique_ptr<robot_sim::SimRobot> robot;
  std::unique_ptr<RobotBus> bus;
  std::vector<CanFrame> out;
  RobotFeedback feedback;
  bool sent_ok = false;
};

}  // namespace ildvs::bus::testing
