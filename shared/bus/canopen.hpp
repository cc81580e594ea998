// CANopen frames (CiA 301) and the cyclic-synchronous-position profile of CiA 402 as ildvs uses them
// (docs/design.md §4.2): NMT (0x000), SYNC (0x080, with a counter), RPDO1 0x200+node (controlword, target
// position 0x607A), TPDO1 0x180+node (statusword, position actual 0x6064), heartbeat 0x700+node, EMCY
// 0x080+node. The drives' PDO mapping is assumed to be configured to this layout (config/ildvs.dbc documents
// it). Pure codecs: no I/O, no allocation.
#pragma once

#include <cstdint>
#include <optional>

#include "bus/can_frame.hpp"

namespace ildvs::bus::canopen {

inline constexpr std::uint32_t kNmtId = 0x000;
inline constexpr std::uint32_t kSyncId = 0x080;
inline constexpr std::uint32_t kEmcyBase = 0x080;
inline constexpr std::uint32_t kTpdo1Base = 0x180;
inline constexpr std::uint32_t kRpdo1Base = 0x200;
inline constexpr std::uint32_t kHeartbeatBase = 0x700;
inline constexpr std::uint8_t kSyncCounterMax = 240;  // the counter runs 1..240 (CiA 301 object 0x1019)
inline constexpr std::uint8_t kMaxNodeId = 127;

enum class NmtCommand : std::uint8_t {
  start = 0x01,
  stop = 0x02,
  enter_pre_operational = 0x80,
  reset_node = 0x81,
  reset_communication = 0x82,
};

// Heartbeat states (CiA 301).
enum class NmtState : std::uint8_t {
  boot_up = 0x00,
  stopped = 0x04,
  operational = 0x05,
  pre_operational = 0x7F
};

// CiA 402 power-drive-system states, decoded from the statusword.
enum class DriveState : std::uint8_t {
  not_ready_to_switch_on,
  switch_on_disabled,
  ready_to_switch_on,
  switched_on,
  operation_enabled,
  quick_stop_active,
  fault_reaction_active,
  fault,
};

inline constexpr std::uint16_t kControlShutdown = 0x0006;
inline constexpr std::uint16_t kControlSwitchOn = 0x0007;
inline constexpr std::uint16_t kControlEnableOperation = 0x000F;
inline constexpr std::uint16_t kControlDisableVoltage = 0x0000;
inline constexpr std::uint16_t kControlFaultReset = 0x0080;

// Statuswords a drive reports in each state (the bits of CiA 402 table 30 that define the state).
inline constexpr std::uint16_t kStatusSwitchOnDisabled = 0x0040;
inline constexpr std::uint16_t kStatusReadyToSwitchOn = 0x0021;
inline constexpr std::uint16_t kStatusSwitchedOn = 0x0023;
inline constexpr std::uint16_t kStatusOperationEnabled = 0x0027;
inline constexpr std::uint16_t kStatusFault = 0x0008;
inline constexpr std::uint16_t kStatusVoltageEnabled = 0x0010;

DriveState drive_state(std::uint16_t statusword);
const char* to_string(DriveState s);
// The controlword that moves a drive one step towards operation enabled (fault: none; a fault is only cleared
// by an explicit fault reset).
std::uint16_t controlword_towards_enabled(DriveState s);

struct Rpdo1 {
  std::uint16_t controlword = 0;
  std::int32_t target_position = 0;  // 0x607A, encoder counts
};
struct Tpdo1 {
  std::uint16_t statusword = 0;
  std::int32_t position_actual = 0;  // 0x6064, encoder counts
};
struct Emergency {
  std::uint8_t node = 0;
  std::uint16_t error_code = 0;     // 0x0000: error reset / no error
  std::uint8_t error_register = 0;  // object 0x1001
  std::array<std::uint8_t, 5> manufacturer{};
};

// Encoders. `fd` selects a CAN FD frame (with bit-rate switch) carrying the same payload.
CanFrame encode_nmt(NmtCommand command, std::uint8_t node /* 0: all nodes */);
CanFrame encode_sync(std::uint8_t counter /* 1..240, 0: no counter byte */);
CanFrame encode_heartbeat(std::uint8_t node, NmtState state);
CanFrame encode_rpdo1(std::uint8_t node, const Rpdo1& pdo, bool fd);
CanFrame encode_tpdo1(std::uint8_t node, const Tpdo1& pdo, bool fd);
CanFrame encode_emergency(const Emergency& e);

// Decoders: nullopt when the identifier or length does not match the frame type.
std::optional<NmtCommand> decode_nmt(const CanFrame& f, std::uint8_t node);  // addressed to `node` or all
std::optional<std::uint8_t> decode_sync(const CanFrame& f);                  // the counter (0 if none)
std::optional<NmtState> decode_heartbeat(const CanFrame& f, std::uint8_t node);
std::optional<Rpdo1> decode_rpdo1(const CanFrame& f, std::uint8_t node);
std::optional<Tpdo1> decode_tpdo1(const CanFrame& f, std::uint8_t node);
std::optional<Emergency> decode_emergency(const CanFrame& f);  // any node 1..127

// The next SYNC counter value after `c` (1..240, wrapping).
constexpr std::uint8_t next_sync_counter(std::uint8_t c) {
  return c >= kSyncCounterMax ? std::uint8_t{1} : static_cast<std::uint8_t>(c + 1);
}

}  // namespace ildvs::bus::canopen
