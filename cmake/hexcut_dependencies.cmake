# Finds hexcut's dependencies and gives OpenMesh one stable target name, hexcut_openmesh,
# because OpenMesh's exported names vary between versions (OpenMesh::OpenMeshCore, OpenMeshCore,
# or only ${OPENMESH_LIBRARIES} from a Find module).
include(CMakeFindDependencyMacro)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMesh REQUIRED)
find_package(CGAL REQUIRED)

if(NOT TARGET hexcut_openmesh)
  add_library(hexcut_openmesh INTERFACE)
  if(TARGET OpenMesh::OpenMeshCore)
    target_link_libraries(hexcut_openmesh INTERFACE OpenMesh::OpenMeshCore)
  elseif(TARGET OpenMeshCore)
    target_link_libraries(hexcut_openmesh INTERFACE OpenMeshCore)
  elseif(OPENMESH_LIBRARIES)
    target_link_libraries(hexcut_openmesh INTERFACE ${OPENMESH_LIBRARIES})
    target_include_directories(hexcut_openmesh INTERFACE ${OPENMESH_INCLUDE_DIRS})
  else()
    message(FATAL_ERROR "hexcut: OpenMesh was found but exports no usable target")
  endif()
endif()
