#include "bus/canopen.hpp"

#include "bus/bit_packing.hpp"
#include "names/enum_names.hpp"

namespace ildvs::bus::canopen {
namespace {

void put_u16(CanFrame& f, unsigned byte, std::uint16_t v) {
  put_bits(f.data, byte * 8, 16, v);
}
void put_i32(CanFrame& f, unsigned byte, std::int32_t v) {
  put_bits(f.data, byte * 8, 32, static_cast<std::uint32_t>(v));
}
std::uint16_t get_u16(const CanFrame& f, unsigned byte) {
  return static_cast<std::uint16_t>(get_bits(f.data, byte * 8, 16));
}
std::int32_t get_i32(const CanFrame& f, unsigned byte) {
  return static_cast<std::int32_t>(get_signed_bits(f.data, byte * 8, 32));
}
bool plain(const CanFrame& f) {
  return !f.error && !f.extended;
}

}  // namespace

DriveState drive_state(std::uint16_t sw) {
  if ((sw & 0x4Fu) == 0x00u) return DriveState::not_ready_to_switch_on;
  if ((sw & 0x4Fu) == 0x40u) return DriveState::switch_on_disabled;
  if ((sw & 0x6Fu) == 0x21u) return DriveState::ready_to_switch_on;
  if ((sw & 0x6Fu) == 0x23u) return DriveState::switched_on;
  if ((sw & 0x6Fu) == 0x27u) return DriveState::operation_enabled;
  if ((sw & 0x6Fu) == 0x07u) return DriveState::quick_stop_active;
  if ((sw & 0x4Fu) == 0x0Fu) return DriveState::fault_reaction_active;
  if ((sw & 0x4Fu) == 0x08u) return DriveState::fault;
  return DriveState::not_ready_to_switch_on;
}

constexpr names::EnumName<DriveState> drive_state_names[] = {
    {DriveState::not_ready_to_switch_on, "not ready to switch on"},
    {DriveState::switch_on_disabled, "switch on disabled"},
    {DriveState::ready_to_switch_on, "ready to switch on"},
    {DriveState::switched_on, "switched on"},
    {DriveState::operation_enabled, "operation enabled"},
    {DriveState::quick_stop_active, "quick stop active"},
    {DriveState::fault_reaction_active, "fault reaction active"},
    {DriveState::fault, "fault"}};
static_assert(names::enum_names_complete(drive_state_names, DriveState::fault));

const char* to_string(DriveState s) {
  return names::enum_name(drive_state_names, s).data();
}

std::uint16_t controlword_towards_enabled(DriveState s) {
  switch (s) {
    case DriveState::switch_on_disabled:
      return kControlShutdown;
    case DriveState::ready_to_switch_on:
      return kControlSwitchOn;
    case DriveState::switched_on:
    case DriveState::operation_enabled:
      return kControlEnableOperation;
    case DriveState::quick_stop_active:
      return kControlDisableVoltage;
    case DriveState::not_ready_to_switch_on:
    case DriveState::fault_reaction_active:
    case DriveState::fault:
      return kControlDisableVoltage;
  }
  return kControlDisableVoltage;
}

CanFrame encode_nmt(NmtCommand command, std::uint8_t node) {
  CanFrame f = blank_frame(kNmtId, 2);
  f.data[0] = static_cast<std::uint8_t>(command);
  f.data[1] = node;
  return f;
}

CanFrame encode_sync(std::uint8_t counter) {
  CanFrame f = blank_frame(kSyncId, counter == 0 ? 0 : 1);
  f.data[0] = counter;
  return f;
}

CanFrame encode_heartbeat(std::uint8_t node, NmtState state) {
  CanFrame f = blank_frame(kHeartbeatBase + node, 1);
  f.data[0] = static_cast<std::uint8_t>(state);
  return f;
}

CanFrame encode_rpdo1(std::uint8_t node, const Rpdo1& pdo, bool fd) {
  CanFrame f = blank_frame(kRpdo1Base + node, 6, fd);
  put_u16(f, 0, pdo.controlword);
  put_i32(f, 2, pdo.target_position);
  return f;
}

CanFrame encode_tpdo1(std::uint8_t node, const Tpdo1& pdo, bool fd) {
  CanFrame f = blank_frame(kTpdo1Base + node, 6, fd);
  put_u16(f, 0, pdo.statusword);
  put_i32(f, 2, pdo.position_actual);
  return f;
}

CanFrame encode_emergency(const Emergency& e) {
  CanFrame f = blank_frame(kEmcyBase + e.node, 8);
  put_u16(f, 0, e.error_code);
  f.data[2] = e.error_register;
  for (std::size_t i = 0; i < e.manufacturer.size(); ++i)
    f.data[3 + i] = e.manufacturer[i];
  return f;
}

std::optional<NmtCommand> decode_nmt(const CanFrame& f, std::uint8_t node) {
  if (!plain(f) || f.id != kNmtId || f.len != 2) return std::nullopt;
  if (f.data[1] != 0 && f.data[1] != node) return std::nullopt;
  switch (f.data[0]) {
    case 0x01:
    case 0x02:
    case 0x80:
    case 0x81:
    case 0x82:
      return static_cast<NmtCommand>(f.data[0]);
    default:
      return std::nullopt;
  }
}

std::optional<std::uint8_t> decode_sync(const CanFrame& f) {
  if (!plain(f) || f.id != kSyncId || f.len > 1) return std::nullopt;
  return f.len == 1 ? f.data[0] : std::uint8_t{0};
}

std::optional<NmtState> decode_heartbeat(const CanFrame& f, std::uint8_t node) {
  if (!plain(f) || f.id != kHeartbeatBase + node || f.len != 1) return std::nullopt;
  const std::uint8_t s = f.data[0] & 0x7Fu;  // bit 7 is the toggle bit of node guarding
  switch (s) {
    case 0x00:
    case 0x04:
    case 0x05:
    case 0x7F:
      return static_cast<NmtState>(s);
    default:
      return std::nullopt;
  }
}

std::optional<Rpdo1> decode_rpdo1(const CanFrame& f, std::uint8_t node) {
  if (!plain(f) || f.id != kRpdo1Base + node || f.len < 6) return std::nullopt;
  return Rpdo1{get_u16(f, 0), get_i32(f, 2)};
}

std::optional<Tpdo1> decode_tpdo1(const CanFrame& f, std::uint8_t node) {
  if (!plain(f) || f.id != kTpdo1Base + node || f.len < 6) return std::nullopt;
  return Tpdo1{get_u16(f, 0), get_i32(f, 2)};
}

std::optional<Emergency> decode_emergency(const CanFrame& f) {
  if (!plain(f) || f.id <= kEmcyBase || f.id > kEmcyBase + kMaxNodeId || f.len != 8) return std::nullopt;
  Emergency e;
  e.node = static_cast<std::uint8_t>(f.id - kEmcyBase);
  e.error_code = get_u16(f, 0);
  e.error_register = f.data[2];
  for (std::size_t i = 0; i < e.manufacturer.size(); ++i)
    e.manufacturer[i] = f.data[3 + i];
  return e;
}

}  // namespace ildvs::bus::canopen
