#pragma once
/// \file ToolMesh.hh
/// The tool surface: a closed triangle mesh with double-precision points and face normals.
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/Mesh/Traits.hh>

#include <hexcut/Core/Types.hh>

#include <sstream>
#include <string>

namespace hexcut {

struct ToolMeshTraits : OpenMesh::DefaultTraitsDouble {
  // Status lets the importer mark faces it had to split off (non-manifold input).
  VertexAttributes(OpenMesh::Attributes::Status);
  EdgeAttributes(OpenMesh::Attributes::Status);
  FaceAttributes(OpenMesh::Attributes::Normal | OpenMesh::Attributes::Status);
};

using ToolMesh = OpenMesh::TriMesh_ArrayKernelT<ToolMeshTraits>;

namespace detail {
/// OpenMesh point -> Eigen.
template <class PointT>
inline Vec3 tool_vec3(const PointT& _p) { return Vec3(double(_p[0]), double(_p[1]), double(_p[2])); }
inline std::string tool_fmt_point(const Vec3& _p) {
  std::ostringstream s;
  s.precision(9);
  s << "(" << _p[0] << ", " << _p[1] << ", " << _p[2] << ")";
  return s.str();
}

} // namespace detail

} // namespace hexcut
