# The installed layout on the robot PC (`cmake --install`; README: Deploying on the robot PC), in one place:
#   bin/                         ildvs-controld, ildvs-perception, ildvs, ildvs-simrobot
#   lib/systemd/system/          the two units, with this configuration's paths filled in
#   lib/sysusers.d/ildvs.conf    the unprivileged user the units run as
#   lib/tmpfiles.d/ildvs.conf    /var/lib/ildvs, and ILDVS_CONFIG_DIR copied from the defaults if it is missing
#   share/ildvs/config/          the default configuration (never edited in place)
#   share/ildvs/third_party_models/centernet/   the converted detector, when tools/fetch-models has made it
#   share/doc/ildvs/             README and docs/
# systemd searches /usr/local/lib/{systemd/system,sysusers.d,tmpfiles.d} as well as /usr/lib, so the default
# prefix works as it is. lib/ is literal: systemd's directories are not multiarch library directories.
include(GNUInstallDirs)

set(ILDVS_BINDIR "${CMAKE_INSTALL_FULL_BINDIR}")
set(ILDVS_DOCDIR "${CMAKE_INSTALL_FULL_DOCDIR}")
set(ILDVS_DEFAULT_CONFIG_DIR "${CMAKE_INSTALL_FULL_DATADIR}/ildvs/config")
set(ILDVS_MODEL_DIR "${CMAKE_INSTALL_FULL_DATADIR}/ildvs/third_party_models")

install(TARGETS ildvs-controld ildvs-perception ildvs ildvs-simrobot RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

set(_generated ${PROJECT_BINARY_DIR}/install)
foreach(unit ildvs-controld.service ildvs-perception.service)
  configure_file(${PROJECT_SOURCE_DIR}/systemd/${unit}.in ${_generated}/${unit} @ONLY)
  install(FILES ${_generated}/${unit} DESTINATION lib/systemd/system)
endforeach()
configure_file(${PROJECT_SOURCE_DIR}/systemd/ildvs.tmpfiles.conf.in ${_generated}/ildvs.tmpfiles.conf @ONLY)
install(FILES ${_generated}/ildvs.tmpfiles.conf DESTINATION lib/tmpfiles.d RENAME ildvs.conf)
install(FILES ${PROJECT_SOURCE_DIR}/systemd/ildvs.sysusers.conf DESTINATION lib/sysusers.d RENAME ildvs.conf)

# The default configuration. perception.yaml names the detector relative to the checkout
# (../third_party_models/...); the installed copy names the installed model, so that the copy in
# ILDVS_CONFIG_DIR still finds it.
set(_config ${PROJECT_SOURCE_DIR}/config)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_config}/perception.yaml)
file(READ ${_config}/perception.yaml _perception)
string(FIND "${_perception}" "../third_party_models/" _at)
if(_at EQUAL -1)
  message(FATAL_ERROR "config/perception.yaml no longer names ../third_party_models/: update cmake/IldvsInstall.cmake")
endif()
string(REPLACE "../third_party_models/" "${ILDVS_MODEL_DIR}/" _perception "${_perception}")
file(WRITE ${_generated}/perception.yaml "${_perception}")
install(FILES
  ${_config}/controld.yaml ${_config}/dds.yaml ${_config}/cyclonedds-loopback.xml ${_config}/cyclonedds-network.xml
  ${_config}/bus.yaml ${_config}/ildvs.dbc ${_config}/coco.names ${_generated}/perception.yaml
  DESTINATION ${CMAKE_INSTALL_DATADIR}/ildvs/config)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/third_party_models/centernet
  DESTINATION ${CMAKE_INSTALL_DATADIR}/ildvs/third_party_models OPTIONAL)

install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
