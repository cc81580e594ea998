# Tests of the perception process: real OpenCV DNN with model files the tests write, the real CenterNet on real
# photos (opencv-doc's sample images, the model from tools/fetch-models), and the ildvs-perception binary itself.
set(ILDVS_MODELS_DIR "${PROJECT_SOURCE_DIR}/third_party_models" CACHE PATH "where tools/fetch-models put the models")
set(ILDVS_SAMPLE_DATA_DIR "/usr/share/doc/opencv-doc/examples/data" CACHE PATH "OpenCV sample images (opencv-doc)")

ildvs_test(perception_tests
  SOURCES darknet_test.cpp centernet_test.cpp nanodet_test.cpp config_test.cpp process_test.cpp dds_publish_test.cpp
          sim_source_test.cpp flow_tracking_test.cpp
  DEPS ildvs_perception
  LABELS perception)
target_compile_definitions(perception_tests PRIVATE
  ILDVS_TEST_MODELS_DIR="${ILDVS_MODELS_DIR}"
  ILDVS_TEST_SAMPLE_DATA_DIR="${ILDVS_SAMPLE_DATA_DIR}"
  ILDVS_TEST_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config"
  ILDVS_PERCEPTION_BIN="$<TARGET_FILE:ildvs-perception>")
add_dependencies(perception_tests ildvs-perception)
target_include_directories(perception_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
