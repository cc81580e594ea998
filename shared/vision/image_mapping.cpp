#include "vision/image_mapping.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ildvs::vision {
namespace {

void check_sizes(int sw, int sh, int nw, int nh) {
  if (sw <= 0 || sh <= 0 || nw <= 0 || nh <= 0) {
    throw std::invalid_argument("image mapping needs positive sizes, got source " + std::to_string(sw) + "x" +
                                std::to_string(sh) + ", net " + std::to_string(nw) + "x" +
                                std::to_string(nh));
  }
}

}  // namespace

int ImageMapping::scaled_width() const {
  return static_cast<int>(std::lround(source_width * scale_x));
}
int ImageMapping::scaled_height() const {
  return static_cast<int>(std::lround(source_height * scale_y));
}

ImageMapping letterbox(int sw, int sh, int nw, int nh) {
  check_sizes(sw, sh, nw, nh);
  ImageMapping m{sw, sh, nw, nh};
  const double s = std::min(static_cast<double>(nw) / sw, static_cast<double>(nh) / sh);
  m.scale_x = m.scale_y = s;
  // Integer padding, as the resize-and-copy that builds the input places the image on whole pixels.
  m.pad_x = std::floor((nw - m.scaled_width()) / 2.0);
  m.pad_y = std::floor((nh - m.scaled_height()) / 2.0);
  return m;
}

ImageMapping stretch(int sw, int sh, int nw, int nh) {
  check_sizes(sw, sh, nw, nh);
  ImageMapping m{sw, sh, nw, nh};
  m.scale_x = static_cast<double>(nw) / sw;
  m.scale_y = static_cast<double>(nh) / sh;
  return m;
}

Box to_source(const ImageMapping& m, const Box& b) {
  const auto u = [&](double x) { return std::clamp((x - m.pad_x) / m.scale_x, 0.0, double(m.source_width)); };
  const auto v = [&](double y) {
    return std::clamp((y - m.pad_y) / m.scale_y, 0.0, double(m.source_height));
  };
  return {u(b.u_min), v(b.v_min), u(b.u_max), v(b.v_max)};
}

Box to_net(const ImageMapping& m, const Box& b) {
  return {b.u_min * m.scale_x + m.pad_x, b.v_min * m.scale_y + m.pad_y, b.u_max * m.scale_x + m.pad_x,
          b.v_max * m.scale_y + m.pad_y};
}

}  // namespace ildvs::vision
