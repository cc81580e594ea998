# The process clocks (header only): monotonic_ns(), realtime_ns(), ClockFn.
ildvs_library(ildvs_clock)
