# install() and the exported package config (find_package(hexcut) downstream).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY include/hexcut DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS hexcut hexcut_cgal hexcut_openmesh EXPORT hexcutTargets)
install(EXPORT hexcutTargets NAMESPACE hexcut:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hexcut)
configure_package_config_file(cmake/hexcutConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/hexcutConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hexcut)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/hexcutConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hexcutConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/hexcutConfigVersion.cmake
              cmake/hexcut_dependencies.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hexcut)
