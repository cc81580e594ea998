# Whole-file writes that a crash or a full disk cannot tear: models, recordings' companions, reports.
ildvs_library(ildvs_fileio SOURCES atomic_file.cpp)
