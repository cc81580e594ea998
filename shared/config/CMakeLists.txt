# Strict YAML configuration reading (yaml-cpp): typed, ranged, line-numbered errors, unknown keys rejected.
ildvs_library(ildvs_config SOURCES yaml_config.cpp DEPS yaml-cpp)
# The end-effector camera block (intrinsics, hand-eye) that the controller's and the simulated scene's
# configs share.
ildvs_library(ildvs_camera_config SOURCES camera_section.cpp DEPS ildvs_config ildvs_core)
