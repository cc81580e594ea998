# The control-law core: camera model, box features, filters, interaction matrix, VS laws, SO(3), frames, schemes.
ildvs_library(ildvs_core
  SOURCES camera.cpp box_features.cpp interaction.cpp vs_law.cpp so3.cpp frames.cpp schemes.cpp feature_transport.cpp
  DEPS Eigen3::Eigen ildvs_names)
