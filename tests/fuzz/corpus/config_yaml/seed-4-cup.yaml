# Simulated world for cup_train.csv (the sim frame source of ildvs-perception renders it).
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
# Object (fitted): cup: rim diameter 106.4 mm, bottom 47.3 mm, height 90.5 mm, at 473.2, 0.3 mm; handle towards 178.4 deg, 0.0-90.5 mm above the table, reaching 6.3 mm; table z = -0.0147 m.
# Object priors (fixed): rim width 4.0 mm, floor 8.0 mm, handle thickness 12.0 mm.
# Opening (object.opening): centre 0.4732, 0.0003, 0.0758 m, inner radius 0.0492 m, rim 0.0040 m.
# Box residuals over 404 views (every 5-th sample): rms 17.98 px, worst 92.4 px.
# demo 0: rms 18.02 px, worst 63.2 px, final box within 31.2 px; by quarter rms 19.5/23.0/13.7/14.3, worst 63/62/45/33
# demo 1: rms 21.59 px, worst 69.2 px, final box within 26.3 px; by quarter rms 19.7/25.4/20.6/20.3, worst 56/69/59/44
# demo 2: rms 16.70 px, worst 92.4 px, final box within 15.3 px; by quarter rms 23.5/20.9/8.1/8.3, worst 74/92/15/15
# demo 3: rms 14.94 px, worst 62.4 px, final box within 12.8 px; by quarter rms 17.6/15.6/13.1/13.0, worst 62/46/30/32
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
  centre_m: [0.4731609308, 0.0002732442044]
  size_m: [1.2, 1.2]
  checker_m: 0.05
  colour_a_bgr: [150, 160, 170]
  colour_b_bgr: [120, 128, 136]
object:
  shape: cup
  size_m: [0.1064374535, 0.1064374535, 0.09054467172]
  position_m: [0.4731609308, 0.0002732442044]
  yaw_rad: 3.114469712
  colour_bgr: [40, 40, 200]
  cup:
    bottom_diameter_m: 0.04732362124
    rim_width_m: 0.004
    floor_m: 0.008
    handle: {bottom_m: 0, top_m: 0.09054467172, reach_m: 0.006278651984, thickness_m: 0.012}
  opening:  # derived: the circle inside the rim, base frame
    centre_m: [0.4731609308, 0.0002732442044, 0.07580731006]
    radius_m: 0.04921872677
light:
  towards_light: [0.2822162605, 0.1881441737, 0.9407208684]
  ambient: 0.45
background_bgr: [70, 60, 55]
