// Random wire samples for round-trip tests: every field filled with random bits valid for its kind.
#pragma once

#include <cmath>
#include <cstring>
#include <random>

#include "dds/layout.hpp"

namespace ildvs::test {

using dds::FieldKind;
using dds::StructLayout;

// Fills every field of a sample with random bits that are valid for its kind (bools 0/1, strings
// NUL-terminated).
inline void randomize(const StructLayout& layout, void* sample, std::mt19937_64& rng) {
  auto* base = static_cast<unsigned char*>(sample);
  std::memset(base, 0, layout.size);
  for (const auto& f : layout.fields) {
    for (std::size_t i = 0; i < f.count; ++i) {
      switch (f.kind) {
        case FieldKind::boolean:
          base[f.offset + i] = rng() & 1;
          break;
        case FieldKind::uint8:
          base[f.offset + i] = static_cast<unsigned char>(rng());
          break;
        case FieldKind::int32:
        case FieldKind::uint32: {
          const auto v = static_cast<std::uint32_t>(rng());
          std::memcpy(base + f.offset + 4 * i, &v, 4);
          break;
        }
        case FieldKind::int64:
        case FieldKind::uint64: {
          const auto v = rng();
          std::memcpy(base + f.offset + 8 * i, &v, 8);
          break;
        }
        case FieldKind::float64: {
          double v;
          do {
            const auto bits = rng();
            std::memcpy(&v, &bits, 8);
          } while (std::isnan(v));  // random NaN payloads do not survive; NaN itself is tested below
          std::memcpy(base + f.offset + 8 * i, &v, 8);
          break;
        }
        case FieldKind::string: {
          const std::size_t n = rng() % (f.string_bound + 1);
          for (std::size_t k = 0; k < n; ++k)
            base[f.offset + k] = static_cast<unsigned char>(' ' + rng() % 95);
          break;
        }
        case FieldKind::nested:
          randomize(*f.nested, base + f.offset, rng);
          break;
      }
    }
  }
}

}  // namespace ildvs::test
