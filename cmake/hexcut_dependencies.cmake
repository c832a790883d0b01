# Finds hexcut's dependencies for the build tree and gives OpenMesh one stable target name,
# hexcut_openmesh (see hexcut_openmesh_shim.cmake). The installed package repeats this with
# find_dependency() in hexcutConfig.cmake.
# OpenMesh is looked up before CGAL: CGAL prepends its own FindOpenMesh module to the module path.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMesh REQUIRED)
find_package(CGAL REQUIRED)

include(hexcut_openmesh_shim)
hexcut_openmesh_shim(hexcut_openmesh)
