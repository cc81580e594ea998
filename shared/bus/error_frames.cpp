#include "bus/error_frames.hpp"

#include <linux/can/error.h>

#include "bus/robot_bus.hpp"

namespace ildvs::bus {

std::uint32_t subscribed_error_classes() {
  return CAN_ERR_TX_TIMEOUT | CAN_ERR_CRTL | CAN_ERR_PROT | CAN_ERR_TRX | CAN_ERR_ACK | CAN_ERR_BUSOFF |
         CAN_ERR_BUSERROR | CAN_ERR_RESTARTED;
}

std::uint32_t faults_from_error_frame(const CanFrame& f) {
  if (!f.error) return bus_fault_none;
  std::uint32_t faults = bus_fault_none;
  if (f.id & CAN_ERR_BUSOFF) faults |= bus_fault_bus_off;
  if ((f.id & CAN_ERR_CRTL) && f.len >= 2) {
    const std::uint8_t c = f.data[1];
    if (c & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE)) faults |= bus_fault_error_passive;
    if (c & (CAN_ERR_CRTL_RX_OVERFLOW | CAN_ERR_CRTL_TX_OVERFLOW)) faults |= bus_fault_io_error;
  }
  if (f.id & CAN_ERR_TX_TIMEOUT) faults |= bus_fault_io_error;
  return faults;
}

CanFrame make_error_frame(std::uint32_t error_class, std::uint8_t controller_status) {
  CanFrame f;
  f.error = true;
  f.id = error_class;
  f.len = CAN_ERR_DLC;
  f.data[1] = controller_status;
  return f;
}

}  // namespace ildvs::bus
