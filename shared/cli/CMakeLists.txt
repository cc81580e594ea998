# Command-line plumbing shared by every executable: argument parsing with --help, progress bars.
ildvs_library(ildvs_cli SOURCES args.cpp progress.cpp DEPS ildvs_text)
