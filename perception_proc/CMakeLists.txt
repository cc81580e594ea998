# ildvs-perception: sources, detector adapters (OpenCV DNN, colour), config schema, sinks, the loop, main.
# The schema is a library of its own (no OpenCV) so the tools read, check and write perception's config with
# perception's code; the rest is a library too so the integration tests drive the same code in-process.
ildvs_library(ildvs_perception_config
  SOURCES perception_config.cpp
  DEPS ildvs_vision ildvs_config ildvs_detector_faults_config ildvs_sim_scene ildvs_fileio yaml-cpp)
target_include_directories(ildvs_perception_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
ildvs_library(ildvs_perception
  SOURCES frame_source.cpp sim_source.cpp pose_feed.cpp detector.cpp dnn_support.cpp dnn_detectors.cpp nanodet_detector.cpp color_detector.cpp
          feature_sink.cpp annotator.cpp perception_loop.cpp tracking_loop.cpp detection_worker.cpp flow_box_tracker.cpp
          dds_publisher.cpp
  DEPS ildvs_perception_config ildvs_vision ildvs_config ildvs_dds ildvs_wire ildvs_sim_render ildvs_sim_scene opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio opencv_video opencv_dnn)
target_include_directories(ildvs_perception PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
ildvs_executable(ildvs-perception SOURCES main.cpp DEPS ildvs_perception ildvs_cli)
