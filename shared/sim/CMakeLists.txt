# Simulators around the core (no I/O): the point-feature closed loop, the scene of the simulated camera (table,
# object, silhouette boxes, ray casting) and its fit to demonstrations.
ildvs_library(ildvs_sim
  SOURCES point_servo.cpp box_camera.cpp polygon2d.cpp cup_geometry.cpp scene.cpp ray_object.cpp least_squares.cpp
          object_parameters.cpp scene_fit.cpp fit_report.cpp
  DEPS ildvs_core)
# The simulated camera's renderer: needs OpenCV, so it is kept out of the pure ildvs_sim.
ildvs_library(ildvs_sim_render SOURCES render.cpp DEPS ildvs_sim opencv_core)
# The simulated world's YAML file (camera + scene).
ildvs_library(ildvs_sim_scene SOURCES scene_file.cpp DEPS ildvs_sim ildvs_camera_config)
