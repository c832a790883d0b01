# install() and the exported package config: downstream
#   find_package(hexcut REQUIRED)                    # hexcut::hexcut and hexcut::cgal
#   find_package(hexcut REQUIRED COMPONENTS core)    # hexcut::hexcut only (no CGAL lookup)
# A package built with -DHEXCUT_WITH_CGAL=OFF has hexcut::hexcut only: find_package(hexcut) finds
# it without looking for CGAL, with hexcut_cgal_FOUND false; COMPONENTS cgal fails.
# hexcut is header-only and architecture independent, so the package lives under share/.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(HEXCUT_INSTALL_CMAKEDIR ${CMAKE_INSTALL_DATADIR}/cmake/hexcut CACHE STRING
    "Where to install hexcutConfig.cmake, relative to the prefix")
mark_as_advanced(HEXCUT_INSTALL_CMAKEDIR)

install(DIRECTORY include/hexcut DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# hexcut_openmesh is not exported: hexcut links it only in the build tree, and the installed
# config recreates it as hexcut::openmesh from the downstream OpenMesh (see CMakeLists.txt).
# A core-only build (HEXCUT_WITH_CGAL=OFF) exports hexcut::hexcut alone; its config then never
# looks for CGAL and reports the cgal component as not found.
if(HEXCUT_WITH_CGAL)
  install(TARGETS hexcut hexcut_cgal EXPORT hexcutTargets)
else()
  install(TARGETS hexcut EXPORT hexcutTargets)
endif()
install(EXPORT hexcutTargets NAMESPACE hexcut:: DESTINATION ${HEXCUT_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/hexcutConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/hexcutConfig.cmake
  INSTALL_DESTINATION ${HEXCUT_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/hexcutConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hexcutConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/hexcutConfigVersion.cmake
              cmake/hexcut_openmesh_shim.cmake
        DESTINATION ${HEXCUT_INSTALL_CMAKEDIR})
