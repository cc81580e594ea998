# The installed layout on the robot PC, in one place. Two ways to install, from the same build tree
# (docs/deploy.md):
#
# `cmake --install BUILD` (prefix: CMAKE_INSTALL_PREFIX, default /usr/local), the components Runtime and Local:
#   bin/                         ildvs-controld, ildvs-perception, ildvs, ildvs-simrobot
#   lib/systemd/system/          the two units, with this configuration's paths filled in
#   lib/sysusers.d/ildvs.conf    one user per service and the group that reads ILDVS_CONFIG_DIR
#   lib/tmpfiles.d/ildvs.conf    the state, log and security directories, and ILDVS_CONFIG_DIR copied from the
#                                defaults if it is missing (an edited one is never overwritten)
#   share/ildvs/config/          the default configuration (never edited in place)
#   share/ildvs/third_party_models/{nanodet,centernet}/   the converted detectors, when tools/fetch-models has
#                                made them (perception.yaml names nanodet/nanodet-416.pb)
#   share/doc/ildvs/             README and docs/
#
# The Debian package (`tools/package`, cmake/IldvsPackage.cmake), the components Runtime and Deb, prefix /usr: the
# same binaries, sysusers snippet and docs; units and tmpfiles snippet with /usr paths; the configuration straight
# into /etc/ildvs as conffiles (dpkg keeps edits on upgrade), so the tmpfiles snippet copies nothing; no model
# (a set-up step: its perception.yaml names ILDVS_PACKAGE_MODEL_DIR, where `cmake --install` with the default
# prefix puts it).
#
# systemd searches /usr/local/lib/{systemd/system,sysusers.d,tmpfiles.d} as well as /usr/lib, so the default
# prefix works as it is. lib/ is literal: systemd's directories are not multiarch library directories.
include(GNUInstallDirs)

set(ILDVS_PACKAGE_MODEL_DIR "/usr/local/share/ildvs/third_party_models")

install(TARGETS ildvs-controld ildvs-perception ildvs ildvs-simrobot RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  COMPONENT Runtime)
install(FILES ${PROJECT_SOURCE_DIR}/systemd/ildvs.sysusers.conf DESTINATION lib/sysusers.d RENAME ildvs.conf
  COMPONENT Runtime)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT Runtime)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT Runtime)

# Configures the units and the tmpfiles snippet into OUT for binaries in PREFIX/bin, docs in PREFIX/share/doc and
# the configuration in ILDVS_CONFIG_DIR; COPY_FROM, when given, is the default configuration tmpfiles copies.
function(ildvs_configure_system_files out prefix copy_from)
  set(ILDVS_BINDIR "${prefix}/${CMAKE_INSTALL_BINDIR}")
  set(ILDVS_DOCDIR "${prefix}/${CMAKE_INSTALL_DOCDIR}")
  if(copy_from)
    set(ILDVS_TMPFILES_CONFIG_COPY "C ${ILDVS_CONFIG_DIR} - - - - ${copy_from}")
  else()
    set(ILDVS_TMPFILES_CONFIG_COPY "# ${ILDVS_CONFIG_DIR} holds the package's conffiles: nothing to copy.")
  endif()
  foreach(unit ildvs-controld.service ildvs-perception.service)
    configure_file(${PROJECT_SOURCE_DIR}/systemd/${unit}.in ${out}/${unit} @ONLY)
  endforeach()
  configure_file(${PROJECT_SOURCE_DIR}/systemd/ildvs.tmpfiles.conf.in ${out}/ildvs.conf @ONLY)
endfunction()

# The default configuration. perception.yaml names the detector relative to the checkout
# (../third_party_models/...); an installed copy names MODEL_DIR instead, so that the copy in ILDVS_CONFIG_DIR
# still finds it.
set(_config ${PROJECT_SOURCE_DIR}/config)
set(ILDVS_INSTALLED_CONFIG_FILES
  ${_config}/controld.yaml ${_config}/dds.yaml ${_config}/cyclonedds-loopback.xml ${_config}/cyclonedds-network.xml
  ${_config}/bus.yaml ${_config}/ildvs.dbc ${_config}/coco.names)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_config}/perception.yaml)
file(READ ${_config}/perception.yaml _perception)
string(FIND "${_perception}" "../third_party_models/" _at)
if(_at EQUAL -1)
  message(FATAL_ERROR "config/perception.yaml no longer names ../third_party_models/: update cmake/IldvsInstall.cmake")
endif()
function(ildvs_write_perception_yaml out model_dir)
  string(REPLACE "../third_party_models/" "${model_dir}/" text "${_perception}")
  file(CONFIGURE OUTPUT ${out}/perception.yaml CONTENT "${text}" @ONLY)
endfunction()

# Local: `cmake --install`.
set(_local ${PROJECT_BINARY_DIR}/install)
set(_local_config_dir "${CMAKE_INSTALL_FULL_DATADIR}/ildvs/config")
ildvs_configure_system_files(${_local} "${CMAKE_INSTALL_PREFIX}" "${_local_config_dir}")
ildvs_write_perception_yaml(${_local} "${CMAKE_INSTALL_FULL_DATADIR}/ildvs/third_party_models")
install(FILES ${_local}/ildvs-controld.service ${_local}/ildvs-perception.service DESTINATION lib/systemd/system
  COMPONENT Local)
install(FILES ${_local}/ildvs.conf DESTINATION lib/tmpfiles.d COMPONENT Local)
install(FILES ${ILDVS_INSTALLED_CONFIG_FILES} ${_local}/perception.yaml
  DESTINATION ${CMAKE_INSTALL_DATADIR}/ildvs/config COMPONENT Local)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/third_party_models/nanodet ${PROJECT_SOURCE_DIR}/third_party_models/centernet
  DESTINATION ${CMAKE_INSTALL_DATADIR}/ildvs/third_party_models OPTIONAL COMPONENT Local)

# Deb: only the package installs it (EXCLUDE_FROM_ALL keeps it out of `cmake --install`).
set(_deb ${PROJECT_BINARY_DIR}/package)
ildvs_configure_system_files(${_deb} "/usr" "")
ildvs_write_perception_yaml(${_deb} "${ILDVS_PACKAGE_MODEL_DIR}")
install(FILES ${_deb}/ildvs-controld.service ${_deb}/ildvs-perception.service DESTINATION lib/systemd/system
  COMPONENT Deb EXCLUDE_FROM_ALL)
install(FILES ${_deb}/ildvs.conf DESTINATION lib/tmpfiles.d COMPONENT Deb EXCLUDE_FROM_ALL)
install(FILES ${ILDVS_INSTALLED_CONFIG_FILES} ${_deb}/perception.yaml DESTINATION ${ILDVS_CONFIG_DIR}
  COMPONENT Deb EXCLUDE_FROM_ALL)

include(IldvsPackage)
