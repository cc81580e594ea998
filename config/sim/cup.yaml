# Simulated world for cup_train.csv (the sim frame source of ildvs-perception renders it).
# Written by: ildvs fit-scene data/demos/cup_train.csv --shape cylinder --object-height 0.09 -o config/sim/cup.yaml
# Fitted: object place, size and yaw, and the hand-eye ee_T_cam (86.1 deg about [0.098, -0.009, 0.995], offset 42, -47, -65 mm);
# fixed priors: the intrinsics (from controld.yaml), table z = 0.000 m, object height 0.090 m.
# Box residuals over 404 views (every 5-th sample): rms 20.52 px, worst 100.1 px.
# demo 0: rms 23.20 px, worst 70.1 px, final box within 48.6 px
# demo 1: rms 21.75 px, worst 59.1 px, final box within 35.5 px
# demo 2: rms 19.65 px, worst 100.1 px, final box within 21.9 px
# demo 3: rms 16.96 px, worst 46.4 px, final box within 15.6 px
camera:
  fx: 600
  fy: 600
  cx: 320
  cy: 240
  width: 640
  height: 480
  ee_T_cam:
    position_m: [0.04223604306, -0.04729802126, -0.06515203994]
    quaternion_wxyz: [0.7307332376, 0.06667933294, -0.006117716265, 0.6793713091]
table:
  height_m: 0
  centre_m: [0.4307033409, 0.001135206469]
  size_m: [1.2, 1.2]
  checker_m: 0.05
  colour_a_bgr: [150, 160, 170]
  colour_b_bgr: [120, 128, 136]
object:
  shape: cylinder
  size_m: [0.08031319736, 0.08031319736, 0.09]
  position_m: [0.4307033409, 0.001135206469]
  yaw_rad: 0
  colour_bgr: [40, 40, 200]
light:
  towards_light: [0.2822162605, 0.1881441737, 0.9407208684]
  ambient: 0.45
background_bgr: [70, 60, 55]
