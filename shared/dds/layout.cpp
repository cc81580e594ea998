#include "dds/layout.hpp"

#include <array>
#include <cstdint>
#include <type_traits>

#include "dds/msgs.hpp"

namespace ildvs::dds {
namespace {

template <typename E>
constexpr FieldKind kind_of() {
  if constexpr (std::is_same_v<E, bool>) return FieldKind::boolean;
  if constexpr (std::is_same_v<E, std::uint8_t>) return FieldKind::uint8;
  if constexpr (std::is_same_v<E, std::int32_t>) return FieldKind::int32;
  if constexpr (std::is_same_v<E, std::uint32_t>) return FieldKind::uint32;
  if constexpr (std::is_same_v<E, std::int64_t>) return FieldKind::int64;
  if constexpr (std::is_same_v<E, std::uint64_t>) return FieldKind::uint64;
  if constexpr (std::is_same_v<E, double>) return FieldKind::float64;
  if constexpr (std::is_same_v<E, msg::TimingStats>) return FieldKind::nested;
}

template <typename M>
FieldLayout field(std::string_view name, std::size_t offset) {
  FieldLayout f{name, FieldKind::boolean, offset};
  using E = std::remove_extent_t<M>;
  if constexpr (std::is_array_v<M> && std::is_same_v<E, char>) {
    f.kind = FieldKind::string;
    f.string_bound = std::extent_v<M> - 1;
  } else {
    static_assert(std::is_same_v<decltype(kind_of<E>()), FieldKind>);
    f.kind = kind_of<E>();
    if constexpr (std::is_array_v<M>) {
      f.count = std::extent_v<M>;
      f.is_array = true;
    }
    if constexpr (std::is_same_v<E, msg::TimingStats>) f.nested = &timing_stats_layout();
  }
  return f;
}

#define ILDVS_FIELD(S, m) field<decltype(S::m)>(#m, offsetof(S, m))

}  // namespace

const FieldLayout* StructLayout::find(std::string_view field_name) const {
  for (const auto& f : fields) {
    if (f.name == field_name) return &f;
  }
  return nullptr;
}

const StructLayout& features_layout() {
  using S = msg::Features;
  static const std::array fields{
      ILDVS_FIELD(S, seq),
      ILDVS_FIELD(S, stamp_ns),
      ILDVS_FIELD(S, capture_mono_ns),
      ILDVS_FIELD(S, camera_id),
      ILDVS_FIELD(S, image_width),
      ILDVS_FIELD(S, image_height),
      ILDVS_FIELD(S, valid),
      ILDVS_FIELD(S, class_label),
      ILDVS_FIELD(S, class_id),
      ILDVS_FIELD(S, confidence),
      ILDVS_FIELD(S, raw_box),
      ILDVS_FIELD(S, squared_corners),
      ILDVS_FIELD(S, filtered_corners),
      ILDVS_FIELD(S, frames_in_filter),
      ILDVS_FIELD(S, filtered_capture_mono_ns),
      ILDVS_FIELD(S, tracked),
  };
  static const StructLayout layout{"Features_", sizeof(S), fields};
  return layout;
}

const StructLayout& command_layout() {
  using S = msg::Command;
  static const std::array fields{
      ILDVS_FIELD(S, seq),  ILDVS_FIELD(S, stamp_ns), ILDVS_FIELD(S, request_id),
      ILDVS_FIELD(S, verb), ILDVS_FIELD(S, args),     ILDVS_FIELD(S, sender),
  };
  static const StructLayout layout{"Command_", sizeof(S), fields};
  return layout;
}

const StructLayout& timing_stats_layout() {
  using S = msg::TimingStats;
  static const std::array fields{ILDVS_FIELD(S, p50_us), ILDVS_FIELD(S, p99_us), ILDVS_FIELD(S, max_us)};
  static const StructLayout layout{"TimingStats_", sizeof(S), fields};
  return layout;
}

const StructLayout& status_layout() {
  using S = msg::Status;
  static const std::array fields{
      ILDVS_FIELD(S, seq),
      ILDVS_FIELD(S, stamp_ns),
      ILDVS_FIELD(S, state),
      ILDVS_FIELD(S, state_reason),
      ILDVS_FIELD(S, scheme),
      ILDVS_FIELD(S, sigma_split),
      ILDVS_FIELD(S, fault_bits),
      ILDVS_FIELD(S, fault_reason),
      ILDVS_FIELD(S, eta_px),
      ILDVS_FIELD(S, alpha),
      ILDVS_FIELD(S, error_px),
      ILDVS_FIELD(S, twist_cmd),
      ILDVS_FIELD(S, accel_cmd),
      ILDVS_FIELD(S, sigma),
      ILDVS_FIELD(S, pose_measured),
      ILDVS_FIELD(S, pose_commanded),
      ILDVS_FIELD(S, node_belief),
      ILDVS_FIELD(S, node_tau),
      ILDVS_FIELD(S, node_weight),
      ILDVS_FIELD(S, node_outside_envelope),
      ILDVS_FIELD(S, node_finished),
      ILDVS_FIELD(S, node_envelope_detail),
      ILDVS_FIELD(S, features_predicted),
      ILDVS_FIELD(S, prediction_s),
      ILDVS_FIELD(S, prediction_misses),
      ILDVS_FIELD(S, gate_flags),
      ILDVS_FIELD(S, gate_interventions),
      ILDVS_FIELD(S, period),
      ILDVS_FIELD(S, compute),
      ILDVS_FIELD(S, overruns),
      ILDVS_FIELD(S, overruns_in_window),
      ILDVS_FIELD(S, feature_age_s),
      ILDVS_FIELD(S, features_valid),
      ILDVS_FIELD(S, robot_feedback_age_s),
      ILDVS_FIELD(S, measured_speed),
      ILDVS_FIELD(S, perception_alive),
      ILDVS_FIELD(S, feature_deadline_misses),
      ILDVS_FIELD(S, features_received),
      ILDVS_FIELD(S, features_rejected),
      ILDVS_FIELD(S, features_second_writer),
      ILDVS_FIELD(S, features_source_changes),
      ILDVS_FIELD(S, commands_received),
      ILDVS_FIELD(S, commands_rejected),
      ILDVS_FIELD(S, command_ring_drops),
      ILDVS_FIELD(S, commands_rate_limited),
      ILDVS_FIELD(S, command_holder),
      ILDVS_FIELD(S, robot_commands_sent),
      ILDVS_FIELD(S, bus_errors),
      ILDVS_FIELD(S, last_feature_seq),
      ILDVS_FIELD(S, last_command_seq),
      ILDVS_FIELD(S, ack_request_id),
      ILDVS_FIELD(S, ack_result),
      ILDVS_FIELD(S, ack_verb),
      ILDVS_FIELD(S, ack_reason),
  };
  static const StructLayout layout{"Status_", sizeof(S), fields};
  return layout;
}

std::string idl_type(const FieldLayout& f) {
  switch (f.kind) {
    case FieldKind::boolean:
      return "boolean";
    case FieldKind::uint8:
      return "uint8";
    case FieldKind::int32:
      return "int32";
    case FieldKind::uint32:
      return "uint32";
    case FieldKind::int64:
      return "int64";
    case FieldKind::uint64:
      return "uint64";
    case FieldKind::float64:
      return "double";
    case FieldKind::string:
      return "string<" + std::to_string(f.string_bound) + ">";
    case FieldKind::nested:
      return std::string(f.nested->name);
  }
  return "?";
}

}  // namespace ildvs::dds
