# The libraries both processes and the tools link. Pure code first: core/ and sim/ do no I/O.
add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(cli)
add_subdirectory(plot)
add_subdirectory(config)
add_subdirectory(bus)
add_subdirectory(node)
add_subdirectory(node_train)
