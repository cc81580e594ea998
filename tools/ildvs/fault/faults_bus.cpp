// The robot bus faults: ildvs-simrobot on UDP silent or corrupting its frames; error frames and a full
// transmit queue on SocketCAN (vcan, inside the user-mode Linux guest).
#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include "clock/clock.hpp"
#include "fault_groups.hpp"
#include "fault_steps.hpp"

namespace ildvs::tools::fault {
namespace {

using namespace std::chrono_literals;

// ---- the robot bus: ildvs-simrobot on UDP ------------------------------------------------------------

FaultResult robot_fault(const FaultEnv& env, const std::string& dir, std::vector<std::string> flags,
                        const char* expected_reason) {
  RigSpec spec = rig_in(dir);
  spec.udp_robot = true;
  spec.simrobot_flags = std::move(flags);
  spec.feedback_timeout_s = kRobotWatchdogS;
  return with_rig(env, spec, [&](FaultRig& rig, FaultResult& r) {
    auto& op = rig.op();
    const std::size_t from = op.history().size();
    op.mark();
    const auto fault = op.wait_status([](const msg::Status& s) { return s.state == FAULT; }, 15s);
    watch(op, 300ms);
    const std::string reason = fault ? str(fault->fault_reason) : "";
    // The watchdog's own measure: the age of the last feedback when the fault latched.
    if (fault && reason.find("feedback") != std::string::npos)
      r.reaction_ms = fault->robot_feedback_age_s * 1e3;
    r.measured =
        format("%s; \"%s\"", state_path(op.history(), from).c_str(), fault ? reason.c_str() : "no fault");
    r.pass = fault && reason.find(expected_reason) != std::string::npos && latest(op).state == FAULT;
    close_window(rig, from, r);
  });
}

FaultResult robot_feedback_loss(const FaultEnv& env, const std::string& dir) {
  return robot_fault(env, dir, {"--silent-after", "6"}, "feedback");
}

FaultResult robot_counter_corrupt(const FaultEnv& env, const std::string& dir) {
  return robot_fault(env, dir, {"--corrupt-counter-every", "6000"}, "counter");
}

FaultResult robot_checksum_corrupt(const FaultEnv& env, const std::string& dir) {
  return robot_fault(env, dir, {"--corrupt-checksum-every", "6000"}, "checksum");
}

// ---- the CAN bus: SocketCAN on vcan, inside the user-mode Linux guest ------------------------------

// The guest of tests/socketcan/run_uml.sh: one CPU, often starved by the host. Its rigs run the control
// thread without SCHED_FIFO and give the robot 2 s watchdogs, so that only the injected bus fault shows.
constexpr double kGuestWatchdogS = 2.0;
constexpr const char* kNoVcan =
    "no vcan0 on this host: the SocketCAN stage runs the CAN faults inside user-mode Linux "
    "(tests/socketcan/socketcan_stage.sh)";

bool has_interface(const std::string& name) {
  return fs::exists("/sys/class/net/" + name);
}

// One error frame as a CAN controller's driver reports it (linux/can/error.h), written by a raw socket like
// `cansend`: every socket on the interface that asked for error frames receives it.
std::string send_error_frame(const std::string& interface, canid_t class_bits, std::uint8_t data1) {
  const int fd = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
  if (fd < 0) return std::string("socket(PF_CAN): ") + std::strerror(errno);
  ifreq ifr{};
  std::snprintf(ifr.ifr_name, sizeof ifr.ifr_name, "%s", interface.c_str());
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  std::string error;
  if (::ioctl(fd, SIOCGIFINDEX, &ifr) != 0) {
    error = interface + ": " + std::strerror(errno);
  } else {
    addr.can_ifindex = ifr.ifr_ifindex;
    can_frame f{};
    f.can_id = CAN_ERR_FLAG | class_bits;
    f.can_dlc = CAN_ERR_DLC;
    f.data[1] = data1;
    if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
        ::write(fd, &f, sizeof f) != sizeof f)
      error = std::string("writing the error frame: ") + std::strerror(errno);
  }
  ::close(fd);
  return error;
}

FaultResult can_error_frame(const FaultEnv& env, const std::string& dir, canid_t class_bits,
                            std::uint8_t data1, const char* expected_fault) {
  FaultResult r;
  if (!has_interface("vcan0")) {
    r.skipped = kNoVcan;
    return r;
  }
  RigSpec spec = rig_in(dir);
  spec.can_interface = "vcan0";
  spec.feedback_timeout_s = kGuestWatchdogS;
  spec.rt_priority = 0;
  return with_rig(env, spec, [&](FaultRig& rig, FaultResult& res) {
    auto& op = rig.op();
    const std::size_t from = op.history().size();
    op.mark();
    const std::int64_t t0 = clock::realtime_ns();
    if (std::string e = send_error_frame("vcan0", class_bits, data1); !e.empty()) throw std::runtime_error(e);
    const auto fault = op.wait_status([](const msg::Status& s) { return s.state == FAULT; }, 5s);
    watch(op, 300ms);
    if (fault) res.reaction_ms = ms_since(t0, fault->stamp_ns);
    res.measured = format("%s; \"%s\"", state_path(op.history(), from).c_str(),
                          fault ? str(fault->fault_reason).c_str() : "no fault");
    res.pass = fault && str(fault->fault_reason).find(expected_fault) != std::string::npos;
    close_window(rig, from, res);
  });
}

FaultResult can_bus_off(const FaultEnv& env, const std::string& dir) {
  return can_error_frame(env, dir, CAN_ERR_BUSOFF, 0, "bus_off");
}

FaultResult can_error_passive(const FaultEnv& env, const std::string& dir) {
  return can_error_frame(env, dir, CAN_ERR_CRTL, CAN_ERR_CRTL_TX_PASSIVE, "error_passive");
}

// vcan2 of the guest sits behind a plug qdisc that releases nothing and holds 160 bytes (filled by the
// SocketCAN gtest before): every write of the controller fails with ENOBUFS, as on a bus nobody acknowledges.
// The controller must refuse at once and go on cycling, never block in a write.
FaultResult can_tx_queue_full(const FaultEnv& env, const std::string& dir) {
  FaultResult r;
  if (!has_interface("vcan2")) {
    r.skipped =
        "no vcan2 (behind a plug qdisc) on this host: the SocketCAN stage runs this fault inside "
        "user-mode Linux (tests/socketcan/uml_init.sh)";
    return r;
  }
  RigSpec spec = rig_in(dir);
  spec.can_interface = "vcan2";
  spec.feedback_timeout_s = kGuestWatchdogS;
  spec.rt_priority = 0;
  spec.start_robot = false;
  spec.servo = false;
  return with_rig(env, spec, [&](FaultRig& rig, FaultResult& res) {
    auto& op = rig.op();
    const msg::Status before = latest(op);
    watch(op, 1000ms);
    const msg::Status mid = latest(op);
    const auto arm = op.command("arm", 3s);
    const msg::Status& after = latest_after(op, 300ms);
    const std::uint64_t refused = after.bus_errors - before.bus_errors;
    res.measured =
        format("%llu writes refused in %.1f s, %llu cycles run; arm %s: \"%s\"; %s",
               static_cast<unsigned long long>(refused), ms_since(before.stamp_ns, after.stamp_ns) * 1e-3,
               rise(before, after, &msg::Status::robot_commands_sent),
               arm ? (arm->ack_result == ACCEPTED ? "accepted" : "refused") : "unacknowledged",
               arm ? str(arm->ack_reason).c_str() : "", state_name(after.state));
    // Refusing at once: the loop kept its cycles (hundreds a second even in the starved guest), each write
    // failed and counted, and no command went out to a robot that cannot be reached.
    res.pass = mid.bus_errors > before.bus_errors && refused > 100 &&
               after.robot_commands_sent > before.robot_commands_sent + 100 && arm &&
               arm->ack_result == REJECTED;
    res.alive_after = !rig.controld().poll_exit().has_value();
    res.pass = res.pass && res.alive_after;
  });
}

}  // namespace

std::span<const Fault> bus_faults() {
  static constexpr std::array<Fault, 6> faults{{
      {"robot_feedback_loss", "robot", "ildvs-simrobot falls silent (UDP bus)",
       "fault: robot feedback timeout, when the last feedback is older than the 100 ms watchdog", true,
       robot_feedback_loss},
      {"robot_counter_corrupt", "robot", "a feedback counter skipped (UDP bus)", "fault: counter_error", true,
       robot_counter_corrupt},
      {"robot_checksum_corrupt", "robot", "a feedback frame with a wrong CRC (UDP bus)",
       "fault: checksum_error", true, robot_checksum_corrupt},
      {"can_bus_off", "can", "an error frame reporting bus-off on vcan0 (SocketCAN)",
       "fault: bus_off; decelerates within the limits", true, can_bus_off},
      {"can_error_passive", "can", "an error frame reporting TX error-passive on vcan0",
       "fault: error_passive", true, can_error_passive},
      {"can_tx_queue_full", "can",
       "the controller on vcan2, whose full transmit queue refuses every write (ENOBUFS)",
       "every write refused at once and counted (tx_overflow), the loop cycling on, never blocked; arm "
       "refused (no robot feedback); the controller alive",
       true, can_tx_queue_full},
  }};
  return faults;
}

}  // namespace ildvs::tools::fault
