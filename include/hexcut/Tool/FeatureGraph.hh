#pragma once
/// \file FeatureGraph.hh
/// Sharp features of a tool surface: feature edges (dihedral angle above a threshold), corners,
/// feature curves between corners and the smooth patches they bound. Everything is ordered by
/// OpenMesh indices, so two runs on the same mesh give the same graph.
#include <hexcut/Core/Types.hh>
#include <hexcut/Tool/ToolMesh.hh>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace hexcut {

/// A maximal chain of feature edges.
struct FeatureCurve {
  /// Ordered vertex indices. An open curve runs from corner to corner and lists both (they are
  /// equal for a loop through a single corner). A closed curve (no corner on it) does not repeat
  /// its first vertex: its segments are (vertices[i], vertices[(i+1) % n]).
  std::vector<int> vertices;
  std::vector<Vec3> points;  ///< the positions of vertices
  std::vector<int> edges;    ///< edges[i] joins vertices[i] and the next vertex
  bool closed = false;       ///< a loop without corner
  /// Patches on the two sides: [0] left of the walking direction vertices[0] -> vertices[1]
  /// (the face of that halfedge), [1] right. -1 on a boundary side; both equal for a crease
  /// that ends inside a patch.
  int patch[2] = {-1, -1};

  std::size_t n_segments() const { return edges.size(); }
};

struct FeatureGraph {
  double angle_deg = 30.0;
  std::vector<char> is_feature_edge;  ///< per edge
  std::vector<int> feature_edges;     ///< ascending edge indices
  std::vector<char> is_corner;        ///< per vertex
  std::vector<int> corners;           ///< ascending vertex indices
  std::vector<FeatureCurve> curves;   ///< open curves (by first corner, then edge), then loops
  std::vector<int> edge_curve;        ///< per edge: its curve, -1 if not a feature edge
  std::vector<int> face_patch;        ///< per face: patch id, 0..n_patches-1
  int n_patches = 0;

  std::size_t n_feature_edges() const { return feature_edges.size(); }
  std::size_t n_corners() const { return corners.size(); }
  std::size_t n_curves() const { return curves.size(); }
};

namespace detail {

template <class MeshT>
inline Vec3 tool_face_normal(const MeshT& _m, typename MeshT::FaceHandle _f) {
  auto h = _m.halfedge_handle(_f);
  const Vec3 a = tool_vec3(_m.point(_m.from_vertex_handle(h)));
  const Vec3 b = tool_vec3(_m.point(_m.to_vertex_handle(h)));
  const Vec3 c = tool_vec3(_m.point(_m.to_vertex_handle(_m.next_halfedge_handle(h))));
  Vec3 n = (b - a).cross(c - a);
  const double l = n.norm();
  return l > 0 ? Vec3(n / l) : Vec3::Zero();
}

/// Angle between two vectors in degrees (0 for a zero vector: no information, no feature).
inline double tool_angle_deg(const Vec3& _a, const Vec3& _b) {
  const double la = _a.norm(), lb = _b.norm();
  if (la == 0 || lb == 0) return 0.0;
  const double c = std::max(-1.0, std::min(1.0, _a.dot(_b) / (la * lb)));
  return std::acos(c) * 180.0 / M_PI;
}

} // namespace detail

namespace detail {
/// The corners, curves and patches of `_g` from its feature edges (`is_feature_edge`,
/// `feature_edges`), which build_feature_graph() decided; called again when edges are cleared
/// (Defeature.hh).
template <class MeshT>
inline void assemble_feature_graph(FeatureGraph& g, const MeshT& _m) {
  using HH = typename MeshT::HalfedgeHandle;
  const int ne = int(_m.n_edges()), nv = int(_m.n_vertices()), nf = int(_m.n_faces());
  g.corners.clear();
  g.curves.clear();
  g.n_patches = 0;
  // Corners: feature valence != 2, or a sharp turn between the two feature edges.
  g.is_corner.assign(nv, 0);
  std::vector<std::vector<HH>> out(nv);  // outgoing feature halfedges, by edge index
  for (int e : g.feature_edges) {
    const HH h = _m.halfedge_handle(_m.edge_handle(e), 0);
    out[_m.from_vertex_handle(h).idx()].push_back(h);
    out[_m.to_vertex_handle(h).idx()].push_back(_m.opposite_halfedge_handle(h));
  }
  for (int v = 0; v < nv; ++v) {
    const auto& o = out[v];
    if (o.empty()) continue;
    bool corner = o.size() != 2;
    if (!corner) {
      const Vec3 p = detail::tool_vec3(_m.point(_m.vertex_handle(v)));
      const Vec3 a = detail::tool_vec3(_m.point(_m.to_vertex_handle(o[0])));
      const Vec3 b = detail::tool_vec3(_m.point(_m.to_vertex_handle(o[1])));
      corner = detail::tool_angle_deg(p - a, b - p) > g.angle_deg;
    }
    if (corner) {
      g.is_corner[v] = 1;
      g.corners.push_back(v);
    }
  }

  // Curves: walk from every corner along each unused feature edge until the next corner.
  g.edge_curve.assign(ne, -1);
  auto walk = [&](HH _h, bool _closed) {
    FeatureCurve c;
    c.closed = _closed;
    const int start = _m.from_vertex_handle(_h).idx();
    c.vertices.push_back(start);
    const int id = int(g.curves.size());
    HH h = _h;
    while (true) {
      const int e = _m.edge_handle(h).idx();
      g.edge_curve[e] = id;
      c.edges.push_back(e);
      const int v = _m.to_vertex_handle(h).idx();
      if (g.is_corner[v] || (_closed && v == start)) {
        if (!_closed) c.vertices.push_back(v);
        break;
      }
      c.vertices.push_back(v);
      // Not a corner: exactly two feature edges here, take the one we did not come by.
      const auto& o = out[v];
      h = _m.edge_handle(o[0]).idx() == e ? o[1] : o[0];
    }
    for (int v : c.vertices) c.points.push_back(detail::tool_vec3(_m.point(_m.vertex_handle(v))));
    const auto f0 = _m.face_handle(_h), f1 = _m.face_handle(_m.opposite_halfedge_handle(_h));
    c.patch[0] = f0.is_valid() ? f0.idx() : -1;  // face ids for now, patch ids below
    c.patch[1] = f1.is_valid() ? f1.idx() : -1;
    g.curves.push_back(std::move(c));
  };
  for (int v : g.corners)
    for (HH h : out[v])
      if (g.edge_curve[_m.edge_handle(h).idx()] < 0) walk(h, false);
  for (int e : g.feature_edges)
    if (g.edge_curve[e] < 0) walk(_m.halfedge_handle(_m.edge_handle(e), 0), true);

  // Patches: flood fill across non-feature edges, seeds in face order.
  g.face_patch.assign(nf, -1);
  std::vector<int> stack;
  for (int s = 0; s < nf; ++s) {
    if (g.face_patch[s] >= 0) continue;
    const int id = g.n_patches++;
    g.face_patch[s] = id;
    stack.assign(1, s);
    while (!stack.empty()) {
      const auto f = _m.face_handle(stack.back());
      stack.pop_back();
      for (auto h : _m.fh_range(f)) {
        if (g.is_feature_edge[_m.edge_handle(h).idx()]) continue;
        const auto o = _m.face_handle(_m.opposite_halfedge_handle(h));
        if (o.is_valid() && g.face_patch[o.idx()] < 0) {
          g.face_patch[o.idx()] = id;
          stack.push_back(o.idx());
        }
      }
    }
  }
  for (auto& c : g.curves)
    for (int& p : c.patch)
      if (p >= 0) p = g.face_patch[p];
}
}  // namespace detail

/// Builds the feature graph. A boundary edge (open tool) counts as a feature edge; a degenerate
/// face (no normal) makes its edges features, so degeneracies never merge patches silently.
///
/// Hysteresis (`_continue_ratio`): a sharp edge of the model whose dihedral lies near the
/// threshold comes out of tessellation as a run of edges a little above and a little below it,
/// and the pieces above would end inside a smooth patch (a crease that just stops). So a chain
/// that dangles at a vertex continues along the edge there that carries on in its direction
/// (turning less than `_angle_deg`) while that edge's dihedral is above `_continue_ratio` x
/// `_angle_deg`. A smooth surface has no chain to continue, so its facet edges stay smooth.
template <class MeshT = ToolMesh>
inline FeatureGraph build_feature_graph(const MeshT& _m, double _angle_deg = 30.0, double _continue_ratio = 0.5) {
  using HH = typename MeshT::HalfedgeHandle;
  FeatureGraph g;
  g.angle_deg = _angle_deg;
  const int ne = int(_m.n_edges()), nv = int(_m.n_vertices()), nf = int(_m.n_faces());

  std::vector<Vec3> fn(nf);
  for (auto f : _m.faces()) fn[f.idx()] = detail::tool_face_normal(_m, f);

  // Feature edges. Zero normals (degenerate faces) give a 90-degree "angle".
  const double cos_t = std::cos(_angle_deg * M_PI / 180.0);
  g.is_feature_edge.assign(ne, 0);
  for (auto e : _m.edges()) {
    const HH h0 = _m.halfedge_handle(e, 0), h1 = _m.halfedge_handle(e, 1);
    const auto f0 = _m.face_handle(h0), f1 = _m.face_handle(h1);
    bool feat;
    if (!f0.is_valid() || !f1.is_valid()) feat = true;
    else feat = fn[f0.idx()].dot(fn[f1.idx()]) < cos_t;
    if (feat) {
      g.is_feature_edge[e.idx()] = 1;
      g.feature_edges.push_back(e.idx());
    }
  }

  // Hysteresis: continue dangling chains along weaker edges in their direction.
  if (_continue_ratio > 0 && _continue_ratio < 1) {
    const double cos_weak = std::cos(_continue_ratio * _angle_deg * M_PI / 180.0);
    const double cos_turn = std::cos(_angle_deg * M_PI / 180.0);
    std::vector<int> valence(nv, 0);
    for (int e : g.feature_edges) {
      const HH h = _m.halfedge_handle(_m.edge_handle(e), 0);
      ++valence[_m.from_vertex_handle(h).idx()];
      ++valence[_m.to_vertex_handle(h).idx()];
    }
    auto pos = [&](int v) { return detail::tool_vec3(_m.point(_m.vertex_handle(v))); };
    std::vector<int> ends;
    for (int v = 0; v < nv; ++v) if (valence[v] == 1) ends.push_back(v);
    for (std::size_t k = 0; k < ends.size(); ++k) {
      int v = ends[k];
      if (valence[v] != 1) continue;
      // the direction the chain arrives in
      Vec3 dir = Vec3::Zero();
      for (auto h : _m.voh_range(_m.vertex_handle(v)))
        if (g.is_feature_edge[_m.edge_handle(h).idx()]) dir = pos(v) - pos(_m.to_vertex_handle(h).idx());
      if (dir.norm() <= 0) continue;
      dir.normalize();
      HH best;
      double best_cos = cos_turn;
      for (auto h : _m.voh_range(_m.vertex_handle(v))) {
        const auto e = _m.edge_handle(h);
        if (g.is_feature_edge[e.idx()]) continue;
        const auto f0 = _m.face_handle(h), f1 = _m.face_handle(_m.opposite_halfedge_handle(h));
        if (!f0.is_valid() || !f1.is_valid() || !(fn[f0.idx()].dot(fn[f1.idx()]) < cos_weak)) continue;
        Vec3 d = pos(_m.to_vertex_handle(h).idx()) - pos(v);
        if (d.norm() <= 0) continue;
        const double c = dir.dot(d / d.norm());
        if (c > best_cos) { best_cos = c; best = h; }
      }
      if (!best.is_valid()) continue;
      const int e = _m.edge_handle(best).idx();
      g.is_feature_edge[e] = 1;
      const int w = _m.to_vertex_handle(best).idx();
      ++valence[v];
      if (++valence[w] == 1) ends.push_back(w);
    }
    g.feature_edges.clear();
    for (int e = 0; e < ne; ++e) if (g.is_feature_edge[e]) g.feature_edges.push_back(e);
  }

  detail::assemble_feature_graph(g, _m);
  return g;
}

} // namespace hexcut
