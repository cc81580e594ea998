// End-to-end protection of the pose-mode frames (after AUTOSAR E2E profile 1): byte 0 is a CRC-8 (SAE J1850:
// polynomial 0x1D, initial 0xFF, final XOR 0xFF) over the frame identifier and payload bytes 1..len-1, and
// the low nibble of byte 1 is a rolling counter 0..15 that advances by one per cycle. The CAN CRC protects a
// frame on the wire; this protects it end to end (a stuck gateway, a stale buffer, a frame from the wrong
// cycle).
#pragma once

#include <cstdint>
#include <span>

#include "bus/can_frame.hpp"

namespace ildvs::bus {

// CRC-8 SAE J1850 over `bytes` (the check value of "123456789" is 0x4B). The update step runs the register
// without the final XOR, so a CRC over several pieces is update(update(0xFF, a), b) ^ 0xFF.
std::uint8_t crc8_j1850_update(std::uint8_t crc, std::span<const std::uint8_t> bytes);
std::uint8_t crc8_j1850(std::span<const std::uint8_t> bytes);
// The frame's E2E CRC: the identifier (two bytes, little endian) then payload bytes 1..len-1.
std::uint8_t e2e_crc(const CanFrame& frame);
// Writes counter (low nibble of byte 1) then the CRC into byte 0. Call after the payload is complete.
void e2e_protect(CanFrame& frame, std::uint8_t counter);
bool e2e_crc_ok(const CanFrame& frame);
std::uint8_t e2e_counter(const CanFrame& frame);

// Receiver side of a rolling counter: the first value after construction or reset() is accepted as is.
class CounterCheck {
 public:
  enum class Result : std::uint8_t { first, in_sequence, repeated, skipped };
  // `value` is 0..modulus-1. skipped reports how many values were missed in `missed()`.
  Result check(std::uint8_t value, std::uint8_t modulus = 16);
  void reset() { have_last_ = false; }
  std::uint8_t missed() const { return missed_; }

 private:
  bool have_last_ = false;
  std::uint8_t last_ = 0;
  std::uint8_t missed_ = 0;
};

}  // namespace ildvs::bus
