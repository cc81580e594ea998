#include "bus/emcy.hpp"

#include <array>
#include <utility>

namespace ildvs::bus::canopen {
namespace {

constexpr std::array<std::pair<std::uint16_t, std::string_view>, 22> kKnown{{
    {0x0000, "error reset or no error"},
    {0x1000, "generic error"},
    {0x2310, "continuous over-current"},
    {0x2320, "short circuit at outputs"},
    {0x3210, "DC link over-voltage"},
    {0x3220, "DC link under-voltage"},
    {0x4210, "excess temperature device"},
    {0x4310, "excess temperature drive"},
    {0x5113, "supply low voltage"},
    {0x5530, "EEPROM / data storage error"},
    {0x6010, "software reset (watchdog)"},
    {0x7121, "motor blocked"},
    {0x7305, "incremental sensor 1 fault"},
    {0x8110, "CAN overrun (objects lost)"},
    {0x8120, "CAN in error passive mode"},
    {0x8130, "life guard or heartbeat error"},
    {0x8140, "recovered from bus off"},
    {0x8210, "PDO not processed due to length error"},
    {0x8611, "following error"},
    {0x8612, "reference limit"},
    {0x9000, "external error"},
    {0xFF00, "device specific"},
}};

}  // namespace

std::string_view describe_emergency(std::uint16_t code) {
  for (const auto& [c, text] : kKnown) {
    if (c == code) return text;
  }
  // CiA 301 table 21: the high byte (or nibble) gives the class.
  switch (code >> 8) {
    case 0x00:
      return "error reset or no error";
    case 0x10:
      return "generic error";
    case 0x81:
      return "communication error";
    case 0x82:
      return "protocol error";
    case 0xF0:
      return "additional functions";
    case 0xFF:
      return "device specific";
    default:
      break;
  }
  switch (code >> 12) {
    case 0x2:
      return "current error";
    case 0x3:
      return "voltage error";
    case 0x4:
      return "temperature error";
    case 0x5:
      return "device hardware error";
    case 0x6:
      return "device software error";
    case 0x7:
      return "additional modules error";
    case 0x8:
      return "monitoring error";
    case 0x9:
      return "external error";
    default:
      return "unknown error class";
  }
}

}  // namespace ildvs::bus::canopen
