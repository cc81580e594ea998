# PNG line plots (OpenCV drawing) for tools: loss curves, trajectories, error norms.
ildvs_library(ildvs_plot SOURCES plot.cpp DEPS ildvs_fileio opencv_core opencv_imgproc opencv_imgcodecs)
