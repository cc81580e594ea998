#include "bus/make_robot_bus.hpp"

#include <stdexcept>

#include "bus/error_frames.hpp"
#include "bus/joint_bus.hpp"
#include "bus/pose_bus.hpp"
#include "bus/socketcan_transport.hpp"
#include "bus/udp_transport.hpp"

namespace ildvs::bus {
namespace {

// An engine with the transport it runs on.
class OwningBus final : public RobotBus {
 public:
  OwningBus(std::unique_ptr<FrameTransport> transport, const BusSettings& s)
      : transport_(std::move(transport)) {
    if (s.protocol == Protocol::joint) {
      engine_ = std::make_unique<JointBus>(*transport_, s);
    } else {
      engine_ = std::make_unique<PoseBus>(*transport_, s);
    }
  }
  bool send(const RobotCommand& c) noexcept override { return engine_->send(c); }
  bool poll(RobotFeedback& out) noexcept override { return engine_->poll(out); }
  BusHealth health() const noexcept override { return engine_->health(); }
  void reset() noexcept override { engine_->reset(); }

 private:
  std::unique_ptr<FrameTransport> transport_;  // declared first: destroyed after the engine that uses it
  std::unique_ptr<RobotBus> engine_;
};

}  // namespace

std::unique_ptr<FrameTransport> make_frame_transport(const BusSettings& s, Role role) {
  if (s.transport.kind == TransportKind::udp) {
    UdpOptions o;
    o.local_port = role == Role::controller ? s.transport.udp_local_port : s.transport.udp_peer_port;
    o.peer_port = role == Role::controller ? s.transport.udp_peer_port : s.transport.udp_local_port;
    o.filters = receive_filters(s, role);
    o.receive_errors = role == Role::controller;
    o.receive_buffer_bytes = s.transport.receive_buffer_bytes;
    return std::make_unique<UdpTransport>(o);
  }
  SocketCanOptions o;
  o.interface = s.transport.interface;
  o.fd = s.can_fd;
  o.filters = receive_filters(s, role);
  o.error_classes = role == Role::controller ? subscribed_error_classes() : 0;
  o.receive_buffer_bytes = s.transport.receive_buffer_bytes;
  return std::make_unique<SocketCanTransport>(o);
}

std::unique_ptr<RobotBus> make_robot_bus(const BusSettings& s) {
  const std::string problem = check_settings(s);
  if (!problem.empty()) throw std::invalid_argument(problem);
  return std::make_unique<OwningBus>(make_frame_transport(s, Role::controller), s);
}

}  // namespace ildvs::bus
