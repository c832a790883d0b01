#pragma once
/// \file ReadMesh.hh
/// Hex mesh file reading and writing, the format chosen by the file name's extension:
/// ".vtk" (legacy VTK), ".vtu" (VTK XML), ".msh" (gmsh) or ".inp" (Abaqus / CalculiX),
/// case-insensitive.
///
///   MeshData m = hexcut::read_mesh("part.msh");
///   hexcut::write_mesh("part.vtk", m);
#include <hexcut/IO/Exodus.hh>
#include <hexcut/IO/ReadINP.hh>
#include <hexcut/IO/ReadMSH.hh>
#include <hexcut/IO/ReadVTK.hh>
#include <hexcut/IO/ReadVTU.hh>
#include <hexcut/IO/WriteINP.hh>
#include <hexcut/IO/WriteMSH.hh>
#include <hexcut/IO/WriteVTK.hh>
#include <hexcut/IO/WriteVTU.hh>

namespace hexcut {
namespace detail {

/// The extension, lower-case, with its dot ("" if none).
inline std::string mesh_extension(const std::string& _path) {
  std::string ext = std::filesystem::path(_path).extension().string();
  for (char& ch : ext)
    if (ch >= 'A' && ch <= 'Z') ch = char(ch - 'A' + 'a');
  return ext;
}

[[noreturn]] inline void unknown_mesh_extension(const std::string& _path, const std::string& _ext) {
  throw IoError(_path, "file name",
                (_ext.empty() ? std::string("no extension") : "unknown extension '" + _ext + "'") +
                    "; expected .vtk, .vtu, .msh, .inp or .exo");
}

} // namespace detail

/// Reads a hex mesh: legacy VTK (.vtk), VTK XML (.vtu), gmsh MSH 2.2/4.1 (.msh) or an Abaqus
/// deck (.inp).
/// Throws IoError.
inline MeshData read_mesh(const std::string& _path) {
  const std::string ext = detail::mesh_extension(_path);
  if (ext == ".vtk") return read_vtk(_path);
  if (ext == ".vtu") return read_vtu(_path);
  if (ext == ".msh") return read_msh(_path);
  if (ext == ".inp") return read_inp(_path);
  if (ext == ".exo" || ext == ".e") return read_exodus(_path);
  detail::unknown_mesh_extension(_path, ext);
}

/// Writes a hex mesh: ASCII legacy VTK (.vtk), binary VTK XML with sets as arrays (.vtu), gmsh
/// MSH 4.1 (.msh) or an Abaqus deck with its sets (.inp). Throws IoError.
inline void write_mesh(const std::string& _path, const MeshData& _m) {
  const std::string ext = detail::mesh_extension(_path);
  if (ext == ".vtk") return write_vtk(_path, _m);
  if (ext == ".vtu") return write_vtu(_path, _m);
  if (ext == ".msh") return write_msh(_path, _m);
  if (ext == ".inp") return write_inp(_path, _m);
  if (ext == ".exo" || ext == ".e") return write_exodus(_path, _m);
  detail::unknown_mesh_extension(_path, ext);
}

} // namespace hexcut
