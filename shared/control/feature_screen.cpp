#include "control/feature_screen.hpp"

#include "core/box_features.hpp"

namespace ildvs::control {

std::string_view to_string(Verdict v) {
  switch (v) {
    case Verdict::accepted:
      return "accepted";
    case Verdict::target_lost:
      return "target lost";
    case Verdict::non_finite:
      return "non-finite corners";
    case Verdict::out_of_range:
      return "corners out of range";
    case Verdict::too_old:
      return "too old";
    case Verdict::future_stamped:
      return "stamped in the future";
    case Verdict::sequence_regressed:
      return "sequence number regressed";
  }
  return "unknown";
}

Verdict screen_features(const FeatureSample& s, std::int64_t now_ns, std::uint64_t last_sequence,
                        const FeatureLimits& limits) {
  if (s.sequence <= last_sequence) return Verdict::sequence_regressed;
  const double age_s = static_cast<double>(now_ns - s.capture_ns) * 1e-9;
  if (age_s < -limits.max_future_s) return Verdict::future_stamped;
  if (age_s > limits.max_age_s) return Verdict::too_old;
  if (!s.valid) return Verdict::target_lost;
  if (!s.corners.allFinite()) return Verdict::non_finite;
  if (s.image_width != static_cast<std::uint32_t>(limits.image_width) ||
      s.image_height != static_cast<std::uint32_t>(limits.image_height)) {
    return Verdict::out_of_range;
  }
  for (int i = 0; i < 4; ++i) {
    const double u = s.corners[2 * i];
    const double v = s.corners[2 * i + 1];
    if (u < -limits.margin_px || u > limits.image_width + limits.margin_px || v < -limits.margin_px ||
        v > limits.image_height + limits.margin_px) {
      return Verdict::out_of_range;
    }
  }
  // The corners must be the axis-aligned box C1=(u_min,v_min), C2=(u_min,v_max), C3=(u_max,v_max),
  // C4=(u_max,v_min) with positive size: anything else is not what the interaction matrix assumes.
  const Box box = box_from_corners(s.corners);
  if (!is_valid(box)) return Verdict::out_of_range;
  if ((corner_features(box) - s.corners).cwiseAbs().maxCoeff() > 1e-3) return Verdict::out_of_range;
  return Verdict::accepted;
}

}  // namespace ildvs::control
