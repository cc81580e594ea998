// FrameTransport over SocketCAN (CAN_RAW): non-blocking socket bound to one interface, CAN FD frames when
// asked (the interface must have the CAN FD MTU), kernel receive filters for the ids the role needs, error
// frames subscribed with CAN_RAW_ERR_FILTER, kernel reception timestamps and drop counts.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "bus/bus_settings.hpp"
#include "bus/socket_transport.hpp"

namespace ildvs::bus {

struct SocketCanOptions {
  std::string interface = "vcan0";
  bool fd = false;
  std::vector<IdFilter> filters;    // empty: receive every data frame
  std::uint32_t error_classes = 0;  // CAN_ERR_* classes to receive as error frames (0: none)
  int receive_buffer_bytes = 1 << 20;
  bool receive_own = false;  // CAN_RAW_RECV_OWN_MSGS (tests that check what went out)
};

class SocketCanTransport final : public SocketTransport {
 public:
  // Throws std::runtime_error naming the interface and the system error (no such device, not CAN FD capable,
  // no AF_CAN in this kernel).
  explicit SocketCanTransport(const SocketCanOptions& options);

  TxResult send(const CanFrame& frame) noexcept override;
  RxResult receive(CanFrame& out) noexcept override;
  bool fd_capable() const noexcept override { return fd_; }
  int native_handle() const noexcept { return socket_; }

 private:
  bool fd_ = false;
};

}  // namespace ildvs::bus
