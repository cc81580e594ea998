# Operator commands (pure: no DDS, no clock): validation of verb + argument text into a typed command or a clear
# error, who may command (one operator at a time) and how often (a token bucket).
ildvs_library(ildvs_command SOURCES command.cpp authority.cpp rate_limit.cpp DEPS ildvs_core ildvs_clock)
