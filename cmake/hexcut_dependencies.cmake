# Finds hexcut's dependencies for the build tree and gives OpenMesh one stable target name,
# hexcut_openmesh (see hexcut_openmesh_shim.cmake). The installed package repeats this with
# find_dependency() in hexcutConfig.cmake.
# OpenMesh is looked up before CGAL: CGAL prepends its own FindOpenMesh module to the module path.
# CGAL is needed only with HEXCUT_WITH_CGAL (the default): the core is Eigen + OpenMesh.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMesh REQUIRED)
# CGAL only for hexcut::cgal (HEXCUT_WITH_CGAL, CMakeLists.txt). CMAKE_DISABLE_FIND_PACKAGE_CGAL
# turns it off too (a normal variable: the cached option keeps what the user set).
if(HEXCUT_WITH_CGAL AND CMAKE_DISABLE_FIND_PACKAGE_CGAL)
  message(STATUS "hexcut: CMAKE_DISABLE_FIND_PACKAGE_CGAL is set: building as HEXCUT_WITH_CGAL=OFF")
  set(HEXCUT_WITH_CGAL OFF)
endif()
if(HEXCUT_WITH_CGAL)
  find_package(CGAL)
  if(NOT CGAL_FOUND)
    message(FATAL_ERROR "hexcut: CGAL not found (set CGAL_DIR), or configure with "
                        "-DHEXCUT_WITH_CGAL=OFF to build the core only")
  endif()
endif()

include(hexcut_openmesh_shim)
hexcut_openmesh_shim(hexcut_openmesh)

# oneTBB is optional: with it the parallel loops of hexcut (Core/Parallel.hh) run on all cores.
find_package(TBB QUIET)
if(TBB_FOUND AND TARGET TBB::tbb)
  set(HEXCUT_WITH_TBB_DEFAULT ON)
else()
  set(HEXCUT_WITH_TBB_DEFAULT OFF)
endif()
option(HEXCUT_WITH_TBB "Parallel loops with oneTBB" ${HEXCUT_WITH_TBB_DEFAULT})

# Exodus II is optional (Debian: libexodusii-dev): with it IO/Exodus.hh reads and writes .exo.
# It is a build-tree target for the CLI and the tests; a consumer links libexoIIv2c itself and
# defines HEXCUT_WITH_EXODUS.
find_path(HEXCUT_EXODUS_INCLUDE_DIR exodusII.h)
find_library(HEXCUT_EXODUS_LIBRARY NAMES exoIIv2c exodus)
find_library(HEXCUT_NETCDF_LIBRARY NAMES netcdf)
if(HEXCUT_EXODUS_INCLUDE_DIR AND HEXCUT_EXODUS_LIBRARY AND HEXCUT_NETCDF_LIBRARY)
  set(HEXCUT_WITH_EXODUS_DEFAULT ON)
else()
  set(HEXCUT_WITH_EXODUS_DEFAULT OFF)
endif()
option(HEXCUT_WITH_EXODUS "Exodus II reading and writing (libexodusii)" ${HEXCUT_WITH_EXODUS_DEFAULT})
