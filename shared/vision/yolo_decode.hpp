// Decoding of YOLO output tensors into detections, one function for the three layouts OpenCV DNN produces:
//   darknet: OpenCV's Region/YOLO layer, N x (5 + C) rows (cx, cy, w, h, objectness, class scores),
//   coordinates
//            normalised to the net input, class scores already multiplied by objectness (one tensor per YOLO
//            layer: yolov3/v4-tiny have two);
//   yolov5:  ONNX export, 1 x N x (5 + C), coordinates in net-input pixels, score = objectness * class score;
//   yolov8:  ONNX export, 1 x (4 + C) x N (transposed), coordinates in net-input pixels, no objectness.
#pragma once

#include <string_view>
#include <vector>

#include "names/enum_names.hpp"
#include "vision/detection.hpp"
#include "vision/image_mapping.hpp"
#include "vision/tensor_view.hpp"

namespace ildvs::vision {

enum class YoloLayout { darknet, yolov5, yolov8 };
inline constexpr names::EnumName<YoloLayout> yolo_layout_names[] = {
    {YoloLayout::darknet, "darknet"}, {YoloLayout::yolov5, "yolov5"}, {YoloLayout::yolov8, "yolov8"}};
static_assert(names::enum_names_complete(yolo_layout_names, YoloLayout::yolov8));

// "darknet", "yolov5", "yolov8"; parse returns false for anything else.
std::string_view to_string(YoloLayout layout);
bool parse_yolo_layout(std::string_view text, YoloLayout& layout);

struct YoloDecodeParams {
  YoloLayout layout = YoloLayout::darknet;
  int num_classes = 80;                // must match the tensor (and the class-names file)
  float confidence_threshold = 0.25f;  // detections scoring below are dropped
};

// Throws std::invalid_argument naming the layout, the expected and the actual shape when the tensor does not
// fit.
void check_yolo_shape(const TensorView& output, const YoloDecodeParams& params);

// Every candidate above the threshold with its best class, in source-image pixels (via `mapping`), before
// NMS.
std::vector<Detection> decode_yolo(const TensorView& output, const YoloDecodeParams& params,
                                   const ImageMapping& mapping);

}  // namespace ildvs::vision
