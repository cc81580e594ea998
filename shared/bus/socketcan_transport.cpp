#include "bus/socketcan_transport.hpp"

#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "bus/socket_receive.hpp"

namespace ildvs::bus {
namespace {

[[noreturn]] void fail(const std::string& interface, const std::string& what, int err) {
  throw std::runtime_error("socketcan " + interface + ": " + what + ": " + std::strerror(err));
}

}  // namespace

SocketCanTransport::SocketCanTransport(const SocketCanOptions& o) : fd_(o.fd) {
  if (o.interface.empty() || o.interface.size() >= IFNAMSIZ) {
    throw std::runtime_error("socketcan: interface name '" + o.interface + "' is empty or too long");
  }
  socket_ = socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (socket_ < 0) {
    fail(o.interface, "cannot open a CAN_RAW socket (no SocketCAN in this kernel? use backend: udp)", errno);
  }
  // From here on a throw closes the socket (~SocketTransport).
  ifreq ifr{};
  std::strncpy(ifr.ifr_name, o.interface.c_str(), IFNAMSIZ - 1);
  if (ioctl(socket_, SIOCGIFINDEX, &ifr) < 0) fail(o.interface, "no such CAN interface", errno);
  const int index = ifr.ifr_ifindex;
  if (o.fd) {
    if (ioctl(socket_, SIOCGIFMTU, &ifr) < 0) fail(o.interface, "cannot read the MTU", errno);
    if (ifr.ifr_mtu != CANFD_MTU) {
      throw std::runtime_error(
          "socketcan " + o.interface + ": can_fd is set but the interface is not CAN FD " + "capable (MTU " +
          std::to_string(ifr.ifr_mtu) + ", CAN FD needs " + std::to_string(CANFD_MTU) + ")");
    }
    const int on = 1;
    if (setsockopt(socket_, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof on) < 0) {
      fail(o.interface, "cannot enable CAN FD frames", errno);
    }
  }
  if (!o.filters.empty()) {
    std::vector<can_filter> k;
    for (const auto& f : o.filters) {
      // The flag bits in the mask keep extended and remote frames out: the protocols use neither.
      k.push_back({f.id, f.mask | CAN_EFF_FLAG | CAN_RTR_FLAG});
    }
    if (setsockopt(socket_, SOL_CAN_RAW, CAN_RAW_FILTER, k.data(),
                   static_cast<socklen_t>(k.size() * sizeof(can_filter))) < 0) {
      fail(o.interface, "cannot set receive filters", errno);
    }
  }
  const can_err_mask_t err = o.error_classes;
  if (setsockopt(socket_, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err, sizeof err) < 0) {
    fail(o.interface, "cannot subscribe to error frames", errno);
  }
  const int own = o.receive_own ? 1 : 0;
  if (setsockopt(socket_, SOL_CAN_RAW, CAN_RAW_RECV_OWN_MSGS, &own, sizeof own) < 0) {
    fail(o.interface, "cannot set CAN_RAW_RECV_OWN_MSGS", errno);
  }
  set_receive_buffer(o.receive_buffer_bytes);
  if (!detail::enable_receive_metadata(socket_)) fail(o.interface, "cannot enable timestamps", errno);
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = index;
  if (bind(socket_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0) {
    fail(o.interface, "cannot bind", errno);
  }
}

TxResult SocketCanTransport::send(const CanFrame& f) noexcept {
  canfd_frame k{};
  k.can_id = f.id | (f.extended ? CAN_EFF_FLAG : 0u) | (f.error ? CAN_ERR_FLAG : 0u);
  k.len = f.len;
  std::size_t size = CAN_MTU;
  if (f.fd) {
    if (!fd_ || f.len > CANFD_MAX_DLEN || !valid_fd_length(f.len)) return TxResult::error;
    k.flags = f.brs ? CANFD_BRS : 0;
    size = CANFD_MTU;
  } else if (f.len > CAN_MAX_DLEN) {
    return TxResult::error;
  }
  std::memcpy(k.data, f.data.data(), f.len);
  const ssize_t n = write(socket_, &k, size);
  if (n == static_cast<ssize_t>(size)) return TxResult::sent;
  if (n < 0 && (errno == ENOBUFS || errno == EAGAIN)) return TxResult::queue_full;
  return TxResult::error;
}

RxResult SocketCanTransport::receive(CanFrame& out) noexcept {
  canfd_frame k{};
  const detail::Received r = detail::receive_with_metadata(socket_, &k, sizeof k, stamps_);
  if (r.bytes < 0) return (errno == EAGAIN || errno == EWOULDBLOCK) ? RxResult::empty : RxResult::error;
  if (r.has_drops) drops_ = r.drops;
  if (r.bytes != CAN_MTU && r.bytes != CANFD_MTU) return RxResult::error;
  out = CanFrame{};
  out.fd = r.bytes == CANFD_MTU;
  out.brs = out.fd && (k.flags & CANFD_BRS);
  out.error = (k.can_id & CAN_ERR_FLAG) != 0;
  out.extended = !out.error && (k.can_id & CAN_EFF_FLAG) != 0;
  out.id = k.can_id & (out.error ? CAN_ERR_MASK : (out.extended ? CAN_EFF_MASK : CAN_SFF_MASK));
  const std::uint8_t max_len = out.fd ? CANFD_MAX_DLEN : CAN_MAX_DLEN;
  out.len = k.len > max_len ? max_len : k.len;
  std::memcpy(out.data.data(), k.data, out.len);
  out.stamp_ns = r.stamp_ns;
  return RxResult::frame;
}

}  // namespace ildvs::bus
