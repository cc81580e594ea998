// Decoding of the CenterNet heads (MobileNetV3-CenterNet of @vladmandic/human, after the tools/models
// conversion): a C x H x W class heatmap (sigmoid scores) and a 4 x H x W map of distances in net-input
// pixels from the cell centre to the box's left, top, right and bottom edges, at `stride` net pixels per
// cell. A detection is a heatmap cell that is a local maximum of its 3 x 3 neighbourhood in its class (the
// model's own max-pool peak picking) and scores at least the threshold.
#pragma once

#include <vector>

#include "vision/detection.hpp"
#include "vision/image_mapping.hpp"
#include "vision/tensor_view.hpp"

namespace ildvs::vision {

struct CenterNetParams {
  int num_classes = 80;
  int stride = 4;  // net pixels per heatmap cell (512 input, 128 x 128 heads)
  float score_threshold = 0.3f;
  int max_candidates = 100;  // the model's own top-k
};

// Throws std::invalid_argument when the tensors are not 1 x C x H x W and 1 x 4 x H x W of the same H, W.
void check_centernet_shapes(const TensorView& heatmap, const TensorView& distances,
                            const CenterNetParams& params);

// The peaks above the threshold, most confident first (at most max_candidates), in source pixels, before NMS.
std::vector<Detection> decode_centernet(const TensorView& heatmap, const TensorView& distances,
                                        const CenterNetParams& params, const ImageMapping& mapping);

}  // namespace ildvs::vision
