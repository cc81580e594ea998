# Percentiles and summaries of measured samples (pure): one definition for every timing report.
ildvs_library(ildvs_stats SOURCES summary.cpp)
