#pragma once
/// \file ToolMesh.hh
/// The tool surface: a closed triangle mesh with double-precision points and face normals.
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/Mesh/Traits.hh>
#include <OpenMesh/Core/System/omstream.hh>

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

/// While alive, OpenMesh prints nothing on its streams (omerr, omout, omlog): its add_face
/// reports every face it cannot link ("complex vertex", "patch re-linking failed"), which
/// hexcut handles itself and reports, if at all, in one line of its own. Nests: each one
/// restores what it found.
class QuietOpenMesh {
public:
  QuietOpenMesh() : err_(omerr().is_enabled()), out_(omout().is_enabled()), log_(omlog().is_enabled()) {
    omerr().disable();
    omout().disable();
    omlog().disable();
  }
  ~QuietOpenMesh() {
    if (err_) omerr().enable();
    if (out_) omout().enable();
    if (log_) omlog().enable();
  }
  QuietOpenMesh(const QuietOpenMesh&) = delete;
  QuietOpenMesh& operator=(const QuietOpenMesh&) = delete;

private:
  bool err_, out_, log_;
};

} // namespace detail

} // namespace hexcut
