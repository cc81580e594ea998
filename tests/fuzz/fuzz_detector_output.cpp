// Detector output decoding: any tensor shape and values (NaN and Inf included) through the three YOLO
// layouts, the CenterNet heads and the NanoDet heads (the default detector) give detections with finite
// boxes, or a shape error; never a crash.
#include <cmath>
#include <stdexcept>
#include <vector>

#include "fuzz_input.hpp"
#include "vision/centernet_decode.hpp"
#include "vision/nanodet_decode.hpp"
#include "vision/yolo_decode.hpp"

using namespace ildvs::vision;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ildvs::fuzz::Input in(data, size);
  const auto which = in.take<std::uint8_t>();
  TensorView t;
  t.dims = 1 + which % 4;
  std::size_t count = 1;
  for (int i = 0; i < t.dims; ++i) {
    t.shape[static_cast<std::size_t>(i)] = 1 + in.take<std::uint8_t>() % 96;
    count *= static_cast<std::size_t>(t.shape[static_cast<std::size_t>(i)]);
  }
  // Up to 96⁴ values would be 340 MB per input and a few executions a second: the decoders' logic does not
  // need tensors that large (their shape checks see the same sizes whatever the count).
  if (count > (1u << 16)) return 0;
  std::vector<float> values(count);
  for (auto& v : values)
    v = in.take<float>();
  t.data = values;
  YoloDecodeParams p;
  p.layout = static_cast<YoloLayout>((which >> 2) % 3);
  p.num_classes = 1 + in.take<std::uint8_t>() % 90;
  p.confidence_threshold = 0.25f;
  ImageMapping mapping = letterbox(640, 480, 416, 416);
  try {
    check_yolo_shape(t, p);
    for (const Detection& d : decode_yolo(t, p, mapping)) {
      if (!(std::isfinite(d.box.u_min) && std::isfinite(d.box.v_max))) __builtin_trap();
    }
  } catch (const std::invalid_argument&) {
  }

  // CenterNet: a heatmap [1, C, H, W] and distances [1, 4 (or a wrong count), H, W] from the rest.
  CenterNetParams cp;
  cp.num_classes = 1 + in.take<std::uint8_t>() % 8;
  const int h = 1 + in.take<std::uint8_t>() % 24, w = 1 + in.take<std::uint8_t>() % 24;
  const int channels = (which & 0x40) ? 1 + which % 6 : 4;
  std::vector<float> heat(static_cast<std::size_t>(cp.num_classes * h * w)),
      dist(static_cast<std::size_t>(channels * h * w));
  for (auto& v : heat)
    v = in.take<float>();
  for (auto& v : dist)
    v = in.take<float>();
  const TensorView heatmap{heat, {1, cp.num_classes, h, w}, 4};
  const TensorView distances{dist, {1, channels, h, w}, 4};
  try {
    check_centernet_shapes(heatmap, distances, cp);
    for (const Detection& d : decode_centernet(heatmap, distances, cp, mapping)) {
      if (!(std::isfinite(d.box.u_min) && std::isfinite(d.box.v_max))) __builtin_trap();
    }
  } catch (const std::invalid_argument&) {
  }

  // NanoDet: one to three heads [1, C + 4 (R + 1) (or a wrong count), H, W] with their strides, from the
  // rest.
  NanoDetParams np;
  np.num_classes = 1 + in.take<std::uint8_t>() % 6;
  np.reg_max = in.take<std::uint8_t>() % 12;
  np.max_candidates = 1 + in.take<std::uint8_t>() % 64;
  const int head_count = 1 + in.take<std::uint8_t>() % 3;
  std::vector<std::vector<float>> head_values(static_cast<std::size_t>(head_count));
  std::vector<NanoDetHead> heads;
  for (auto& values_of_head : head_values) {
    const auto shape = in.take<std::uint8_t>();
    const int hh = 1 + shape % 8, ww = 1 + (shape >> 3) % 8;
    const int wanted = np.num_classes + 4 * (np.reg_max + 1);
    const int head_channels = (shape & 0x80) ? 1 + in.take<std::uint8_t>() % 64 : wanted;
    values_of_head.resize(static_cast<std::size_t>(head_channels * hh * ww));
    for (auto& v : values_of_head)
      v = in.take<float>();
    heads.push_back(
        {TensorView{values_of_head, {1, head_channels, hh, ww}, 4}, in.take<std::uint8_t>() % 40});
  }
  try {
    check_nanodet_heads(heads, np);
    for (const Detection& d : decode_nanodet(heads, np, mapping)) {
      if (!(std::isfinite(d.box.u_min) && std::isfinite(d.box.v_max))) __builtin_trap();
    }
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
