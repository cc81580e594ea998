# Lock-free buffers between the RT thread and the rest of a process (header only).
ildvs_library(ildvs_ipc)
