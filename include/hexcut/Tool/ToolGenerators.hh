#pragma once
/// \file ToolGenerators.hh
/// Closed, outward-oriented tool surfaces built in code: a box, a z-axis cylinder (prism) and a
/// sphere.
/// For examples, benchmarks and quick experiments without a CAD file.
#include <hexcut/Tool/ToolMesh.hh>
#include <cmath>
#include <vector>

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

/// A sphere of radius _r around _c as a latitude-longitude triangulation: _slices meridians and
/// _stacks bands, fans at the poles on the z axis. An odd _stacks keeps every vertex ring off the
/// equator plane z = _c.z(), so a sphere centred on a mesh face (a dimple) cuts it in general
/// position instead of laying a polygon into it.
inline ToolMesh make_sphere_tool(const Vec3& _c, double _r, int _slices = 64, int _stacks = 33) {
  ToolMesh m;
  auto at = [&](double _theta, double _phi) {
    return m.add_vertex(ToolMesh::Point(_c.x() + _r * std::sin(_theta) * std::cos(_phi),
                                        _c.y() + _r * std::sin(_theta) * std::sin(_phi), _c.z() + _r * std::cos(_theta)));
  };
  const auto top = m.add_vertex(ToolMesh::Point(_c.x(), _c.y(), _c.z() + _r));
  std::vector<std::vector<ToolMesh::VertexHandle>> ring(_stacks - 1, std::vector<ToolMesh::VertexHandle>(_slices));
  for (int i = 1; i < _stacks; ++i)  // ring i at polar angle pi i / _stacks, from the top
    for (int j = 0; j < _slices; ++j) ring[i - 1][j] = at(M_PI * i / _stacks, 2 * M_PI * j / _slices);
  const auto bottom = m.add_vertex(ToolMesh::Point(_c.x(), _c.y(), _c.z() - _r));
  for (int j = 0; j < _slices; ++j) {
    const int k = (j + 1) % _slices;
    m.add_face(top, ring.front()[j], ring.front()[k]);
    for (int i = 0; i + 1 < _stacks - 1; ++i) {
      m.add_face(ring[i][j], ring[i + 1][j], ring[i + 1][k]);
      m.add_face(ring[i][j], ring[i + 1][k], ring[i][k]);
    }
    m.add_face(bottom, ring.back()[k], ring.back()[j]);
  }
  return m;
}

} // namespace hexcut
