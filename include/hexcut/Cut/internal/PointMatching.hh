#pragma once
/// \file PointMatching.hh
/// Stage 2a: each NAGES point gets a node of the cut surface Q. Candidates are the Q nodes near
/// its source element: rim nodes for points on the mesh boundary (and, for a point on a mesh
/// sharp edge, only rim nodes on that sharp curve), inner Q nodes for tool corners. Among them
/// the paper picks the node whose worst adjacent scaled Jacobian after the move is best (hexes
/// to be deleted do not count); distance breaks ties. A node serves one point only.
#include <hexcut/Cut/internal/Matching.hh>
#include <hexcut/Quality/QualityMetric.hh>
#include <cstdio>
#include <cstdlib>

namespace hexcut {

/// Knobs of point matching (x h, h the mean edge length of the mesh boundary).
struct PointMatchOptions {
  /// Candidates lie within this of the point: every corner of the boundary cell that holds it
  /// (its farthest corner is a face diagonal, sqrt 2 h, away on a square cell), with a margin
  /// for cells a little larger than h.
  double window = 1.5;
  /// No candidate in the window (a point in a coarse or stretched cell): the nearest suitable
  /// node, if within two windows. Farther, the node is more than a cell from the point and
  /// moving it there would fold the cells between; the point is left unmatched instead.
  double fallback = 3.0;
};

namespace detail {
/// The worst score (QualityMetric.hh) of the kept hexes round `_v` with `_v` moved to `_to`.
template <class Quality, class Mesh>
double worst_score_if_moved(Mesh& _m, VertexHandle _v, const Vec3& _to, const std::vector<unsigned char>& _remove) {
  Vec3 keep = _m.point(_v);
  _m.set_point(_v, _to);
  double worst = 1.0;
  for (CellHandle c : _m.vertex_cells(_v)) {
    if (_remove[c.idx()]) continue;
    const double q = hex_score<Quality>(_m.cell_points(c));  // a collapsed edge: the worst case
    worst = std::min(worst, q);
  }
  _m.set_point(_v, keep);
  return worst;
}
}  // namespace detail

/// `_patch_normal(p, patch)`: the tool's outward unit normal on `patch` nearest to p.
template <class Quality = ScaledJacobian, class Mesh, class PatchNormal>
void match_points(Mesh& _m, const BoundaryModelT<Mesh>& _bm, const Nages& _N, const CutSurface& _Q,
                  const std::vector<unsigned char>& _remove, PatchNormal&& _patch_normal, MatchState& _S,
                  const PointMatchOptions& _o = {}) {
  const double h = _bm.h;
  _S.target.resize(_Q.nodes.size());
  for (std::size_t i = 0; i < _Q.nodes.size(); ++i) _S.target[i] = _m.point(_Q.nodes[i]);
  _S.constraint.assign(_Q.nodes.size(), NodeConstraint{NodeConstraint::ToolPatch, -1, 0});
  _S.assigned.assign(_Q.nodes.size(), 0);
  _S.point_node.assign(_N.points.size(), -1);
  // The tool patches that meet at each point (from the curves ending there): a good node has
  // cut-surface quads facing each of them, i.e. it sits on the matching crease or corner of Q.
  std::vector<std::vector<int>> point_patches(_N.points.size());
  for (const auto& e : _N.edges)
    for (int p : {e.p0, e.p1}) {
      if (p < 0) continue;
      auto& pp = point_patches[p];
      for (int t : {e.tool_patch, e.side_patches[0], e.side_patches[1]})
        if (t >= 0 && std::find(pp.begin(), pp.end(), t) == pp.end()) pp.push_back(t);
    }
  auto alignment = [&](int n, int p) {
    const auto& pp = point_patches[p];
    if (pp.empty()) return 1.0;
    double sum = 0;
    for (int t : pp) {
      Vec3 m = _patch_normal(_N.points[p].p, t);
      double best = -1;
      for (int q : _Q.node_quads[n]) best = std::max(best, -_Q.quad_normal[q].dot(m));
      sum += best;
    }
    return sum / double(pp.size());
  };
  // Points in a fixed order: boundary points first (they also anchor the curves), then corners.
  std::vector<int> order;
  for (std::size_t p = 0; p < _N.points.size(); ++p) if (_N.points[p].kind != NagesKind::gp) order.push_back(int(p));
  for (std::size_t p = 0; p < _N.points.size(); ++p) if (_N.points[p].kind == NagesKind::gp) order.push_back(int(p));
  for (int p : order) {
    const NagesPoint& np = _N.points[p];
    bool on_boundary = np.kind != NagesKind::gp;
    struct Cand { int node; double worst, dist, cost = 0; };
    std::vector<Cand> cands;
    for (std::size_t i = 0; i < _Q.nodes.size(); ++i) {
      if (_S.assigned[i]) continue;
      if (bool(_Q.rim_node[i]) != on_boundary) continue;
      double d = (_m.point(_Q.nodes[i]) - np.p).norm();
      if (d > _o.window * h) continue;
      if (np.mesh_curve >= 0) {
        const auto& c = _bm.vertex_constraint[_Q.nodes[i].idx()];
        if (!(c.kind == NodeConstraint::MeshCurve && c.id == np.mesh_curve)) continue;
      }
      cands.push_back({int(i), 0.0, d});
    }
    if (cands.empty()) {  // widen: nearest suitable node at any distance
      double best = 1e300;
      int bi = -1;
      for (std::size_t i = 0; i < _Q.nodes.size(); ++i) {
        if (_S.assigned[i] || bool(_Q.rim_node[i]) != on_boundary) continue;
        double d = (_m.point(_Q.nodes[i]) - np.p).norm();
        if (d < best) { best = d; bi = int(i); }
      }
      if (bi < 0 || best > _o.fallback * h) continue;
      cands.push_back({bi, 0.0, best});
    }
    // Cost = distance + 2h (1 - alignment): the right crease or corner of Q first, then the
    // paper's rule among near-equals: the best worst-adjacent quality after the move. Only as a
    // tie-break: here the matched node is pillowed (its twin moves, not it), so the quality of
    // moving the node itself says little, and trusting it more picks nodes off the corner.
    // A node behind one of the point's patches (on the tool side of its plane) is a step of
    // the staircase, not its corner: it costs twice how far it is behind.
    auto behind = [&](int n) {
      double b = 0;
      for (int t : point_patches[p]) b += std::max(0.0, -(_m.point(_Q.nodes[n]) - np.p).dot(_patch_normal(np.p, t)));
      return b;
    };
    for (auto& c : cands) c.cost = c.dist + 2.0 * h * (1.0 - alignment(c.node, p)) + 2.0 * behind(c.node);
    std::sort(cands.begin(), cands.end(), [](const Cand& a, const Cand& b) { return a.cost < b.cost; });
    if (cands.size() > 4) cands.resize(4);
    for (auto& c : cands) c.worst = detail::worst_score_if_moved<Quality>(_m, _Q.nodes[c.node], np.p, _remove);
    const Cand* pick = &cands[0];
    for (auto& c : cands)
      if (c.worst > pick->worst + 0.1 && c.cost < cands[0].cost + 0.05 * h) pick = &c;
    _S.point_node[p] = pick->node;
    _S.assigned[pick->node] = 1;
    _S.target[pick->node] = np.p;
    _S.constraint[pick->node] = NodeConstraint{NodeConstraint::Fixed, p, 0};
    ++_S.points_matched;
  }
}

}  // namespace hexcut
