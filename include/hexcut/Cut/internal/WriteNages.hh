#pragma once
/// \file WriteNages.hh
/// NAGES as legacy VTK POLYDATA for ParaView: VERTICES for the points, LINES for ge and il
/// curves (polylines through their points), POLYGONS for the face patches (their tool
/// triangles inside the mesh); cell data `kind` = 0 gp, 1 ip, 2 ge, 3 il, 4 f.
#include <hexcut/Cut/internal/Nages.hh>
#include <hexcut/IO/IOCommon.hh>
#include <cstdio>
#include <filesystem>

namespace hexcut {

inline void write_nages_vtk(const std::string& _path, const Nages& _N, const ToolMesh& _tool) {
  std::vector<Vec3> pts;
  std::vector<int> vkind, lkind, pkind;
  std::vector<std::vector<int>> lines, polys;
  for (auto& p : _N.points) { pts.push_back(p.p); vkind.push_back(int(p.kind)); }
  for (auto& e : _N.edges) {
    std::vector<int> l;
    for (auto& p : e.curve.points()) { l.push_back(int(pts.size())); pts.push_back(p); }
    lines.push_back(l);
    lkind.push_back(int(e.kind));
  }
  for (auto& f : _N.faces)
    for (int t : f.tool_faces) {
      std::vector<int> poly;
      for (auto v : _tool.fv_range(ToolMesh::FaceHandle(t))) { poly.push_back(int(pts.size())); pts.push_back(to_vec3(_tool.point(v))); }
      polys.push_back(poly);
      pkind.push_back(int(NagesKind::f));
    }
  // through a temporary file, as the mesh writers: a failed write leaves nothing at _path
  detail::AtomicFile f(_path);
  std::string& out = f.buf();
  char line[128];
  auto put = [&](const char* _fmt, auto... _v) {
    std::snprintf(line, sizeof line, _fmt, _v...);
    out += line;
  };
  out += "# vtk DataFile Version 3.0\nhexcut NAGES\nASCII\nDATASET POLYDATA\n";
  put("POINTS %zu double\n", pts.size());
  for (auto& p : pts) put("%.17g %.17g %.17g\n", p.x(), p.y(), p.z());
  put("VERTICES %zu %zu\n", _N.points.size(), 2 * _N.points.size());
  for (std::size_t i = 0; i < _N.points.size(); ++i) put("1 %zu\n", i);
  std::size_t ls = 0, ps = 0;
  for (auto& l : lines) ls += l.size() + 1;
  for (auto& p : polys) ps += p.size() + 1;
  put("LINES %zu %zu\n", lines.size(), ls);
  for (auto& l : lines) { put("%zu", l.size()); for (int i : l) put(" %d", i); out += '\n'; f.maybe_flush(); }
  put("POLYGONS %zu %zu\n", polys.size(), ps);
  for (auto& p : polys) { put("%zu", p.size()); for (int i : p) put(" %d", i); out += '\n'; f.maybe_flush(); }
  // VTK orders polydata cells as verts, lines, polys
  put("CELL_DATA %zu\nSCALARS kind int 1\nLOOKUP_TABLE default\n", vkind.size() + lkind.size() + pkind.size());
  for (int k : vkind) put("%d\n", k);
  for (int k : lkind) put("%d\n", k);
  for (int k : pkind) put("%d\n", k);
  f.commit();
}

} // namespace hexcut
