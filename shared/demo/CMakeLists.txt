# The closed-loop demo's pure parts: the run summary from status samples.
ildvs_library(ildvs_demo SOURCES run_summary.cpp DEPS ildvs_core ildvs_control)
