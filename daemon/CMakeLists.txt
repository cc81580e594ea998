# ildvs-controld: the thin shell around shared/control (threads, RT set-up, DDS, supervisor, main). The shell's
# pieces are a library too, so tests drive the real loop body and the real config schema.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMD REQUIRED IMPORTED_TARGET libsystemd)
find_package(nlohmann_json 3 REQUIRED)  # the timing report

# The daemon's config schema (config/controld.yaml and its bus: section): reads, checks and prints it. A library of
# its own, below the shell, so the tools (`ildvs demo`'s run configs, evaluate, fault) read and write the daemon's
# files with the daemon's code; nothing in shared/ depends on it.
add_library(ildvs_controld_config STATIC controld_config.cpp bus_section.cpp)
target_include_directories(ildvs_controld_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ildvs_controld_config PUBLIC
  ildvs_control ildvs_bus ildvs_bus_io ildvs_config ildvs_camera_config ildvs_command ildvs_dds ildvs_node ildvs_safety
  yaml-cpp)
ildvs_defaults(ildvs_controld_config)

add_library(ildvs_controld_shell STATIC
  bus_factory.cpp control_loop.cpp supervisor.cpp wire.cpp dds_io.cpp timing_report.cpp command_lanes.cpp)
target_include_directories(ildvs_controld_shell PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ildvs_controld_shell PUBLIC
  ildvs_controld_config ildvs_control ildvs_ipc ildvs_bus ildvs_bus_io ildvs_config ildvs_camera_config ildvs_command ildvs_dds ildvs_wire ildvs_node
  ildvs_clock ildvs_rt ildvs_stats ildvs_fileio nlohmann_json::nlohmann_json Threads::Threads)
ildvs_defaults(ildvs_controld_shell)

ildvs_executable(ildvs-controld SOURCES main.cpp DEPS ildvs_controld_shell ildvs_cli PkgConfig::SYSTEMD)
