// How a source image was fitted into a detector's fixed input, and the inverse map for the boxes that come
// back. Two fits: `letterbox` (uniform scale, centred, padded: what YOLOv5/v8 exports are trained with) and
// `stretch` (independent x and y scale: Darknet's and the CenterNet model's resize).
#pragma once

#include "core/box_features.hpp"

namespace ildvs::vision {

struct ImageMapping {
  int source_width = 0;
  int source_height = 0;
  int net_width = 0;
  int net_height = 0;
  double scale_x = 1.0;  // net pixels per source pixel
  double scale_y = 1.0;
  double pad_x = 0.0;  // net pixels of padding left of / above the scaled image
  double pad_y = 0.0;

  // The size of the scaled image inside the net input (before padding), rounded as the resize rounds it.
  int scaled_width() const;
  int scaled_height() const;
};

// Both throw std::invalid_argument for non-positive sizes (configuration-time errors).
ImageMapping letterbox(int source_width, int source_height, int net_width, int net_height);
ImageMapping stretch(int source_width, int source_height, int net_width, int net_height);

// A box in net-input pixels -> source pixels, clipped to the source image.
Box to_source(const ImageMapping& mapping, const Box& net_box);
// A box in source pixels -> net-input pixels (for tests and annotation).
Box to_net(const ImageMapping& mapping, const Box& source_box);

}  // namespace ildvs::vision
