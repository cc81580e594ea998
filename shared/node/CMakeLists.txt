# NODE inference (docs/design.md §3.5): the network, the state map, the model file codec and the run-time integrator. Eigen
# and the core only, so the control daemon links this without the trainer; zlib for the model file's CRC-32.
find_package(ZLIB REQUIRED)
ildvs_library(ildvs_node
  SOURCES dense.cpp mlp.cpp state_map.cpp envelope.cpp model.cpp node_integrator.cpp
  DEPS ildvs_core ildvs_fileio ZLIB::ZLIB)
# Fused multiply-add in the kernels' x86-64-v3 clones (ISO C++ mode turns contraction off by default); the kernels
# pass 32-byte vectors only between always-inlined helpers, so the psabi note does not apply.
set_source_files_properties(dense.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=fast;-Wno-psabi")
