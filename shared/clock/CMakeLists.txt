# The process clocks (header only): monotonic_ns(), realtime_ns(), ClockFn, and overflow-safe elapsed_ns().
ildvs_library(ildvs_clock)
