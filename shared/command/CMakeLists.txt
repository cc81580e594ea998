# Operator-command validation (pure: no DDS, no clock): verb + argument text -> typed command or a clear error.
ildvs_library(ildvs_command SOURCES command.cpp DEPS ildvs_core ildvs_clock)
