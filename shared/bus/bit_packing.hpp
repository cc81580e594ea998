// Little-endian ("Intel", DBC byte order 1) bit fields in a frame payload: the one implementation both
// protocol codecs and the DBC decoder use. Bit 0 is the least significant bit of byte 0, as in a DBC `SG_ ...
// : start|len@1`.
#pragma once

#include <cstdint>
#include <span>

namespace ildvs::bus {

// Writes the low `length` bits of `value` at [start, start + length). Bits outside the field are kept.
void put_bits(std::span<std::uint8_t> data, unsigned start, unsigned length, std::uint64_t value);
// Reads an unsigned field.
std::uint64_t get_bits(std::span<const std::uint8_t> data, unsigned start, unsigned length);
// Reads a two's-complement signed field.
std::int64_t get_signed_bits(std::span<const std::uint8_t> data, unsigned start, unsigned length);

// The range a signed field of `length` bits can hold.
constexpr std::int64_t signed_field_max(unsigned length) {
  return (std::int64_t{1} << (length - 1)) - 1;
}
constexpr std::int64_t signed_field_min(unsigned length) {
  return -(std::int64_t{1} << (length - 1));
}

}  // namespace ildvs::bus
