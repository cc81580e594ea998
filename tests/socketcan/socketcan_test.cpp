// Real SocketCAN on vcan (run inside user-mode Linux by socketcan_stage.sh; this kernel has no AF_CAN):
// frames and kernel timestamps through CAN_RAW, CAN FD and its refusal on a classic interface, receive
// filters, error frames written by a raw socket becoming bus faults, and candump seeing exactly the frames
// both protocol engines sent.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <net/if.h>
#include <signal.h>
#include <spawn.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "bus/clock.hpp"
#include "bus/error_frames.hpp"
#include "bus/fault_names.hpp"
#include "bus/joint_bus.hpp"
#include "bus/pose_bus.hpp"
#include "bus/socketcan_transport.hpp"
#include "support/bus_test_settings.hpp"

extern char** environ;

namespace ildvs::bus {
namespace {

// Receives with a deadline (frames on vcan arrive at once; the deadline only bounds a failing test).
bool receive_within(FrameTransport& t, CanFrame& out, int timeout_ms = 2000) {
  const std::int64_t until = clock::monotonic_ns() + std::int64_t{timeout_ms} * 1'000'000;
  while (clock::monotonic_ns() < until) {
    if (t.receive(out) == RxResult::frame) return true;
    t.wait_readable(10);
  }
  return false;
}

CanFrame data_frame(std::uint32_t id, std::uint8_t len, bool fd = false, bool extended = false) {
  CanFrame f;
  f.id = id;
  f.len = len;
  f.fd = fd;
  f.brs = fd;
  f.extended = extended;
  for (int i = 0; i < len; ++i)
    f.data[i] = static_cast<std::uint8_t>(0xA0 + i);
  return f;
}

TEST(SocketCan, ClassicFdAndExtendedFramesRoundTripWithKernelTimestamps) {
  SocketCanTransport tx({"vcan0", true, {}, 0, 1 << 16, false});
  SocketCanTransport rx({"vcan0", true, {}, 0, 1 << 16, false});
  const std::vector<CanFrame> frames = {data_frame(0x123, 8), data_frame(0x080, 1),
                                        data_frame(0x102, 32, true), data_frame(0x1ABCDE, 4, false, true),
                                        data_frame(0x181, 64, true)};
  for (const auto& f : frames) {
    const std::int64_t before = clock::monotonic_ns();
    ASSERT_EQ(tx.send(f), TxResult::sent);
    CanFrame got;
    ASSERT_TRUE(receive_within(rx, got));
    const std::int64_t after = clock::monotonic_ns();
    EXPECT_TRUE(same_wire_frame(f, got)) << "id 0x" << std::hex << f.id;
    // The kernel stamp, moved to CLOCK_MONOTONIC, lies between the write and the read (give or take the
    // width of the clock-offset measurement, which a preempted guest can stretch to milliseconds).
    EXPECT_GE(got.stamp_ns, before - 5'000'000);
    EXPECT_LE(got.stamp_ns, after);
  }
}

TEST(SocketCan, ErrorsNameTheInterfaceAndTheReason) {
  try {
    SocketCanTransport t({"vcan1", true, {}, 0, 1 << 16, false});
    FAIL() << "CAN FD on a classic interface must be refused";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(
        std::string(e.what()).find("vcan1: can_fd is set but the interface is not CAN FD capable (MTU 16"),
        std::string::npos)
        << e.what();
  }
  try {
    SocketCanTransport t({"vcan9", false, {}, 0, 1 << 16, false});
    FAIL() << "a missing interface must be refused";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("socketcan vcan9: no such CAN interface"), std::string::npos)
        << e.what();
  }
  // A classic transport refuses to put an FD frame on the wire rather than truncating it.
  SocketCanTransport classic({"vcan1", false, {}, 0, 1 << 16, false});
  EXPECT_EQ(classic.send(data_frame(0x102, 32, true)), TxResult::error);
}

TEST(SocketCan, KernelReceiveFiltersPassOnlyWhatTheRoleNeeds) {
  const BusSettings s = test::joint_bus_settings();
  SocketCanTransport tx({"vcan0", true, {}, 0, 1 << 16, false});
  SocketCanTransport controller({"vcan0", true, receive_filters(s, Role::controller), 0, 1 << 16, false});
  for (const auto& f : {data_frame(0x201, 6), data_frame(0x181, 6, false, true), data_frame(0x123, 8),
                        data_frame(0x181, 6), data_frame(0x080, 1), data_frame(0x703, 1),
                        data_frame(0x085, 8), data_frame(0x188, 6), data_frame(0x7FF, 0)}) {
    ASSERT_EQ(tx.send(f), TxResult::sent);
  }
  std::vector<std::uint32_t> got;
  CanFrame f;
  while (receive_within(controller, f, 200)) {
    got.push_back(f.id | (f.extended ? 0x80000000u : 0u));
    if (f.id == 0x085) break;
  }
  // TPDO of drive 1, heartbeat of drive 3, EMCY of drive 5; not RPDOs, SYNC, drive 8, extended or other ids.
  EXPECT_EQ(got, (std::vector<std::uint32_t>{0x181, 0x703, 0x085}));
}

// A CAN_RAW socket bound to `interface`, written to directly (not through the project's transport), or -1.
int raw_socket(const char* interface) {
  const int s = socket(PF_CAN, SOCK_RAW, CAN_RAW);
  if (s < 0) return -1;
  ifreq ifr{};
  std::strncpy(ifr.ifr_name, interface, IFNAMSIZ - 1);
  if (ioctl(s, SIOCGIFINDEX, &ifr) != 0) {
    close(s);
    return -1;
  }
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifr.ifr_ifindex;
  if (bind(s, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    close(s);
    return -1;
  }
  return s;
}

void write_raw_error_frame(std::uint32_t error_class, std::uint8_t controller) {
  const int s = raw_socket("vcan0");
  ASSERT_GE(s, 0) << std::strerror(errno);
  can_frame f{};
  f.can_id = CAN_ERR_FLAG | error_class;
  f.len = CAN_ERR_DLC;
  f.data[1] = controller;
  ASSERT_EQ(write(s, &f, sizeof f), static_cast<ssize_t>(sizeof f));
  close(s);
}

TEST(SocketCan, ErrorFramesFromARawSocketPutTheBusInFault) {
  BusSettings s;  // pose mode, classic
  SocketCanOptions o{"vcan0", false, receive_filters(s, Role::controller), subscribed_error_classes(),
                     1 << 16, false};
  SocketCanTransport t(o);
  PoseBus bus(t, s);
  RobotFeedback fb;
  bus.poll(fb);
  ASSERT_EQ(bus.health().faults, bus_fault_none);
  write_raw_error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_TX_PASSIVE);
  ASSERT_TRUE(t.wait_readable(2000));
  bus.poll(fb);
  EXPECT_EQ(bus.health().faults, bus_fault_error_passive);
  write_raw_error_frame(CAN_ERR_BUSOFF, 0);
  ASSERT_TRUE(t.wait_readable(2000));
  bus.poll(fb);
  EXPECT_EQ(bus.health().faults, bus_fault_error_passive | bus_fault_bus_off);
  // A controller warning is counted, not a fault; reset clears the latched faults.
  bus.reset();
  write_raw_error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_RX_WARNING);
  ASSERT_TRUE(t.wait_readable(2000));
  bus.poll(fb);
  EXPECT_EQ(bus.health().faults, bus_fault_none);
  EXPECT_EQ(bus.health().errors, 3u);
}

// vcan2 has a plug qdisc that never releases a frame and holds at most 160 bytes (uml_init.sh): a bus whose
// frames do not get out (saturated by higher-priority traffic, or a controller that stopped transmitting).
// The kernel refuses the next write with ENOBUFS; the transport must return queue_full at once, not block,
// and the bus engine must latch tx_overflow.
TEST(SocketCan, AFullTransmitQueueIsEnobufsAndLatchesTxOverflow) {
  const int s = raw_socket("vcan2");
  ASSERT_GE(s, 0) << "vcan2: " << std::strerror(errno);
  can_frame f{};
  f.can_id = 0x123;
  f.len = 8;
  int queued = 0, error = 0;
  for (int i = 0; i < 1000 && error == 0; ++i) {
    if (write(s, &f, sizeof f) == static_cast<ssize_t>(sizeof f)) {
      ++queued;
    } else {
      error = errno;
    }
  }
  close(s);
  EXPECT_EQ(error, ENOBUFS) << std::strerror(error);
  EXPECT_GT(queued, 0);
  EXPECT_LE(queued, 10) << "160 bytes hold ten 16-byte classic frames";

  SocketCanTransport transport({"vcan2", false, {}, 0, 1 << 16, false});
  EXPECT_EQ(transport.send(data_frame(0x124, 8)), TxResult::queue_full);

  BusSettings settings = test::pose_bus_settings(false);
  SocketCanTransport bus_transport({"vcan2", false, receive_filters(settings, Role::controller),
                                    subscribed_error_classes(), 1 << 16, false});
  PoseBus bus(bus_transport, settings);
  RobotCommand c;
  c.enabled = true;
  c.target.position = {0.3, -0.1, 0.5};
  EXPECT_FALSE(bus.send(c));
  EXPECT_EQ(bus.health().faults, bus_fault_tx_overflow) << fault_names(bus.health().faults);
  EXPECT_EQ(fault_names(bus.health().faults), "tx_overflow");
  // Latched until an explicit reset, like every bus fault (a poll can add feedback_timeout in a slow guest:
  // nothing answers on vcan2).
  RobotFeedback fb;
  bus.poll(fb);
  EXPECT_NE(bus.health().faults & bus_fault_tx_overflow, 0u);
  bus.reset();
  EXPECT_EQ(bus.health().faults, bus_fault_none);
}

// Everything a transport sent, in order (test helper around the real transport).
class RecordingTransport final : public FrameTransport {
 public:
  explicit RecordingTransport(FrameTransport& inner) : inner_(inner) { sent.reserve(8192); }
  TxResult send(const CanFrame& f) noexcept override {
    const TxResult r = inner_.send(f);
    if (r == TxResult::sent) sent.push_back(f);
    return r;
  }
  RxResult receive(CanFrame& out) noexcept override { return inner_.receive(out); }
  bool wait_readable(int ms) noexcept override { return inner_.wait_readable(ms); }
  bool fd_capable() const noexcept override { return inner_.fd_capable(); }
  std::vector<CanFrame> sent;

 private:
  FrameTransport& inner_;
};

// candump -L lines: "(stamp) vcan0 123#11223344" (classic), "123##1112233" (FD: flags nibble then data).
bool parse_candump_line(const std::string& line, CanFrame& f) {
  std::istringstream in(line);
  std::string stamp, iface, body;
  if (!(in >> stamp >> iface >> body)) return false;
  const auto hash = body.find('#');
  if (hash == std::string::npos) return false;
  f = CanFrame{};
  const std::string id = body.substr(0, hash);
  f.id = static_cast<std::uint32_t>(std::stoul(id, nullptr, 16));
  f.extended = id.size() == 8;
  std::string data = body.substr(hash + 1);
  if (!data.empty() && data[0] == '#') {
    f.fd = true;
    const int flags = std::stoi(data.substr(1, 1), nullptr, 16);
    f.brs = flags & CANFD_BRS;
    data = data.substr(2);
  }
  f.len = static_cast<std::uint8_t>(data.size() / 2);
  for (std::size_t i = 0; i < f.len; ++i)
    f.data[i] = static_cast<std::uint8_t>(std::stoul(data.substr(2 * i, 2), nullptr, 16));
  return true;
}

std::vector<CanFrame> read_candump(const std::string& path) {
  std::ifstream in(path);
  std::vector<CanFrame> frames;
  std::string line;
  CanFrame f;
  while (std::getline(in, line)) {
    if (parse_candump_line(line, f)) frames.push_back(f);
  }
  return frames;
}

bool dump_contains(const std::string& path, std::uint32_t id, std::uint8_t marker) {
  for (const auto& f : read_candump(path)) {
    if (f.id == id && f.len == 1 && f.data[0] == marker) return true;
  }
  return false;
}

TEST(SocketCan, CandumpSeesExactlyTheFramesBothProtocolsSent) {
  // The guest's writable scratch directory (uml_init.sh sets TMPDIR; the host's root is read-only there).
  const char* tmp = std::getenv("TMPDIR");
  const std::string dump = std::string(tmp ? tmp : "/tmp") + "/ildvs-candump.log";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, dump.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  // stdbuf: candump's stdout is a file here, which stdio would otherwise flush only every few kilobytes.
  char arg0[] = "stdbuf", arg1[] = "-oL", arg2[] = "candump", arg3[] = "-L", arg4[] = "-r",
       arg5[] = "1048576", arg6[] = "vcan0";
  char* argv[] = {arg0, arg1, arg2, arg3, arg4, arg5, arg6, nullptr};
  pid_t pid = 0;
  ASSERT_EQ(posix_spawnp(&pid, "stdbuf", &actions, nullptr, argv, environ), 0);
  posix_spawn_file_actions_destroy(&actions);

  SocketCanTransport raw({"vcan0", true, {}, 0, 1 << 20, false});
  // candump gives no sign that it is listening: send probes (id 0x7FE) until one shows up in its output.
  const std::int64_t until = clock::monotonic_ns() + 10'000'000'000;
  std::uint8_t probe = 0;
  CanFrame p = data_frame(0x7FE, 1);
  do {
    p.data[0] = ++probe;
    raw.send(p);
    raw.wait_readable(20);
  } while (!dump_contains(dump, 0x7FE, probe) && clock::monotonic_ns() < until);
  ASSERT_TRUE(dump_contains(dump, 0x7FE, probe)) << "candump did not start";

  RecordingTransport recorder(raw);
  BusSettings pose_classic;
  BusSettings pose_fd;
  pose_fd.can_fd = true;
  pose_fd.bitrates = {1e6, 5e6};
  PoseBus classic_bus(recorder, pose_classic);
  PoseBus fd_bus(recorder, pose_fd);
  JointBus joint_bus(recorder, test::joint_bus_settings());
  RobotCommand c;
  c.enabled = true;
  c.target.position = {0.3, -0.1, 0.5};
  for (int k = 0; k < 50; ++k) {
    c.target.position.x() += 1e-4;
    ASSERT_TRUE(classic_bus.send(c));
    ASSERT_TRUE(fd_bus.send(c));
    ASSERT_TRUE(joint_bus.send(c));
  }
  p = data_frame(0x7FE, 1);
  p.data[0] = 0xEE;  // end marker
  raw.send(p);
  const std::int64_t end_until = clock::monotonic_ns() + 10'000'000'000;
  while (!dump_contains(dump, 0x7FE, 0xEE) && clock::monotonic_ns() < end_until)
    raw.wait_readable(20);
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);

  std::vector<CanFrame> seen;
  for (const auto& f : read_candump(dump)) {
    if (f.id != 0x7FE) seen.push_back(f);
  }
  // 50 cycles × (pose classic 3 + pose FD 2 + joint 7 RPDO + SYNC) + the NMT start = 651 frames.
  ASSERT_EQ(recorder.sent.size(), 651u);
  ASSERT_EQ(seen.size(), recorder.sent.size());
  for (std::size_t i = 0; i < seen.size(); ++i) {
    ASSERT_TRUE(same_wire_frame(seen[i], recorder.sent[i]))
        << "frame " << i << " id 0x" << std::hex << seen[i].id;
  }
}

}  // namespace
}  // namespace ildvs::bus
