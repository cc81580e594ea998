# ildvs-controld: the thin shell around shared/control (threads, RT set-up, DDS, supervisor, main). The shell's
# pieces are a library too, so tests drive the real loop body and the real config schema.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMD REQUIRED IMPORTED_TARGET libsystemd)
find_package(nlohmann_json 3 REQUIRED)  # the timing report

add_library(ildvs_controld_shell STATIC
  controld_config.cpp bus_factory.cpp control_loop.cpp supervisor.cpp wire.cpp dds_io.cpp timing_report.cpp
  command_lanes.cpp)
target_include_directories(ildvs_controld_shell PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ildvs_controld_shell PUBLIC
  ildvs_control ildvs_ipc ildvs_bus ildvs_bus_io ildvs_config ildvs_camera_config ildvs_command ildvs_dds ildvs_wire ildvs_node
  ildvs_clock ildvs_rt ildvs_stats ildvs_fileio nlohmann_json::nlohmann_json Threads::Threads)
ildvs_defaults(ildvs_controld_shell)

ildvs_executable(ildvs-controld SOURCES main.cpp DEPS ildvs_controld_shell ildvs_cli PkgConfig::SYSTEMD)
target_compile_definitions(ildvs-controld PRIVATE ILDVS_CONFIG_DIR="${ILDVS_CONFIG_DIR}")
