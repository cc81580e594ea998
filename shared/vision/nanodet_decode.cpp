#include "vision/nanodet_decode.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "vision/nms.hpp"

namespace ildvs::vision {

void check_nanodet_heads(const std::vector<NanoDetHead>& heads, const NanoDetParams& p) {
  if (p.num_classes < 1 || p.reg_max < 1 || p.max_candidates < 1)
    throw std::invalid_argument("nanodet: classes, reg_max and top-k must be >= 1");
  if (heads.empty()) throw std::invalid_argument("nanodet: no heads");
  const int channels = p.num_classes + 4 * (p.reg_max + 1);
  for (std::size_t i = 0; i < heads.size(); ++i) {
    const TensorView& t = heads[i].tensor;
    if (t.dims != 4 || t.size(0) != 1 || t.size(1) != channels || t.size(2) < 1 || t.size(3) < 1) {
      throw std::invalid_argument("nanodet head " + std::to_string(i) + " must be 1x" +
                                  std::to_string(channels) + "xHxW (" + std::to_string(p.num_classes) +
                                  " classes + 4x" + std::to_string(p.reg_max + 1) + " bins), got " +
                                  t.shape_text());
    }
    if (heads[i].stride < 1)
      throw std::invalid_argument("nanodet head " + std::to_string(i) + ": stride must be >= 1");
  }
}

double expected_bin(const float* logits, int n, std::size_t step) {
  float top = logits[0];
  for (int b = 1; b < n; ++b)
    top = std::max(top, logits[static_cast<std::size_t>(b) * step]);
  double sum = 0.0, weighted = 0.0;
  for (int b = 0; b < n; ++b) {
    const double e = std::exp(static_cast<double>(logits[static_cast<std::size_t>(b) * step] - top));
    sum += e;
    weighted += e * b;
  }
  return weighted / sum;
}

namespace {

double sigmoid(float x) {
  return 1.0 / (1.0 + std::exp(-static_cast<double>(x)));
}

}  // namespace

std::vector<Detection> decode_nanodet(const std::vector<NanoDetHead>& heads, const NanoDetParams& p,
                                      const ImageMapping& m) {
  check_nanodet_heads(heads, p);
  // Compare logits, not scores: the sigmoid is monotonic, so one exp per candidate instead of per class.
  const float logit_threshold =
      static_cast<float>(std::log(p.score_threshold) - std::log1p(-static_cast<double>(p.score_threshold)));
  const int bins = p.reg_max + 1;
  std::vector<Detection> out;
  for (const NanoDetHead& head : heads) {
    const int h = head.tensor.size(2), w = head.tensor.size(3);
    const std::size_t plane = static_cast<std::size_t>(h) * static_cast<std::size_t>(w);
    const float* data = head.tensor.data.data();
    const float* reg = data + static_cast<std::size_t>(p.num_classes) * plane;
    for (std::size_t cell = 0; cell < plane; ++cell) {
      int best = 0;
      float best_logit = data[cell];
      for (int c = 1; c < p.num_classes; ++c) {
        const float v = data[static_cast<std::size_t>(c) * plane + cell];
        if (v > best_logit) {
          best_logit = v;
          best = c;
        }
      }
      if (!(best_logit >= logit_threshold)) continue;
      const double score = sigmoid(best_logit);
      if (score < p.score_threshold) continue;  // the logit threshold is rounded to float
      double dist[4];
      for (int e = 0; e < 4; ++e)
        dist[e] =
            expected_bin(reg + static_cast<std::size_t>(e * bins) * plane + cell, bins, plane) * head.stride;
      const double cx = (static_cast<double>(cell % static_cast<std::size_t>(w)) + 0.5) * head.stride;
      const double cy = (static_cast<double>(cell / static_cast<std::size_t>(w)) + 0.5) * head.stride;
      const Box box = to_source(m, Box{cx - dist[0], cy - dist[1], cx + dist[2], cy + dist[3]});
      if (is_valid(box)) out.push_back({box, best, static_cast<float>(score)});
    }
  }
  return most_confident(std::move(out), static_cast<std::size_t>(p.max_candidates));
}

}  // namespace ildvs::vision
