// Meaning of CANopen emergency (EMCY) error codes: CiA 301's classes and the CiA 402 drive codes a servo
// drive reports most, so a fault reason can say "0x2310 continuous over-current" instead of a number.
#pragma once

#include <cstdint>
#include <string_view>

namespace ildvs::bus::canopen {

// A static string (never allocates): the specific meaning when the code is a known one, else its class
// ("current", "voltage", ...). 0x0000 is "error reset or no error".
std::string_view describe_emergency(std::uint16_t error_code);

// True when the code reports an error (anything but 0x0000, error reset).
constexpr bool emergency_is_error(std::uint16_t error_code) {
  return error_code != 0x0000;
}

}  // namespace ildvs::bus::canopen
