#pragma once
/// \file WriteNages.hh
/// NAGES as legacy VTK POLYDATA for ParaView: VERTICES for the points, LINES for ge and il
/// curves (polylines through their points), POLYGONS for the face patches (their tool
/// triangles inside the mesh); cell data `kind` = 0 gp, 1 ip, 2 ge, 3 il, 4 f.
#include <hexcut/Cut/Nages.hh>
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
  const std::string tmp = _path + ".tmp";
  FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) throw IoError(_path, "", "cannot open for writing");
  std::fprintf(f, "# vtk DataFile Version 3.0\nhexcut NAGES\nASCII\nDATASET POLYDATA\nPOINTS %zu double\n", pts.size());
  for (auto& p : pts) std::fprintf(f, "%.17g %.17g %.17g\n", p.x(), p.y(), p.z());
  std::fprintf(f, "VERTICES %zu %zu\n", _N.points.size(), 2 * _N.points.size());
  for (std::size_t i = 0; i < _N.points.size(); ++i) std::fprintf(f, "1 %zu\n", i);
  std::size_t ls = 0, ps = 0;
  for (auto& l : lines) ls += l.size() + 1;
  for (auto& p : polys) ps += p.size() + 1;
  std::fprintf(f, "LINES %zu %zu\n", lines.size(), ls);
  for (auto& l : lines) { std::fprintf(f, "%zu", l.size()); for (int i : l) std::fprintf(f, " %d", i); std::fprintf(f, "\n"); }
  std::fprintf(f, "POLYGONS %zu %zu\n", polys.size(), ps);
  for (auto& p : polys) { std::fprintf(f, "%zu", p.size()); for (int i : p) std::fprintf(f, " %d", i); std::fprintf(f, "\n"); }
  // VTK orders polydata cells as verts, lines, polys
  std::fprintf(f, "CELL_DATA %zu\nSCALARS kind int 1\nLOOKUP_TABLE default\n", vkind.size() + lkind.size() + pkind.size());
  for (int k : vkind) std::fprintf(f, "%d\n", k);
  for (int k : lkind) std::fprintf(f, "%d\n", k);
  for (int k : pkind) std::fprintf(f, "%d\n", k);
  bool ok = std::fflush(f) == 0;
  ok = std::fclose(f) == 0 && ok;
  if (!ok) { std::remove(tmp.c_str()); throw IoError(_path, "", "write failed"); }
  std::filesystem::rename(tmp, _path);
}

} // namespace hexcut
