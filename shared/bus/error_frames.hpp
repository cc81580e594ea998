// What a SocketCAN error frame (CAN_ERR_FLAG, subscribed with CAN_RAW_ERR_FILTER) means for the robot bus:
// the fault bits it raises. Warnings and single protocol errors are only counted; bus-off and error-passive
// are faults (docs/design.md §4.2), as is a controller overflow, which loses frames.
#pragma once

#include <cstdint>

#include "bus/can_frame.hpp"

namespace ildvs::bus {

// The error classes the bus subscribes to (the CAN_RAW_ERR_FILTER mask).
std::uint32_t subscribed_error_classes();

// BusFault bits raised by an error frame (`frame.error` set, `frame.id` the error class bits). 0 for a frame
// that is only worth counting.
std::uint32_t faults_from_error_frame(const CanFrame& frame);

// An error frame as a transport would deliver it, for tests and fault injection: class bits and the
// controller status byte (data[1]).
CanFrame make_error_frame(std::uint32_t error_class, std::uint8_t controller_status = 0);

}  // namespace ildvs::bus
