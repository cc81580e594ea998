// One features sample: what perception measured of the target in one camera frame, the value perception's
// sinks publish and the controller screens and uses. The fields are the wire type's (Features_ in
// shared/dds/idl/ildvs_msgs.idl), one for one; shared/wire/features_wire.* is the one conversion between the
// two. Fixed size, no heap: the controller copies it through its triple buffer on the RT side.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/box_features.hpp"
#include "core/types.hpp"

namespace ildvs {

// The detector class name of a sample, bounded like the wire's string<63>.
class ClassLabel {
 public:
  static constexpr std::size_t max_size = 63;

  // False, leaving the label empty, when `text` is longer than max_size or holds a NUL: a truncated class
  // name would be silently wrong.
  [[nodiscard]] bool assign(std::string_view text) noexcept {
    if (text.size() > max_size || text.find('\0') != std::string_view::npos) {
      clear();
      return false;
    }
    text_.fill('\0');
    text.copy(text_.data(), text.size());
    size_ = static_cast<std::uint8_t>(text.size());
    return true;
  }
  void clear() noexcept {
    text_.fill('\0');
    size_ = 0;
  }
  std::string_view view() const noexcept { return {text_.data(), size_}; }
  bool empty() const noexcept { return size_ == 0; }
  friend bool operator==(const ClassLabel& a, const ClassLabel& b) noexcept { return a.view() == b.view(); }

 private:
  std::array<char, max_size + 1> text_{};
  std::uint8_t size_ = 0;
};

struct FeatureSample {
  std::uint64_t seq = 0;             // 1, 2, ... per perception process (per writer)
  std::int64_t stamp_ns = 0;         // CLOCK_REALTIME at capture (the DDS source timestamp)
  std::int64_t capture_mono_ns = 0;  // CLOCK_MONOTONIC at capture (perception and controller share a host)
  std::uint32_t camera_id = 0;
  std::uint32_t image_width = 0;   // px
  std::uint32_t image_height = 0;  // px
  bool valid = false;              // false: no measurement of the target in this frame; boxes are zero
  ClassLabel class_label;          // empty when not valid
  std::int32_t class_id = -1;      // detector class index, -1 when none
  double confidence = 0.0;         // detector score in [0, 1]
  Box raw_box;                     // the detector's box of this frame [px]
  CornerFeatures squared_corners = CornerFeatures::Zero();   // C1..C4 of the squared box [px]
  CornerFeatures filtered_corners = CornerFeatures::Zero();  // the moving average: the VS features s [px]
  // Detections in perception's moving average: with valid = false, above 0 means the tracker still follows
  // the target and only this frame missed it; 0 means the target is lost (the filter restarted).
  std::uint32_t frames_in_filter = 0;
  // CLOCK_MONOTONIC the filtered corners describe: the mean capture time of the detections in the moving
  // average (0: none). The controller predicts the corners forward from this time.
  std::int64_t filtered_capture_mono_ns = 0;
  // The box is not a detection of this frame but was carried onto it from an earlier detection by the
  // frame-to-frame tracker (tracking mode flow); its stamps are still this frame's capture times.
  bool tracked = false;
  // Not on the wire: CLOCK_MONOTONIC when the consumer (the controller) took the sample; 0 on the sender.
  std::int64_t received_mono_ns = 0;

  std::int64_t filtered_or_capture_mono_ns() const {
    return filtered_capture_mono_ns != 0 ? filtered_capture_mono_ns : capture_mono_ns;
  }
};

}  // namespace ildvs
