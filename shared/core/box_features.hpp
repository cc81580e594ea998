// Detector box -> squared box -> the 8 corner VS features and the 4 NODE features (docs/design.md §3.1).
#pragma once

#include "core/types.hpp"

namespace ildvs {

// An axis-aligned box in pixels.
struct Box {
  double u_min = 0.0;
  double v_min = 0.0;
  double u_max = 0.0;
  double v_max = 0.0;

  double width() const { return u_max - u_min; }
  double height() const { return v_max - v_min; }
};

// Finite coordinates and positive width and height.
bool is_valid(const Box& box);

// Side = max(width, height), same centre. Boxes carry no orientation; squaring makes the feature independent
// of the object's aspect in the image, and training data is squared the same way so the goal stays reachable
// (docs/design.md §7).
Box square(const Box& box);

// Corners in the order C1=(u_min,v_min), C2=(u_min,v_max), C3=(u_max,v_max), C4=(u_max,v_min).
CornerFeatures corner_features(const Box& box);

// The axis-aligned box spanned by C1 and C3 of a corner vector (the inverse of corner_features for boxes).
Box box_from_corners(const CornerFeatures& corners);

// 100·(u_min/W, v_min/H, u_max/W, v_max/H): the NODE's image features, scaled to about [0, 100].
NodeFeatures node_features(const Box& box, double image_width, double image_height);

}  // namespace ildvs
