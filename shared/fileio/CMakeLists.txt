# Whole-file writes that a crash or a full disk cannot tear: models, recordings' companions, reports; and
# whole-file reads for the text parsers.
ildvs_library(ildvs_fileio SOURCES atomic_file.cpp read_file.cpp)
