# Simulated world for mouse_train.csv (the sim frame source of ildvs-perception renders it).
# Written by: ildvs fit-scene data/demos/mouse_train.csv data/demos/cup_train.csv --out-dir config/sim
# Hand-eye ee_T_cam (fitted): 89.9 deg about [0.022, -0.025, 0.999], offset 73.4, -28.3, -84.5 mm, shared by the tasks mouse (weight 0.269) cup (weight 0.057);
# all 808 views of 2 task(s): rms 12.97 px, worst 92.4 px.
# Fixed priors: the intrinsics (from controld.yaml).
# Fitted, with standard errors from the residuals' spread:
#   hand-eye rotation vector x rad 0.0346 +- 0.0021
#   hand-eye rotation vector y rad -0.0385 +- 0.0019
#   hand-eye rotation vector z rad 1.5690 +- 0.0032
#   hand-eye x m 0.0734 +- 0.0012
#   hand-eye y m -0.0283 +- 0.0011
#   hand-eye z m -0.0845 +- 0.0014
#   table height m -0.0147 +- 0.0015
#   mouse position x m 0.5218 +- 0.0006
#   mouse position y m -0.3538 +- 0.0006
#   mouse yaw rad 1.5639 +- 0.0041
#   mouse length m 0.1069 +- 0.0005
#   mouse width m 0.0481 +- 0.0003
#   cup position x m 0.4732 +- 0.0009
#   cup position y m 0.0003 +- 0.0010
#   cup rim diameter m 0.1064 +- 0.0007
#   cup bottom diameter m 0.0473 +- 0.0025
#   cup height m 0.0905 +- 0.0017
#   cup handle yaw rad 3.1145 +- 0.0143
#   cup handle bottom m 0.0000 +- 0.0070
#   cup handle top m 0.0905 +- 0.0041
#   cup handle reach m 0.0063 +- 0.0021
# Object (fitted): box 106.9 x 48.1 x 40.0 mm (height fixed), at 521.8, -353.8 mm, yaw 89.6 deg; table z = -0.0147 m.
# Object priors (fixed): object height 0.040 m.
# Box residuals over 404 views (every 5-th sample): rms 3.60 px, worst 12.3 px.
# demo 0: rms 3.07 px, worst 7.9 px, final box within 1.7 px; by quarter rms 3.0/3.9/3.4/1.5, worst 7/7/8/4
# demo 1: rms 3.58 px, worst 9.4 px, final box within 5.2 px; by quarter rms 3.6/4.1/2.7/3.8, worst 8/9/6/6
# demo 2: rms 3.04 px, worst 8.2 px, final box within 5.5 px; by quarter rms 4.0/3.2/2.0/2.6, worst 8/8/4/6
# demo 3: rms 4.53 px, worst 12.3 px, final box within 7.0 px; by quarter rms 4.6/4.8/3.4/5.1, worst 10/12/7/7
camera:
  fx: 609.18
  fy: 611.49
  cx: 315.01
  cy: 246.18
  width: 640
  height: 480
  ee_T_cam:
    position_m: [0.07343300082, -0.0283112201, -0.08447394813]
    quaternion_wxyz: [0.7074357223, 0.01556599753, -0.01733523247, 0.7063935789]
table:
  height_m: -0.01473736166
  centre_m: [0.521788626, -0.3537989225]
  size_m: [1.2, 1.2]
  checker_m: 0.05
  colour_a_bgr: [150, 160, 170]
  colour_b_bgr: [120, 128, 136]
object:
  shape: box
  size_m: [0.10690004, 0.04813905307, 0.04]
  position_m: [0.521788626, -0.3537989225]
  yaw_rad: 1.563880367
  colour_bgr: [40, 40, 200]
light:
  towards_light: [0.2822162605, 0.1881441737, 0.9407208684]
  ambient: 0.45
background_bgr: [70, 60, 55]
