# hexcut_openmesh_shim(<name> [IMPORTED])
#
# Creates the INTERFACE target <name> that links whichever OpenMesh core target the current
# find_package(OpenMesh) produced. OpenMesh's exported names vary between versions and
# packagings: OpenMesh::OpenMeshCore (newer configs), OpenMeshCore (Debian/Ubuntu config),
# OpenMesh::OpenMesh (CGAL's FindOpenMesh module) or only ${OPENMESH_LIBRARIES}.
#
# The build tree calls it with hexcut_openmesh; the installed hexcutConfig.cmake calls it with
# hexcut::openmesh IMPORTED, so the exported hexcut::hexcut never bakes in one OpenMesh name.
function(hexcut_openmesh_shim _name)
  if(TARGET ${_name})
    return()
  endif()
  if("IMPORTED" IN_LIST ARGN)
    add_library(${_name} INTERFACE IMPORTED)
  else()
    add_library(${_name} INTERFACE)
  endif()
  if(TARGET OpenMesh::OpenMeshCore)
    set(_libs OpenMesh::OpenMeshCore)
  elseif(TARGET OpenMeshCore)
    set(_libs OpenMeshCore)
  elseif(TARGET OpenMesh::OpenMesh)
    set(_libs OpenMesh::OpenMesh)
  elseif(OPENMESH_LIBRARIES)
    set(_libs ${OPENMESH_LIBRARIES})
    set(_incs ${OPENMESH_INCLUDE_DIRS} ${OPENMESH_INCLUDE_DIR})
  else()
    message(FATAL_ERROR "hexcut: OpenMesh was found but exports no usable target")
  endif()
  set_property(TARGET ${_name} PROPERTY INTERFACE_LINK_LIBRARIES "${_libs}")
  if(_incs)
    set_property(TARGET ${_name} PROPERTY INTERFACE_INCLUDE_DIRECTORIES "${_incs}")
  endif()
endfunction()
