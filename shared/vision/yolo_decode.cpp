#include "vision/yolo_decode.hpp"

#include <stdexcept>
#include <string>

#include "names/enum_names.hpp"

namespace ildvs::vision {
namespace {

struct Layout {
  int candidates;   // N
  int fields;       // 4 + (objectness) + C
  bool transposed;  // fields along the slow axis (yolov8)
};

Layout layout_of(const TensorView& t, const YoloDecodeParams& p) {
  const int fields = (p.layout == YoloLayout::yolov8 ? 4 : 5) + p.num_classes;
  const auto mismatch = [&](const std::string& expected) {
    return std::invalid_argument(std::string(to_string(p.layout)) + " output must be " + expected + " for " +
                                 std::to_string(p.num_classes) + " classes, got " + t.shape_text());
  };
  switch (p.layout) {
    case YoloLayout::darknet:
      if (t.dims != 2 || t.size(1) != fields) throw mismatch("N x " + std::to_string(fields));
      return {t.size(0), fields, false};
    case YoloLayout::yolov5:
      if (t.dims == 3 && t.size(0) == 1 && t.size(2) == fields) return {t.size(1), fields, false};
      if (t.dims == 2 && t.size(1) == fields) return {t.size(0), fields, false};
      throw mismatch("1 x N x " + std::to_string(fields));
    case YoloLayout::yolov8:
      if (t.dims == 3 && t.size(0) == 1 && t.size(1) == fields) return {t.size(2), fields, true};
      if (t.dims == 2 && t.size(0) == fields) return {t.size(1), fields, true};
      throw mismatch("1 x " + std::to_string(fields) + " x N");
  }
  throw mismatch("a known layout");
}

}  // namespace

std::string_view to_string(YoloLayout l) {
  return names::enum_name(yolo_layout_names, l);
}

bool parse_yolo_layout(std::string_view s, YoloLayout& l) {
  for (YoloLayout c : {YoloLayout::darknet, YoloLayout::yolov5, YoloLayout::yolov8}) {
    if (s == to_string(c)) {
      l = c;
      return true;
    }
  }
  return false;
}

void check_yolo_shape(const TensorView& t, const YoloDecodeParams& p) {
  if (p.num_classes < 1) throw std::invalid_argument("yolo decoding needs at least one class");
  layout_of(t, p);
}

std::vector<Detection> decode_yolo(const TensorView& t, const YoloDecodeParams& p, const ImageMapping& m) {
  if (p.num_classes < 1) throw std::invalid_argument("yolo decoding needs at least one class");
  const Layout l = layout_of(t, p);
  const float* d = t.data.data();
  // Field f of candidate i, whichever axis is the fast one.
  const auto at = [&](int i, int f) {
    return l.transposed ? d[static_cast<std::size_t>(f) * l.candidates + i]
                        : d[static_cast<std::size_t>(i) * l.fields + f];
  };
  const int first_class = p.layout == YoloLayout::yolov8 ? 4 : 5;
  // Darknet coordinates are fractions of the net input; the ONNX exports give net pixels.
  const double sx = p.layout == YoloLayout::darknet ? m.net_width : 1.0;
  const double sy = p.layout == YoloLayout::darknet ? m.net_height : 1.0;

  std::vector<Detection> out;
  for (int i = 0; i < l.candidates; ++i) {
    int best = 0;
    float best_score = at(i, first_class);
    for (int c = 1; c < p.num_classes; ++c) {
      const float s = at(i, first_class + c);
      if (s > best_score) {
        best_score = s;
        best = c;
      }
    }
    const float confidence = p.layout == YoloLayout::yolov5 ? at(i, 4) * best_score : best_score;
    if (!(confidence >= p.confidence_threshold)) continue;  // also drops NaN
    const double cx = at(i, 0) * sx, cy = at(i, 1) * sy, w = at(i, 2) * sx, h = at(i, 3) * sy;
    const Box net_box{cx - 0.5 * w, cy - 0.5 * h, cx + 0.5 * w, cy + 0.5 * h};
    const Box box = to_source(m, net_box);
    if (!is_valid(box)) continue;
    out.push_back({box, best, confidence});
  }
  return out;
}

}  // namespace ildvs::vision
