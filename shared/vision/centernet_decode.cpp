#include "vision/centernet_decode.hpp"

#include <stdexcept>
#include <string>
#include <utility>

#include "vision/nms.hpp"

namespace ildvs::vision {

void check_centernet_shapes(const TensorView& hm, const TensorView& dist, const CenterNetParams& p) {
  const bool hm_ok = hm.dims == 4 && hm.size(0) == 1 && hm.size(1) == p.num_classes;
  const bool dist_ok = dist.dims == 4 && dist.size(0) == 1 && dist.size(1) == 4;
  if (!hm_ok || !dist_ok || hm.size(2) != dist.size(2) || hm.size(3) != dist.size(3)) {
    throw std::invalid_argument("centernet heads must be 1x" + std::to_string(p.num_classes) +
                                "xHxW and 1x4xHxW, got " + hm.shape_text() + " and " + dist.shape_text());
  }
  if (p.stride < 1 || p.max_candidates < 1)
    throw std::invalid_argument("centernet: stride and top-k must be >= 1");
}

std::vector<Detection> decode_centernet(const TensorView& hm, const TensorView& dist,
                                        const CenterNetParams& p, const ImageMapping& m) {
  check_centernet_shapes(hm, dist, p);
  const int h = hm.size(2), w = hm.size(3);
  const std::size_t plane = static_cast<std::size_t>(h) * w;
  const float* heat = hm.data.data();
  const float* d = dist.data.data();

  std::vector<Detection> out;
  for (int c = 0; c < p.num_classes; ++c) {
    const float* map = heat + c * plane;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const float s = map[y * w + x];
        if (!(s >= p.score_threshold)) continue;
        bool peak = true;
        for (int dy = -1; dy <= 1 && peak; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const int yy = y + dy, xx = x + dx;
            if (yy < 0 || yy >= h || xx < 0 || xx >= w || (dx == 0 && dy == 0)) continue;
            if (map[yy * w + xx] > s) {
              peak = false;
              break;
            }
          }
        }
        if (!peak) continue;
        const std::size_t cell = static_cast<std::size_t>(y) * w + x;
        const double cx = static_cast<double>(x) * p.stride, cy = static_cast<double>(y) * p.stride;
        const Box net_box{cx - d[cell], cy - d[plane + cell], cx + d[2 * plane + cell],
                          cy + d[3 * plane + cell]};
        const Box box = to_source(m, net_box);
        if (is_valid(box)) out.push_back({box, c, s});
      }
    }
  }
  return most_confident(std::move(out), static_cast<std::size_t>(p.max_candidates));
}

}  // namespace ildvs::vision
