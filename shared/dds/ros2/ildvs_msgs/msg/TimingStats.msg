# Percentiles of a loop's timing over the status window.
float64 p50_us
float64 p99_us
float64 max_us
