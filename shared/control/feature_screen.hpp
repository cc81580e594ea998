// Screening of received features before the control loop may use them: NaN/Inf, out-of-image or degenerate
// boxes, stale and future-stamped samples and sequence numbers that go backwards are rejected and counted by
// reason. Pure: the caller passes the clock.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "core/types.hpp"

namespace ildvs::control {

// The controller's view of one features sample (the DDS adapter fills it from the wire type).
struct FeatureSample {
  std::uint64_t sequence = 0;
  std::int64_t capture_ns = 0;   // CLOCK_MONOTONIC when the frame was captured (same host as the controller)
  std::int64_t received_ns = 0;  // CLOCK_MONOTONIC when the controller received it
  bool valid = false;            // false: the perception process says the target is lost
  CornerFeatures corners = CornerFeatures::Zero();  // the filtered corners C1..C4, pixels
  std::uint32_t image_width = 0;
  std::uint32_t image_height = 0;
};

struct FeatureLimits {
  int image_width = 0;  // the camera the controller is configured for
  int image_height = 0;
  double margin_px = 0.0;       // corners may lie this far outside the image
  double max_age_s = 0.2;       // older samples are rejected on arrival
  double max_future_s = 0.005;  // samples stamped further ahead than this are rejected (clock trouble)
};

enum class Verdict : std::uint8_t {
  accepted,
  target_lost,         // accepted: valid == false, the loop will hold
  non_finite,          // NaN/Inf among the corners
  out_of_range,        // a corner outside the image (+ margin), a degenerate box, or the wrong image size
  too_old,             // capture time older than max_age_s
  future_stamped,      // capture time in the future
  sequence_regressed,  // sequence number not above the last accepted one (replayed or duplicated sample)
};
constexpr std::size_t verdict_count = 7;

constexpr bool is_rejection(Verdict v) {
  return v != Verdict::accepted && v != Verdict::target_lost;
}

std::string_view to_string(Verdict v);

// last_sequence: the sequence of the last accepted sample (0 before the first).
Verdict screen_features(const FeatureSample& sample, std::int64_t now_ns, std::uint64_t last_sequence,
                        const FeatureLimits& limits);

}  // namespace ildvs::control
