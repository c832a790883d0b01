#pragma once
/// \file BoundaryModel.hh
/// A snapshot of the input mesh's boundary as geometry: its patches (flat or smooth regions
/// between sharp edges), sharp edges as curves, corners, and a triangulation the intersection
/// kernel can search. Cutting must keep every untouched boundary node on it: nodes slide on
/// their patch, along their sharp curve, or stay put at a corner.
#include <hexcut/Core/HexMeshT.hh>
#include <hexcut/Geometry/Curve.hh>
#include <hexcut/Tool/ToolMesh.hh>
#include <cmath>
#include <memory>
#include <queue>

namespace hexcut {

/// What a node is bound to while it moves.
struct NodeConstraint {
  /// NearBoundary: within a tolerance of the input boundary, not on it. Used for the inner twin of
  /// a junction where intersection lines meet at a narrow angle: on the boundary its pillow
  /// edge would run along a sharp edge and flatten the hex at the junction.
  /// NearToolCurve / NearPoint: within a tolerance of a NAGES curve or point, on the surface
  /// that carries it (the tool for ge and gp, the input boundary for il and ip). The validity
  /// fallback loosens a feature this way before it gives it up (Relaxation.hh).
  enum Kind : unsigned char { Free = 0, Fixed, ToolPatch, ToolCurve, MeshPatch, MeshCurve, NearBoundary, NearToolCurve, NearPoint };
  Kind kind = Free;
  int id = -1;      ///< patch or curve id (in the tool's or the mesh boundary's numbering)
  double s = 0.0;   ///< arc-length parameter on a curve (a hint for the next projection)
};

inline Vec3 to_vec3(const OpenMesh::Vec3d& _p) { return Vec3(_p[0], _p[1], _p[2]); }

template <class Mesh>
struct BoundaryModelT {
  std::vector<int> bface_of_face;            ///< face handle -> boundary face index, or -1
  std::vector<FaceHandle> bfaces;            ///< boundary faces of the input mesh
  std::vector<Vec3> normal;                  ///< unit normal per boundary face (outward)
  std::vector<int> patch;                    ///< patch per boundary face
  int n_patches = 0;
  std::vector<unsigned char> edge_sharp;     ///< per edge handle: boundary edge with dihedral > angle
  std::vector<int> vertex_sharp_degree;      ///< per vertex: number of sharp edges at it
  std::vector<Curve> sharp_curves;           ///< chains of sharp edges between corners
  std::vector<NodeConstraint> vertex_constraint;  ///< how each input boundary node may move
  ToolMesh surface;                          ///< boundary as triangles (2 per quad), for projection
  std::vector<int> surface_face_patch;       ///< patch of each surface triangle
  std::vector<int> surface_face_bface;       ///< boundary face of each surface triangle
  double h = 0.0;                            ///< mean edge length of the mesh

  int bface_index(FaceHandle _f) const { return bface_of_face[_f.idx()]; }
};

namespace detail {
inline Vec3 quad_normal(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  Vec3 n = (c - a).cross(d - b);
  double l = n.norm();
  return l > 0 ? Vec3(n / l) : Vec3(0, 0, 0);
}
}  // namespace detail

/// Mean edge length of the live cells' edges.
template <class Mesh>
double mean_edge_length(const Mesh& _m) {
  double sum = 0;
  std::size_t n = 0;
  for (EdgeHandle e : _m.edges()) {
    auto ev = _m.edge_vertices(e);
    sum += (_m.point(ev[0]) - _m.point(ev[1])).norm();
    ++n;
  }
  return n ? sum / double(n) : 0.0;
}

template <class Mesh>
BoundaryModelT<Mesh> build_boundary_model(const Mesh& _m, double _angle_deg = 30.0) {
  BoundaryModelT<Mesh> B;
  B.h = mean_edge_length(_m);
  B.bface_of_face.assign(_m.n_faces(), -1);
  for (FaceHandle f : _m.boundary_faces()) {
    B.bface_of_face[f.idx()] = int(B.bfaces.size());
    B.bfaces.push_back(f);
    auto fv = _m.face_vertices(f);
    B.normal.push_back(detail::quad_normal(_m.point(fv[0]), _m.point(fv[1]), _m.point(fv[2]), _m.point(fv[3])));
  }
  const double cos_lim = std::cos(_angle_deg * M_PI / 180.0);
  B.edge_sharp.assign(_m.n_edges(), 0);
  B.vertex_sharp_degree.assign(_m.n_vertices(), 0);
  for (EdgeHandle e : _m.edges()) {
    if (!_m.is_boundary(e)) continue;
    int a = -1, b = -1, nb = 0;
    for (FaceHandle f : _m.edge_faces(e)) {
      int bi = B.bface_index(f);
      if (bi < 0) continue;
      (nb++ == 0 ? a : b) = bi;
    }
    // A non-manifold boundary edge (4 faces) is always treated as sharp.
    bool sharp = nb != 2 || B.normal[a].dot(B.normal[b]) < cos_lim;
    if (sharp) {
      B.edge_sharp[e.idx()] = 1;
      for (auto v : _m.edge_vertices(e)) ++B.vertex_sharp_degree[v.idx()];
    }
  }
  // patches: flood fill over boundary faces across non-sharp edges
  B.patch.assign(B.bfaces.size(), -1);
  for (std::size_t s = 0; s < B.bfaces.size(); ++s) {
    if (B.patch[s] >= 0) continue;
    std::vector<int> stack{int(s)};
    B.patch[s] = B.n_patches;
    while (!stack.empty()) {
      int bi = stack.back();
      stack.pop_back();
      auto fv = _m.face_vertices(B.bfaces[bi]);
      for (int i = 0; i < 4; ++i) {
        EdgeHandle e = _m.find_edge(fv[i], fv[(i + 1) % 4]);
        if (B.edge_sharp[e.idx()]) continue;
        for (FaceHandle f : _m.edge_faces(e)) {
          int bj = B.bface_index(f);
          if (bj >= 0 && B.patch[bj] < 0) { B.patch[bj] = B.n_patches; stack.push_back(bj); }
        }
      }
    }
    ++B.n_patches;
  }
  // sharp curves: chains between corners (sharp degree != 2), closed loops otherwise
  B.vertex_constraint.assign(_m.n_vertices(), NodeConstraint{});
  std::vector<unsigned char> used(_m.n_edges(), 0);
  auto is_corner = [&](VertexHandle v) { return B.vertex_sharp_degree[v.idx()] > 0 && B.vertex_sharp_degree[v.idx()] != 2; };
  auto next_sharp = [&](VertexHandle v, EdgeHandle skip) {
    for (EdgeHandle e : _m.vertex_edges(v)) if (e != skip && B.edge_sharp[e.idx()] && !used[e.idx()]) return e;
    return EdgeHandle();
  };
  auto trace = [&](VertexHandle start, EdgeHandle e0) {
    std::vector<VertexHandle> chain{start};
    EdgeHandle e = e0;
    VertexHandle v = start;
    while (e.is_valid()) {
      used[e.idx()] = 1;
      v = _m.edge_other(e, v);
      chain.push_back(v);
      if (is_corner(v) || v == start) break;
      e = next_sharp(v, e);
    }
    bool closed = chain.size() > 2 && chain.back() == chain.front();
    std::vector<Vec3> pts;
    for (auto c : chain) pts.push_back(_m.point(c));
    if (closed) pts.pop_back();
    int id = int(B.sharp_curves.size());
    B.sharp_curves.emplace_back(pts, closed);
    double s = 0;
    for (std::size_t i = 0; i < chain.size(); ++i) {
      if (i > 0) s += (_m.point(chain[i]) - _m.point(chain[i - 1])).norm();
      if (!is_corner(chain[i])) B.vertex_constraint[chain[i].idx()] = NodeConstraint{NodeConstraint::MeshCurve, id, s};
    }
  };
  for (VertexHandle v : _m.vertices())
    if (is_corner(v))
      for (EdgeHandle e : _m.vertex_edges(v)) if (B.edge_sharp[e.idx()] && !used[e.idx()]) trace(v, e);
  for (EdgeHandle e : _m.edges())
    if (B.edge_sharp[e.idx()] && !used[e.idx()]) trace(_m.edge_vertices(e)[0], e);
  for (VertexHandle v : _m.vertices()) {
    if (!_m.is_boundary(v)) continue;
    auto& c = B.vertex_constraint[v.idx()];
    if (is_corner(v)) c = NodeConstraint{NodeConstraint::Fixed, -1, 0};
    else if (c.kind == NodeConstraint::Free) {
      for (CellHandle ch : _m.vertex_cells(v))
        for (FaceHandle f : _m.cell_faces(ch)) {
          int bi = B.bface_index(f);
          if (bi >= 0 && _m.is_boundary(f)) {
            bool has = false;
            for (auto fv : _m.face_vertices(f)) has |= fv == v;
            if (has) c = NodeConstraint{NodeConstraint::MeshPatch, B.patch[bi], 0};
          }
        }
    }
  }
  // triangulated snapshot for projection (a non-manifold spot of the input's boundary makes
  // add_face print; such triangles are kept on their own vertices below)
  const detail::QuietOpenMesh quiet;
  std::vector<ToolMesh::VertexHandle> omv(_m.n_vertices());
  for (VertexHandle v : _m.vertices())
    if (_m.is_boundary(v)) { const Vec3& p = _m.point(v); omv[v.idx()] = B.surface.add_vertex(ToolMesh::Point(p.x(), p.y(), p.z())); }
  for (std::size_t bi = 0; bi < B.bfaces.size(); ++bi) {
    auto fv = _m.face_vertices(B.bfaces[bi]);
    for (auto tri : {std::array<int, 3>{0, 1, 2}, std::array<int, 3>{0, 2, 3}}) {
      auto fh = B.surface.add_face(omv[fv[tri[0]].idx()], omv[fv[tri[1]].idx()], omv[fv[tri[2]].idx()]);
      if (!fh.is_valid()) {
        // a non-manifold spot of the input boundary: keep the triangle on its own vertices
        std::array<ToolMesh::VertexHandle, 3> iso;
        for (int k = 0; k < 3; ++k) { const Vec3& p = _m.point(fv[tri[k]]); iso[k] = B.surface.add_vertex(ToolMesh::Point(p.x(), p.y(), p.z())); }
        fh = B.surface.add_face(iso[0], iso[1], iso[2]);
      }
      if (fh.is_valid()) {
        if (std::size_t(fh.idx()) >= B.surface_face_patch.size()) { B.surface_face_patch.resize(fh.idx() + 1, 0); B.surface_face_bface.resize(fh.idx() + 1, -1); }
        B.surface_face_patch[fh.idx()] = B.patch[bi];
        B.surface_face_bface[fh.idx()] = int(bi);
      }
    }
  }
  return B;
}

}  // namespace hexcut
