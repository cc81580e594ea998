// What the robot sends, as the controller's bus reads it: UDP datagrams decoded into frames, then fed to the
// pose-mode and CiA 402 joint-mode engines (E2E checks, counters, EMCY, heartbeats, error frames). Whatever
// arrives, the engines report faults or feedback; they never crash, and feedback they accept is finite.
#include <cmath>
#include <vector>

#include "bus/joint_bus.hpp"
#include "bus/pose_bus.hpp"
#include "bus/udp_transport.hpp"
#include "fuzz_input.hpp"
#include "support/bus_test_settings.hpp"

namespace {

using namespace ildvs::bus;

// An in-process fake transport for the fuzz target: hands out the frames decoded from the input, drops
// everything sent.
class FuzzTransport final : public FrameTransport {
 public:
  explicit FuzzTransport(std::vector<CanFrame> frames) : frames_(std::move(frames)) {}
  TxResult send(const CanFrame&) noexcept override { return TxResult::sent; }
  RxResult receive(CanFrame& out) noexcept override {
    if (next_ >= frames_.size() || stop_at_ == next_) return RxResult::empty;
    out = frames_[next_++];
    return RxResult::frame;
  }
  bool wait_readable(int) noexcept override { return next_ < frames_.size(); }
  bool fd_capable() const noexcept override { return true; }
  void deliver_up_to(std::size_t n) { stop_at_ = n; }

 private:
  std::vector<CanFrame> frames_;
  std::size_t next_ = 0;
  std::size_t stop_at_ = 0;
};

std::int64_t g_now = 0;
std::int64_t fuzz_clock() noexcept {
  return g_now;
}

void drive(RobotBus& bus, FuzzTransport& transport, std::size_t frames) {
  RobotCommand command;
  command.target.position = Eigen::Vector3d(0.4, 0.0, 0.4);
  command.target.orientation = Eigen::Quaterniond(0.0, 1.0, 0.0, 0.0);
  command.enabled = true;
  for (std::size_t delivered = 0; delivered <= frames; delivered += 3) {
    g_now += 1'000'000;
    ++command.sequence;
    command.stamp_ns = g_now;
    (void)bus.send(command);
    transport.deliver_up_to(delivered);
    RobotFeedback feedback;
    if (bus.poll(feedback) &&
        !(feedback.measured.position.allFinite() && feedback.measured.orientation.coeffs().allFinite())) {
      __builtin_trap();  // accepted feedback must be a pose
    }
    (void)bus.health();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Datagrams: a length byte, then that many bytes (the UDP transport's wire format).
  std::vector<CanFrame> frames;
  for (std::size_t at = 0; at < size && frames.size() < 256;) {
    const std::size_t n = data[at++];
    const std::size_t take = n < size - at ? n : size - at;
    CanFrame f;
    if (decode_datagram(data + at, take, f)) frames.push_back(f);
    at += take;
  }
  for (const bool fd : {false, true}) {
    FuzzTransport t(frames);
    PoseBus pose(t, ildvs::test::pose_bus_settings(fd), fuzz_clock);
    drive(pose, t, frames.size());
  }
  FuzzTransport t(frames);
  JointBus joint(t, ildvs::test::joint_bus_settings(), fuzz_clock);
  drive(joint, t, frames.size());
  return 0;
}
