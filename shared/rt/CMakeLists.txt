# Real-time set-up and absolute-time sleeps for the processes that run a timed loop (ildvs-controld, the bus
# tools, topic replay, the DDS latency bench): an adapter over the POSIX scheduling, memory-locking and clock
# calls, so that each is written once.
ildvs_library(ildvs_rt SOURCES rt_setup.cpp periodic_wakeup.cpp DEPS ildvs_clock Threads::Threads)
