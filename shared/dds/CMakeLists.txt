# DDS: the wire types (IDL compiled by idlc at build time), the topic table with QoS, a thin RAII layer over the
# Cyclone C API, settings (config/dds.yaml) and JSON encoding of samples for the tools.
find_package(CycloneDDS REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# idlc emits C (docs/design.md §4.1): ildvs_msgs.h/.c in this build folder.
idlc_generate(TARGET ildvs_msgs_idl FILES ${CMAKE_CURRENT_SOURCE_DIR}/idl/ildvs_msgs.idl)

ildvs_library(ildvs_dds
  SOURCES error.cpp qos.cpp layout.cpp topics.cpp settings.cpp security.cpp security_mode.cpp network_scope.cpp entity.cpp sample_json.cpp rate_stats.cpp record_file.cpp
  DEPS CycloneDDS::ddsc nlohmann_json::nlohmann_json ildvs_config ildvs_command ildvs_clock ildvs_names ildvs_fileio yaml-cpp)
# The generated C is compiled once, here, with its own (C) flags; consumers get its header through ildvs_dds.
target_link_libraries(ildvs_dds PRIVATE ildvs_msgs_idl)
target_include_directories(ildvs_dds PUBLIC ${CMAKE_CURRENT_BINARY_DIR})

# DDS Security: the plugins of Debian's Cyclone DDS sit in a private library folder, so they are found here, at
# configure time, and given to the C++ as full paths (security.cpp; Cyclone dlopens them per participant).
set(ILDVS_DDS_SECURITY_PLUGIN_DIR "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/libddsc0debian")
foreach(plugin auth ac crypto)
  string(TOUPPER ${plugin} upper)
  find_library(ILDVS_DDS_SECURITY_${upper}_LIB NAMES dds_security_${plugin}
    HINTS ${ILDVS_DDS_SECURITY_PLUGIN_DIR} NO_DEFAULT_PATH)
  if(NOT ILDVS_DDS_SECURITY_${upper}_LIB)
    message(FATAL_ERROR "Cyclone DDS security plugin libdds_security_${plugin}.so not found in "
      "${ILDVS_DDS_SECURITY_PLUGIN_DIR} (Debian package libddsc0debian; tools/install-deps)")
  endif()
endforeach()
target_compile_definitions(ildvs_dds PRIVATE
  ILDVS_DDS_SECURITY_AUTH_LIB="${ILDVS_DDS_SECURITY_AUTH_LIB}"
  ILDVS_DDS_SECURITY_AC_LIB="${ILDVS_DDS_SECURITY_AC_LIB}"
  ILDVS_DDS_SECURITY_CRYPTO_LIB="${ILDVS_DDS_SECURITY_CRYPTO_LIB}")
