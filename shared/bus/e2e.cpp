#include "bus/e2e.hpp"

namespace ildvs::bus {

std::uint8_t crc8_j1850_update(std::uint8_t crc, std::span<const std::uint8_t> bytes) {
  for (const std::uint8_t b : bytes) {
    crc = static_cast<std::uint8_t>(crc ^ b);
    for (int i = 0; i < 8; ++i) {
      crc = static_cast<std::uint8_t>((crc & 0x80u) ? (crc << 1) ^ 0x1Du : crc << 1);
    }
  }
  return crc;
}

std::uint8_t crc8_j1850(std::span<const std::uint8_t> bytes) {
  return static_cast<std::uint8_t>(crc8_j1850_update(0xFF, bytes) ^ 0xFFu);
}

std::uint8_t e2e_crc(const CanFrame& frame) {
  const std::uint8_t id[2] = {static_cast<std::uint8_t>(frame.id & 0xFFu),
                              static_cast<std::uint8_t>((frame.id >> 8) & 0xFFu)};
  std::uint8_t crc = crc8_j1850_update(0xFF, id);
  if (frame.len > 1) crc = crc8_j1850_update(crc, frame.payload().subspan(1));
  return static_cast<std::uint8_t>(crc ^ 0xFFu);
}

void e2e_protect(CanFrame& frame, std::uint8_t counter) {
  frame.data[1] = static_cast<std::uint8_t>((frame.data[1] & 0xF0u) | (counter & 0x0Fu));
  frame.data[0] = e2e_crc(frame);
}

bool e2e_crc_ok(const CanFrame& frame) {
  return frame.len >= 2 && frame.data[0] == e2e_crc(frame);
}

std::uint8_t e2e_counter(const CanFrame& frame) {
  return static_cast<std::uint8_t>(frame.data[1] & 0x0Fu);
}

CounterCheck::Result CounterCheck::check(std::uint8_t value, std::uint8_t modulus) {
  missed_ = 0;
  if (!have_last_) {
    have_last_ = true;
    last_ = value;
    return Result::first;
  }
  const auto expected = static_cast<std::uint8_t>((last_ + 1) % modulus);
  const std::uint8_t previous = last_;
  last_ = value;
  if (value == expected) return Result::in_sequence;
  if (value == previous) return Result::repeated;
  missed_ = static_cast<std::uint8_t>((value + modulus - expected) % modulus);
  return Result::skipped;
}

}  // namespace ildvs::bus
