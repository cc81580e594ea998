# Strict YAML configuration reading (yaml-cpp): typed, ranged, line-numbered errors, unknown keys rejected; and
# the helpers every schema's printer writes its effective configuration with. Also where the configuration
# directory is (the checkout's for a binary of a build tree, else the installed one).
ildvs_library(ildvs_config SOURCES yaml_config.cpp yaml_print.cpp config_location.cpp DEPS yaml-cpp ildvs_core ildvs_names ildvs_fileio)
target_compile_definitions(ildvs_config PRIVATE ILDVS_CONFIG_DIR="${ILDVS_CONFIG_DIR}")
# The end-effector camera block (intrinsics, hand-eye) that the controller's and the simulated scene's
# configs share.
ildvs_library(ildvs_camera_config SOURCES camera_section.cpp DEPS ildvs_config ildvs_core)
# The injected detector faults' section (perception's faults:, the evaluation's detector_faults:).
ildvs_library(ildvs_detector_faults_config SOURCES detector_faults_section.cpp DEPS ildvs_config ildvs_vision)
