#include "bus/fault_names.hpp"

#include <array>
#include <utility>

#include "bus/robot_bus.hpp"

namespace ildvs::bus {
namespace {

constexpr std::array<std::pair<std::uint32_t, std::string_view>, 10> kNames{{
    {bus_fault_bus_off, "bus_off"},
    {bus_fault_error_passive, "error_passive"},
    {bus_fault_tx_overflow, "tx_overflow"},
    {bus_fault_counter_error, "counter_error"},
    {bus_fault_checksum_error, "checksum_error"},
    {bus_fault_robot_emergency, "robot_emergency"},
    {bus_fault_heartbeat_lost, "heartbeat_lost"},
    {bus_fault_io_error, "io_error"},
    {bus_fault_feedback_timeout, "feedback_timeout"},
    {bus_fault_command_rejected, "command_rejected"},
}};

}  // namespace

std::string fault_names(std::uint32_t faults) {
  std::string s;
  for (const auto& [bit, name] : kNames) {
    if (faults & bit) s += (s.empty() ? "" : "|") + std::string(name);
  }
  return s.empty() ? "none" : s;
}

std::string_view fault_name(std::uint32_t bit) noexcept {
  for (const auto& [b, name] : kNames) {
    if (b == bit) return name;
  }
  return "unknown";
}

std::optional<std::uint32_t> fault_bit(std::string_view name) {
  for (const auto& [bit, n] : kNames) {
    if (n == name) return bit;
  }
  return std::nullopt;
}

std::string all_fault_names() {
  std::string s;
  for (const auto& [bit, name] : kNames)
    s += (s.empty() ? "" : ", ") + std::string(name);
  return s;
}

}  // namespace ildvs::bus
