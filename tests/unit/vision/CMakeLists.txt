ildvs_test(vision_unit_tests
  SOURCES image_mapping_test.cpp nms_test.cpp yolo_decode_test.cpp centernet_decode_test.cpp nanodet_decode_test.cpp
          target_tracker_test.cpp feature_pipeline_test.cpp latency_stats_test.cpp detector_faults_test.cpp
  DEPS ildvs_vision ildvs_test_headers
  LABELS unit)
