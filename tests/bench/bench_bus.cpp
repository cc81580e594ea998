// Per-cycle cost of the robot bus: what RobotBus::send costs the 1 kHz loop (encode + IK + the non-blocking
// writes), next to the bare system call it is built on, measured in the same run. The SocketCAN cases need
// vcan0 (run them inside user-mode Linux: tests/socketcan/bench_stage.sh); elsewhere they are skipped.
#include <benchmark/benchmark.h>
#include <linux/can.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstring>
#include <memory>

#include "bus/canopen.hpp"
#include "bus/free_udp_ports.hpp"
#include "bus/joint_bus.hpp"
#include "bus/pose_bus.hpp"
#include "bus/pose_protocol.hpp"
#include "bus/socketcan_transport.hpp"
#include "bus/udp_transport.hpp"
#include "kinematics/franka_panda.hpp"
#include "kinematics/ik.hpp"
#include "support/bus_test_settings.hpp"

namespace ildvs::bus {
namespace {

RobotCommand command_at(const Pose& start, std::int64_t k) {
  RobotCommand c;
  c.enabled = true;
  c.target = start;
  c.target.position.x() += 1e-5 * static_cast<double>(k % 1000);  // 1 cm back and forth, 10 µm per cycle
  return c;
}

// A transport that only counts: the engine's own cost, without a system call.
class NullTransport final : public FrameTransport {
 public:
  TxResult send(const CanFrame& f) noexcept override {
    benchmark::DoNotOptimize(f.data[0]);
    return TxResult::sent;
  }
  RxResult receive(CanFrame&) noexcept override { return RxResult::empty; }
  bool wait_readable(int) noexcept override { return false; }
  bool fd_capable() const noexcept override { return true; }
};

void BM_PoseEncode(benchmark::State& state) {
  const bool fd = state.range(0) != 0;
  Pose p;
  p.position = {0.4, 0.1, 0.5};
  std::uint8_t counter = 0;
  for (auto _ : state) {
    pose::PoseFrames frames;
    pose::encode_pose(p, pose::Direction::target, fd, counter++ & 0x0F, true, frames);
    benchmark::DoNotOptimize(frames);
  }
}
BENCHMARK(BM_PoseEncode)->ArgName("fd")->Arg(0)->Arg(1);

void BM_JointIkPerCycle(benchmark::State& state) {
  const auto chain = kinematics::franka_panda();
  kinematics::JointVector q = kinematics::franka_panda_ready();
  const Pose start = kinematics::forward_kinematics(chain, q);
  const BusSettings s = test::joint_bus_settings();
  std::int64_t k = 0;
  for (auto _ : state) {
    const auto r = kinematics::track_ik(chain, command_at(start, k++).target, q, 1e-3, s.joint.ik);
    q = r.q;
    benchmark::DoNotOptimize(q);
  }
}
BENCHMARK(BM_JointIkPerCycle);

// RobotBus::send over a transport; state.range(0): 0 pose classic, 1 pose FD, 2 joint (FD, 7 drives, IK).
template <typename MakeTransport>
void bus_send(benchmark::State& state, MakeTransport make) {
  std::unique_ptr<FrameTransport> t = make();
  if (!t) return;
  const int mode = static_cast<int>(state.range(0));
  const BusSettings s = mode == 2 ? test::joint_bus_settings() : test::pose_bus_settings(mode == 1);
  std::unique_ptr<RobotBus> bus;
  Pose start;
  start.position = {0.4, 0.1, 0.5};
  if (mode == 2) {
    auto jb = std::make_unique<JointBus>(*t, s);
    start = kinematics::forward_kinematics(s.joint.chain, kinematics::franka_panda_ready());
    bus = std::move(jb);
  } else {
    bus = std::make_unique<PoseBus>(*t, s);
  }
  std::int64_t k = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(bus->send(command_at(start, k++)));
  state.counters["frames_per_cycle"] =
      static_cast<double>(bus->health().frames_sent) / static_cast<double>(k);
}

void BM_BusSend_NoIo(benchmark::State& state) {
  bus_send(state, [] { return std::make_unique<NullTransport>(); });
}

std::unique_ptr<FrameTransport> udp_pair_end() {
  // The peer is a bound socket with a small buffer nobody reads: the kernel drops the overflow, sends never
  // fail.
  static const auto ports = free_loopback_udp_ports();
  static UdpTransport sink({ports.second, ports.first, {}, false, 65536});
  return std::make_unique<UdpTransport>(UdpOptions{ports.first, ports.second, {}, false, 65536});
}

void BM_BusSend_Udp(benchmark::State& state) {
  bus_send(state, udp_pair_end);
}

std::unique_ptr<FrameTransport> vcan_end(benchmark::State& state) {
  try {
    return std::make_unique<SocketCanTransport>(SocketCanOptions{"vcan0", true, {}, 0, 1 << 16, false});
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return nullptr;
  }
}

void BM_BusSend_SocketCan(benchmark::State& state) {
  bus_send(state, [&] { return vcan_end(state); });
}

BENCHMARK(BM_BusSend_NoIo)->ArgName("mode")->Arg(0)->Arg(1)->Arg(2);
BENCHMARK(BM_BusSend_Udp)->ArgName("mode")->Arg(0)->Arg(1)->Arg(2);
BENCHMARK(BM_BusSend_SocketCan)->ArgName("mode")->Arg(0)->Arg(1)->Arg(2);

// Baselines: one bare system call sending one frame, on each transport (the ratio to them is the engine's
// cost).
void BM_Baseline_UdpSendto(benchmark::State& state) {
  auto t = udp_pair_end();
  CanFrame f = canopen::encode_sync(1);
  for (auto _ : state)
    benchmark::DoNotOptimize(t->send(f));
}
BENCHMARK(BM_Baseline_UdpSendto);

void BM_Baseline_CanRawWrite(benchmark::State& state) {
  const int s = socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK, CAN_RAW);
  ifreq ifr{};
  std::strcpy(ifr.ifr_name, "vcan0");
  if (s < 0 || ioctl(s, SIOCGIFINDEX, &ifr) < 0) {
    state.SkipWithError("no vcan0 (run inside user-mode Linux)");
    if (s >= 0) close(s);
    return;
  }
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifr.ifr_ifindex;
  bind(s, reinterpret_cast<sockaddr*>(&addr), sizeof addr);
  can_frame f{};
  f.can_id = 0x080;
  f.len = 1;
  for (auto _ : state)
    benchmark::DoNotOptimize(write(s, &f, sizeof f));
  close(s);
}
BENCHMARK(BM_Baseline_CanRawWrite);

}  // namespace
}  // namespace ildvs::bus

BENCHMARK_MAIN();
