# The Debian package, ildvs_<version>_amd64.deb, built by `tools/package [BUILD_DIR]` (cpack in an existing build
# tree: it packages the binaries already built there). What goes in is cmake/IldvsInstall.cmake's components
# Runtime and Deb; the maintainer scripts, copyright and changelog are in package/ (docs/deploy.md).
set(_pkg ${PROJECT_BINARY_DIR}/package)
set(_pkg_source ${PROJECT_SOURCE_DIR}/package)

# cpack's install step would otherwise build the whole tree (tests and benchmarks) first; tools/package builds
# the four packaged binaries itself.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME ildvs)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "ildvs maintainers <maintainers@users.noreply.ildvs.example>")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${CPACK_PACKAGE_CONTACT}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "real-time IL-DVS visual-servoing robot controller")
# The long description (CPack puts the summary above it and indents each line).
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "Imitation-Learning-based Direct Visual Servoing for a robot arm with a camera
on its end effector: ildvs-controld runs the 1 kHz control loop,
ildvs-perception detects the object and publishes its box over DDS, and the
ildvs tool inspects topics and drives the robot bus. Each service runs as its
own system user under a hardened systemd unit; the configuration is in
/etc/ildvs. The detector model is a separate set-up step.")
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
# /etc/ildvs is an absolute destination: DESTDIR staging keeps it inside the package, and with DESTDIR the
# prefix is CPACK_INSTALL_PREFIX (whatever this build's CMAKE_INSTALL_PREFIX is).
set(CPACK_SET_DESTDIR ON)
set(CPACK_INSTALL_PREFIX /usr)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_INSTALL_CMAKE_PROJECTS "${PROJECT_BINARY_DIR};ildvs;Runtime;/;${PROJECT_BINARY_DIR};ildvs;Deb;/")
set(CPACK_STRIP_FILES ON)
# The libraries the binaries link (dpkg-shlibdeps), and systemd for sysusers and tmpfiles in postinst.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "systemd")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_PACKAGE_DIRECTORY ${PROJECT_BINARY_DIR}/package-out)

# Every file installed into ILDVS_CONFIG_DIR is a conffile: dpkg keeps an administrator's edits on upgrade.
set(_conffiles "")
foreach(file ${ILDVS_INSTALLED_CONFIG_FILES} perception.yaml)
  get_filename_component(name ${file} NAME)
  string(APPEND _conffiles "${ILDVS_CONFIG_DIR}/${name}\n")
endforeach()
file(CONFIGURE OUTPUT ${_pkg}/conffiles CONTENT "${_conffiles}")
foreach(script postinst prerm postrm)
  configure_file(${_pkg_source}/${script} ${_pkg}/${script} COPYONLY FILE_PERMISSIONS OWNER_READ OWNER_WRITE
    OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
endforeach()
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA "${_pkg}/conffiles;${_pkg}/postinst;${_pkg}/prerm;${_pkg}/postrm")

# /usr/share/doc/ildvs/copyright and changelog.gz (a native package: no upstream changelog beside it; gzip -9n:
# what lintian asks for, and reproducible).
configure_file(${_pkg_source}/copyright ${_pkg}/copyright @ONLY)
configure_file(${_pkg_source}/changelog.Debian ${_pkg}/changelog.Debian @ONLY)
execute_process(COMMAND gzip -9nc ${_pkg}/changelog.Debian OUTPUT_FILE ${_pkg}/changelog.gz
  RESULT_VARIABLE _gzip)
if(NOT _gzip EQUAL 0)
  message(FATAL_ERROR "gzip of ${_pkg}/changelog.Debian failed: ${_gzip}")
endif()
install(FILES ${_pkg}/copyright ${_pkg}/changelog.gz DESTINATION ${CMAKE_INSTALL_DOCDIR}
  COMPONENT Deb EXCLUDE_FROM_ALL)

include(CPack)
