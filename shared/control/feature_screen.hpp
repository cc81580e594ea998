// Screening of received features before the control loop may use them (docs/design.md §3.1, §5). What is
// checked against the image is what the detector saw, the raw box: a detector cannot report a box outside the
// image, so a raw box beyond it (by more than a margin), non-finite, degenerate or of implausible size is a
// broken sample. The squared and filtered corners are the law's features and may lie outside the image: the
// squared box of an object the border clips always does (the shipped cup demonstrations end so), so they are
// only held to a loose sanity bound, one image size beyond each border, and to being a box. Stale and
// future-stamped samples and sequence numbers that go backwards are rejected too. Every rejection is counted
// by its reason. Pure: the caller passes the clock. The sample is the core's (core/feature_sample.hpp).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/box_features.hpp"
#include "core/feature_sample.hpp"

namespace ildvs::control {

struct FeatureLimits {
  int image_width = 0;  // the camera the controller is configured for
  int image_height = 0;
  double margin_px = 2.0;       // the raw box may lie this far outside the image
  double min_box_px = 4.0;      // the raw box's smaller side must be at least this
  double max_age_s = 0.2;       // older samples are rejected on arrival
  double max_future_s = 0.005;  // samples stamped further ahead than this are rejected (clock trouble)
};

enum class Verdict : std::uint8_t {
  accepted,
  target_lost,          // accepted: valid == false and the tracker gave the target up, the loop will hold
  missed,               // not a rejection: one frame without a detection while the target is still tracked;
                        // the loop keeps the last measurement until it goes stale
  non_finite,           // NaN/Inf in the raw box or the corners
  wrong_image_size,     // the sample's image is not the configured camera's
  box_outside_image,    // the raw detector box reaches beyond the image by more than the margin
  degenerate_box,       // the raw box is empty, thinner than min_box_px or larger than the image allows
  corners_implausible,  // the filtered corners are not an axis-aligned box, or lie beyond the sanity bound
  too_old,              // capture time older than max_age_s
  future_stamped,       // capture time in the future
  sequence_regressed,   // sequence number not above the last accepted one (replayed or duplicated sample)
  second_writer,  // from a writer other than the source while the source is alive (control/feature_source)
};
constexpr std::size_t verdict_count = 12;

constexpr bool is_rejection(Verdict v) {
  return v != Verdict::accepted && v != Verdict::target_lost && v != Verdict::missed;
}
// Whether the sample goes on to the control loop (the newest such sample is what it uses).
constexpr bool hands_over(Verdict v) {
  return v == Verdict::accepted || v == Verdict::target_lost;
}

std::string_view to_string(Verdict v);

// last_sequence: the sequence of the last accepted sample of the same writer (0 before its first).
Verdict screen_features(const FeatureSample& sample, std::int64_t now_ns, std::uint64_t last_sequence,
                        const FeatureLimits& limits);

// Which image borders a box touches or crosses (within `tolerance_px`): a goal or a detection cut by the
// border. Bits: 1 left, 2 top, 4 right, 8 bottom.
enum BorderBit : std::uint8_t { border_left = 1, border_top = 2, border_right = 4, border_bottom = 8 };
std::uint8_t borders_touched(const Box& box, int image_width, int image_height, double tolerance_px);
// "left, bottom" for the bits set (not for the RT thread: it allocates).
std::string border_names(std::uint8_t bits);

}  // namespace ildvs::control
