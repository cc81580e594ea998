// Names of the BusFault bits for logs, status text and command-line options ("bus_off", "counter_error",
// ...).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace ildvs::bus {

// "bus_off|error_passive", or "none".
std::string fault_names(std::uint32_t faults);
// The name of one bit, "unknown" for a bit without one. Allocation-free, for the RT thread's fault texts.
std::string_view fault_name(std::uint32_t bit) noexcept;
// The bit of one name; nullopt for an unknown name.
std::optional<std::uint32_t> fault_bit(std::string_view name);
// Every name, comma separated (for --help and error messages).
std::string all_fault_names();

}  // namespace ildvs::bus
