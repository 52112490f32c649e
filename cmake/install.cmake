# What is installed, in two components (two .deb packages with CPack):
#   runtime  the `windpitch` program, its helper, the DISCON library, config/,
#            the console's page, the plot tool, the licence        -> windpitch
#   dev      the pure libraries (no DDS) with their headers and the CMake
#            package: find_package(windpitch) gives windpitch::core,
#            windpitch::control, windpitch::plant, windpitch::monitor and
#            windpitch::study                                        -> windpitch-dev
include(CMakePackageConfigHelpers)

install(TARGETS windpitch RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
install(TARGETS windpitch_raw_pingpong RUNTIME DESTINATION ${WINDPITCH_INSTALL_LIBEXECDIR} COMPONENT runtime)
install(TARGETS windpitch_discon LIBRARY DESTINATION ${WINDPITCH_INSTALL_PLUGINDIR} COMPONENT runtime)
install(DIRECTORY config/ DESTINATION ${WINDPITCH_INSTALL_DATADIR}/config COMPONENT runtime)
install(DIRECTORY services/console/web/ DESTINATION ${WINDPITCH_INSTALL_DATADIR}/console COMPONENT runtime)
install(PROGRAMS tools/plot/windpitch_plot.py DESTINATION ${WINDPITCH_INSTALL_DATADIR}/plot COMPONENT runtime)
install(FILES LICENSE README.md CITATION.cff services/systemd/site.env.example DESTINATION ${CMAKE_INSTALL_DOCDIR}
        COMPONENT runtime)
# systemd units for hosts without containers, and their user (the .deb's postinst makes it).
file(GLOB windpitch_units services/systemd/*.service services/systemd/*.target)
install(FILES ${windpitch_units} DESTINATION lib/systemd/system COMPONENT runtime)
install(FILES services/systemd/windpitch.sysusers DESTINATION lib/sysusers.d RENAME windpitch.conf COMPONENT runtime)

set(pure_libraries core control plant monitor study)
foreach(name ${pure_libraries})
  set_target_properties(windpitch_${name} PROPERTIES EXPORT_NAME ${name})
  install(TARGETS windpitch_${name} EXPORT windpitchTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY ${name}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev)
endforeach()
install(FILES ${PROJECT_BINARY_DIR}/core/include/windpitch/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/windpitch COMPONENT dev)
install(EXPORT windpitchTargets NAMESPACE windpitch:: DESTINATION ${WINDPITCH_INSTALL_CMAKEDIR} COMPONENT dev)

set(WINDPITCH_CONFIG_INSTALL_DIR ${WINDPITCH_INSTALL_DATADIR}/config)
configure_package_config_file(cmake/windpitchConfig.cmake.in ${PROJECT_BINARY_DIR}/windpitchConfig.cmake
                              INSTALL_DESTINATION ${WINDPITCH_INSTALL_CMAKEDIR}
                              PATH_VARS WINDPITCH_CONFIG_INSTALL_DIR)
# 0.x: a minor version may break the libraries' API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/windpitchConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/windpitchConfig.cmake ${PROJECT_BINARY_DIR}/windpitchConfigVersion.cmake
        DESTINATION ${WINDPITCH_INSTALL_CMAKEDIR} COMPONENT dev)

# `cpack -G DEB` in the build tree: windpitch_VERSION_ARCH.deb and
# windpitch-dev_VERSION_ARCH.deb, their library dependencies found by
# dpkg-shlibdeps.
set(CPACK_PACKAGE_NAME windpitch)
set(CPACK_PACKAGE_VENDOR "The windpitch developers")
set(CPACK_PACKAGE_CONTACT "The windpitch developers <windpitch@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime dev)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://doi.org/10.3390/act11040102")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME windpitch)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS "libjs-chart.js")  # the console's charts (beside shlibdeps' libraries)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_RECOMMENDS "python3, python3-matplotlib")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_CONTROL_EXTRA ${PROJECT_SOURCE_DIR}/services/systemd/postinst)
# (CPack puts the project's description first, as the synopsis of both.)
set(CPACK_DEBIAN_RUNTIME_DESCRIPTION "The plant simulator, the pitch controller (MNACC and baselines), the
constraint monitor and the web console of windpitch, as DDS services on
Fast DDS or Cyclone DDS; the in-process simulation and Monte-Carlo study;
a DISCON controller library for OpenFAST.")
set(CPACK_DEBIAN_DEV_PACKAGE_NAME windpitch-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS "windpitch (= ${PROJECT_VERSION}), libyaml-cpp-dev, libeigen3-dev, nlohmann-json3-dev")
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEV_DESCRIPTION "Development files: static libraries and headers of windpitch's pitch
laws, benchmark turbine model, monitor checks and closed-loop study, with no
DDS, and the CMake package: find_package(windpitch) gives windpitch::control
and friends.")
include(CPack)
