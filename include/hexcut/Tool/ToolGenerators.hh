#pragma once
/// \file ToolGenerators.hh
/// Closed, outward-oriented tool surfaces built in code: a box and a z-axis cylinder (prism).
/// For examples, benchmarks and quick experiments without a CAD file.
#include <hexcut/Tool/ToolMesh.hh>
#include <cmath>

namespace hexcut {

/// The box [lo, hi], two triangles per side, normals outward.
inline ToolMesh make_box_tool(const Vec3& _lo, const Vec3& _hi) {
  ToolMesh m;
  ToolMesh::VertexHandle v[8];
  for (int i = 0; i < 8; ++i)
    v[i] = m.add_vertex(ToolMesh::Point(i & 1 ? _hi.x() : _lo.x(), i & 2 ? _hi.y() : _lo.y(), i & 4 ? _hi.z() : _lo.z()));
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (auto& q : quads) {
    m.add_face(v[q[0]], v[q[1]], v[q[2]]);
    m.add_face(v[q[0]], v[q[2]], v[q[3]]);
  }
  return m;
}

/// A cylinder of radius _r around the vertical line through (_cx, _cy), from _z0 to _z1, as a
/// prism with _n sides and fan-triangulated caps.
inline ToolMesh make_cylinder_tool(double _cx, double _cy, double _r, double _z0, double _z1, int _n = 64) {
  ToolMesh m;
  std::vector<ToolMesh::VertexHandle> b(_n), t(_n);
  for (int i = 0; i < _n; ++i) {
    double a = 2 * M_PI * i / _n;
    b[i] = m.add_vertex(ToolMesh::Point(_cx + _r * std::cos(a), _cy + _r * std::sin(a), _z0));
    t[i] = m.add_vertex(ToolMesh::Point(_cx + _r * std::cos(a), _cy + _r * std::sin(a), _z1));
  }
  auto cb = m.add_vertex(ToolMesh::Point(_cx, _cy, _z0)), ct = m.add_vertex(ToolMesh::Point(_cx, _cy, _z1));
  for (int i = 0; i < _n; ++i) {
    int j = (i + 1) % _n;
    m.add_face(b[i], b[j], t[j]);
    m.add_face(b[i], t[j], t[i]);
    m.add_face(cb, b[j], b[i]);
    m.add_face(ct, t[i], t[j]);
  }
  return m;
}

} // namespace hexcut
