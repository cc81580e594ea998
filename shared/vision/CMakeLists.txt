# Pure perception core: detector-output decoding (YOLO layouts, CenterNet heads), letterbox maths, NMS, target
# tracking and the feature pipeline. No OpenCV, no I/O: the perception process adapts backends to these.
ildvs_library(ildvs_vision
  SOURCES image_mapping.cpp nms.cpp tensor_view.cpp yolo_decode.cpp centernet_decode.cpp nanodet_decode.cpp target_tracker.cpp
          feature_pipeline.cpp latency_stats.cpp detector_faults.cpp box_handoff.cpp
  DEPS ildvs_core ildvs_names ildvs_stats)
