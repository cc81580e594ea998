# Child processes for the tools and the tests: one spawner (posix_spawn, a pidfd for the exit, output to pipes
# or a log file, SIGTERM then SIGKILL). An adapter over the POSIX process calls.
ildvs_library(ildvs_process SOURCES child.cpp)
