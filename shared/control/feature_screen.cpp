#include "control/feature_screen.hpp"

#include <algorithm>

#include "clock/clock.hpp"

namespace ildvs::control {

std::string_view to_string(Verdict v) {
  switch (v) {
    case Verdict::accepted:
      return "accepted";
    case Verdict::target_lost:
      return "target lost";
    case Verdict::missed:
      return "missed frame";
    case Verdict::non_finite:
      return "non-finite box or corners";
    case Verdict::wrong_image_size:
      return "image size is not the configured camera's";
    case Verdict::box_outside_image:
      return "detector box outside the image";
    case Verdict::degenerate_box:
      return "degenerate detector box";
    case Verdict::corners_implausible:
      return "filtered corners implausible";
    case Verdict::too_old:
      return "too old";
    case Verdict::future_stamped:
      return "stamped in the future";
    case Verdict::sequence_regressed:
      return "sequence number regressed";
    case Verdict::second_writer:
      return "from a second features writer while the source is alive";
  }
  return "unknown";
}

Verdict screen_features(const FeatureSample& s, std::int64_t now_ns, std::uint64_t last_sequence,
                        const FeatureLimits& limits) {
  if (s.seq <= last_sequence) return Verdict::sequence_regressed;
  const double age_s = static_cast<double>(clock::elapsed_ns(now_ns, s.capture_mono_ns)) * 1e-9;
  if (age_s < -limits.max_future_s) return Verdict::future_stamped;
  if (age_s > limits.max_age_s) return Verdict::too_old;
  if (!s.valid) return s.frames_in_filter > 0 ? Verdict::missed : Verdict::target_lost;
  const Box& raw = s.raw_box;
  if (!s.filtered_corners.allFinite() || !std::isfinite(raw.u_min) || !std::isfinite(raw.v_min) ||
      !std::isfinite(raw.u_max) || !std::isfinite(raw.v_max)) {
    return Verdict::non_finite;
  }
  const double w = limits.image_width, h = limits.image_height, m = limits.margin_px;
  if (s.image_width != static_cast<std::uint32_t>(limits.image_width) ||
      s.image_height != static_cast<std::uint32_t>(limits.image_height)) {
    return Verdict::wrong_image_size;
  }
  if (raw.u_min < -m || raw.v_min < -m || raw.u_max > w + m || raw.v_max > h + m) {
    return Verdict::box_outside_image;
  }
  if (!(std::min(raw.width(), raw.height()) >= limits.min_box_px)) return Verdict::degenerate_box;
  // The corners must be the axis-aligned box C1=(u_min,v_min), C2=(u_min,v_max), C3=(u_max,v_max),
  // C4=(u_max,v_min) with positive size (what the interaction matrix assumes), within one image size of the
  // image: a squared box is at most max(w, h) wide, so nothing a real detection gives comes close.
  const Box box = box_from_corners(s.filtered_corners);
  if (!is_valid(box)) return Verdict::corners_implausible;
  if ((corner_features(box) - s.filtered_corners).cwiseAbs().maxCoeff() > 1e-3)
    return Verdict::corners_implausible;
  if (box.u_min < -w || box.v_min < -h || box.u_max > 2.0 * w || box.v_max > 2.0 * h)
    return Verdict::corners_implausible;
  return Verdict::accepted;
}

std::uint8_t borders_touched(const Box& b, int image_width, int image_height, double tolerance_px) {
  std::uint8_t bits = 0;
  if (b.u_min <= tolerance_px) bits |= border_left;
  if (b.v_min <= tolerance_px) bits |= border_top;
  if (b.u_max >= image_width - tolerance_px) bits |= border_right;
  if (b.v_max >= image_height - tolerance_px) bits |= border_bottom;
  return bits;
}

std::string border_names(std::uint8_t bits) {
  std::string out;
  for (const auto& [bit, name] : {std::pair{border_left, "left"}, std::pair{border_top, "top"},
                                  std::pair{border_right, "right"}, std::pair{border_bottom, "bottom"}}) {
    if (bits & bit) out += (out.empty() ? "" : ", ") + std::string(name);
  }
  return out;
}

}  // namespace ildvs::control
