#pragma once
/// \file MatchStages.hh
/// Stage 2 of the paper, in its order: NAGES points, then edges, then faces get mesh entities
/// (PointMatching.hh, EdgeMatching.hh, FaceMatching.hh), each through the traits' policies.
#include <hexcut/Cut/internal/CutContext.hh>
#include <hexcut/Cut/internal/EdgeMatching.hh>
#include <hexcut/Cut/internal/FaceMatching.hh>
#include <hexcut/Cut/internal/PointMatching.hh>
#include <hexcut/Quality/QualityMetric.hh>
#include <cstdio>

namespace hexcut {
namespace internal {

template <class Ctx>
void match_nages_points(Ctx& _c) {
  _c.timed("match_points", [&](StageReport& st) {
    auto normal = [&](const Vec3& p, int patch) { return _c.patch_normal(p, patch); };
    match_points<typename Ctx::Quality>(_c.mesh, _c.boundary, _c.nages, _c.surface, _c.removed(), normal, _c.match,
                                        _c.options.point_matching);
    st.counts = {{"matched", double(_c.match.points_matched)}, {"points", double(_c.nages.points.size())}};
  });
}

/// Diagnostic lines: each point's node, each curve's node path (in the frame).
template <class Ctx>
void debug_matches(const Ctx& _c) {
  const Nages& N = _c.nages;
  const MatchState& S = _c.match;
  char b[256];
  for (std::size_t p = 0; p < N.points.size(); ++p) {
    const int n = S.point_node[p];
    const Vec3 o = n >= 0 ? _c.mesh.point(_c.surface.nodes[n]) : Vec3(0, 0, 0);
    std::snprintf(b, sizeof b, "point %zu kind %d at (%g %g %g) -> node %d at (%g %g %g)", p, int(N.points[p].kind),
                  N.points[p].p.x(), N.points[p].p.y(), N.points[p].p.z(), n, o.x(), o.y(), o.z());
    _c.debug(b);
  }
  for (std::size_t e = 0; e < N.edges.size(); ++e) {
    std::snprintf(b, sizeof b, "edge %zu kind %d p0 %d p1 %d closed %d path", e, int(N.edges[e].kind), N.edges[e].p0, N.edges[e].p1,
                  int(N.edges[e].curve.closed()));
    std::string line = b;
    for (int n : S.edge_nodes[e]) {
      const Vec3 o = _c.mesh.point(_c.surface.nodes[n]);
      std::snprintf(b, sizeof b, " (%.4g %.4g %.4g)", o.x(), o.y(), o.z());
      line += b;
    }
    _c.debug(line);
  }
}

/// Curves by the traits' PathFinder; a curve without a path is left unmatched and said where,
/// like the validity steps.
template <class Ctx>
void match_nages_edges(Ctx& _c) {
  _c.timed("match_edges", [&](StageReport& st) {
    typename Ctx::PathFinder finder(_c.weights);
    auto normal = [&](const Vec3& p, int patch) { return _c.patch_normal(p, patch); };
    const MatchState& S = _c.match;
    match_edges(_c.mesh, _c.boundary, _c.nages, _c.surface, finder, normal, _c.match, _c.options.edge_matching);
    st.counts = {{"matched", double(S.edges_matched)}, {"failed", double(S.edges_failed)}, {"rounds", double(S.edge_rounds)}};
    for (int e : S.failed_edges) {
      const Curve& C = _c.nages.edges[e].curve;
      _c.report.relaxed.push_back({"no_path", "curve", e, C.at(0.5 * C.length()), "no free path of mesh edges: neighbouring curves took its nodes"});
    }
  });
  if (_c.debugging()) debug_matches(_c);
}

/// Faces by the traits' FaceMatcher; then what matching alone gives: the kept hexes at the cut
/// with their cut nodes at the matched positions, as without pillowing (_c.matched, the scaled
/// Jacobian for the report; the pillow decision reads their scores).
template <class Ctx>
void match_nages_faces(Ctx& _c) {
  _c.timed("match_faces", [&](StageReport& st) {
    typename Ctx::FaceMatcher fm(_c.weights);
    auto face_normal = [&](int f) { return _c.tool_normal(f); };
    const CutSurface& Q = _c.surface;
    fm.match(_c.mesh, Q, _c.nages, _c.tk(), _c.features.face_patch, face_normal, _c.h(), _c.match);
    st.counts = {{"regions", double(_c.match.regions)}, {"quads", double(Q.quads.size())}};
    std::vector<unsigned char> at_cut(_c.mesh.n_vertices(), 0);
    for (VertexHandle v : Q.nodes) at_cut[v.idx()] = 1;
    std::vector<CellHandle> cells;
    for (CellHandle c : _c.cells_at(at_cut)) if (!_c.removed()[c.idx()]) cells.push_back(c);
    auto matched_at = [&](VertexHandle v, Vec3& p) {
      const int n = Q.node_index[v.idx()];
      if (n >= 0) p = _c.match.target[n];
    };
    using Quality = typename Ctx::Quality;
    const std::vector<double> sj = _c.cell_values(cells, matched_at);
    st.has_quality = true;
    st.quality_of = "kept hexes at the cut, nodes at their matched positions, no pillow";
    st.quality = quality_stats_from_values(sj);
    _c.matched = st.quality;
    // the metric's own values (the same ones when it is the scaled Jacobian)
    const std::vector<double> q = std::is_same_v<Quality, ScaledJacobian> ? sj : _c.template cell_values<Quality>(cells, matched_at);
    _c.matched_min_score = 2.0;  // above every score
    for (double v : q) _c.matched_min_score = std::min(_c.matched_min_score, quality_score<Quality>(v));
  });
}

}  // namespace internal
}  // namespace hexcut
