# Finds hexcut's dependencies for the build tree and gives OpenMesh one stable target name,
# hexcut_openmesh (see hexcut_openmesh_shim.cmake). The installed package repeats this with
# find_dependency() in hexcutConfig.cmake.
# OpenMesh is looked up before CGAL: CGAL prepends its own FindOpenMesh module to the module path.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMesh REQUIRED)
find_package(CGAL REQUIRED)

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
