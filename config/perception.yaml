# ildvs-perception default configuration: USB camera, NanoDet-g (COCO), a cup as the target, features over DDS.
# Relative paths are relative to this file. Every key and its range: docs/perception.md.
camera_id: 0
source:
  kind: camera          # camera | video | images
  device: /dev/video0
  width: 640
  height: 480
  fps: 30
  reopen_period_s: 1.0  # retry an absent or disconnected camera this often
detector:
  kind: nanodet         # nanodet | centernet (model: ../third_party_models/centernet/centernet.pb) | yolo | color
  model: ../third_party_models/nanodet/nanodet-416.pb   # made by tools/fetch-models (also nanodet-320.pb)
  names: coco.names
  confidence: 0.3
  nms_iou: 0.45
  threads: 2
target:
  class: cup
  min_confidence: 0.4
  max_misses: 5         # K: consecutive detections without the target before an explicit "lost" sample
  min_iou: 0.2          # overlap with the last box that still counts as the same object
filter_window: 50       # N-frame moving average of the squared corners (the paper's 50)
tracking:
  mode: flow            # sync: detect every frame (features at the detector's rate) | flow: publish every
                        # camera frame, detect in a thread on the newest one, optical flow in between
                        # (this pair's rates on 2 cores: docs/benchmarks.md, "Perception")
  min_iou: 0.3          # a tracked box overlapping its frame's detection less than this is dropped
  max_coast_frames: 30  # frames a box may be carried without a detection
output:
  annotate: none        # none | images | video
publish:
  kind: dds             # dds | none
  # dds_settings: dds.yaml  # domain, Cyclone XML, QoS (default: the DDS layer's lookup, config/dds.yaml)
stats_period_s: 5
