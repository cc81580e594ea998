# ildvs-perception on the simulated camera: the world of config/sim/mouse.yaml rendered from the robot's
# measured pose (rt/ildvs/status), the colour detector on the red object, features over DDS. `ildvs demo` runs
# it with this file as the template. Every key and its range: docs/perception.md; the sim source: docs/demo.md.
camera_id: 0
source:
  kind: sim
  scene: sim/mouse.yaml   # the simulated world: camera (intrinsics, hand-eye) and scene
  fps: 30
  pose_from: status       # status: the pose ildvs-controld measures | fixed: fixed_pose (a still view)
  pose_timeout_s: 0.25    # a measured pose older than this is not rendered (the frame becomes an error)
detector:
  kind: color
  confidence: 0.2       # colour confidence = how much of its box the blob fills: a box turned 45° in the image fills 1/2
  color:                  # the object's red; the table and the background are grey (low saturation)
    hue_min: 170          # hue_min > hue_max: the range wraps through 0
    hue_max: 10
    sat_min: 120
    sat_max: 255
    val_min: 60
    val_max: 255
    min_area_px: 100
    class_name: mouse
target:
  class: mouse
  min_confidence: 0.2
  max_misses: 5
  min_iou: 0.2
filter_window: 50
output:
  annotate: none
publish:
  kind: dds
  dds_settings: dds.yaml
stats_period_s: 5
