#include "bus/bit_packing.hpp"

namespace ildvs::bus {

void put_bits(std::span<std::uint8_t> data, unsigned start, unsigned length, std::uint64_t value) {
  for (unsigned i = 0; i < length; ++i) {
    const unsigned bit = start + i;
    const auto mask = static_cast<std::uint8_t>(1u << (bit % 8));
    if ((value >> i) & 1u) {
      data[bit / 8] = static_cast<std::uint8_t>(data[bit / 8] | mask);
    } else {
      data[bit / 8] = static_cast<std::uint8_t>(data[bit / 8] & ~mask);
    }
  }
}

std::uint64_t get_bits(std::span<const std::uint8_t> data, unsigned start, unsigned length) {
  std::uint64_t v = 0;
  for (unsigned i = 0; i < length; ++i) {
    const unsigned bit = start + i;
    if ((data[bit / 8] >> (bit % 8)) & 1u) v |= std::uint64_t{1} << i;
  }
  return v;
}

std::int64_t get_signed_bits(std::span<const std::uint8_t> data, unsigned start, unsigned length) {
  const std::uint64_t raw = get_bits(data, start, length);
  const std::uint64_t sign = std::uint64_t{1} << (length - 1);
  return static_cast<std::int64_t>(raw ^ sign) - static_cast<std::int64_t>(sign);
}

}  // namespace ildvs::bus
