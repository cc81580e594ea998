# Simulated world for mouse_train.csv (the sim frame source of ildvs-perception renders it).
# Written by: ildvs fit-scene data/demos/mouse_train.csv --shape box --object-height 0.04 -o config/sim/mouse.yaml
# Fitted: object place, size and yaw, and the hand-eye ee_T_cam (90.5 deg about [0.008, -0.011, 1.000], offset 81, -38, -62 mm);
# fixed priors: the intrinsics (from controld.yaml), table z = 0.000 m, object height 0.040 m.
# Box residuals over 404 views (every 5-th sample): rms 3.33 px, worst 12.9 px.
# demo 0: rms 2.79 px, worst 6.7 px, final box within 2.0 px
# demo 1: rms 3.35 px, worst 9.6 px, final box within 5.7 px
# demo 2: rms 2.64 px, worst 7.5 px, final box within 3.9 px
# demo 3: rms 4.27 px, worst 12.9 px, final box within 7.0 px
camera:
  fx: 600
  fy: 600
  cx: 320
  cy: 240
  width: 640
  height: 480
  ee_T_cam:
    position_m: [0.08075247635, -0.03790363135, -0.06205190697]
    quaternion_wxyz: [0.7038391152, 0.006025138775, -0.007621342317, 0.7102929767]
table:
  height_m: 0
  centre_m: [0.5165149518, -0.3548552006]
  size_m: [1.2, 1.2]
  checker_m: 0.05
  colour_a_bgr: [150, 160, 170]
  colour_b_bgr: [120, 128, 136]
object:
  shape: box
  size_m: [0.1002587548, 0.04540093268, 0.04]
  position_m: [0.5165149518, -0.3548552006]
  yaw_rad: 1.541366943
  colour_bgr: [40, 40, 200]
light:
  towards_light: [0.2822162605, 0.1881441737, 0.9407208684]
  ambient: 0.45
background_bgr: [70, 60, 55]
