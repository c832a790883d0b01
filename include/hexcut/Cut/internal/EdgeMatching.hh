#pragma once
/// \file EdgeMatching.hh
/// Stage 2b: each NAGES edge gets a path of mesh edges between its matched end nodes, found by
/// the PathFinder policy (the exact-cost A* by default). Intersection lines (il) run on the rim of the cut
/// surface; tool feature edges (ge) across it. A node belongs to one curve only, except the
/// end nodes shared at junctions. Path nodes are spread along the curve by arc length in the
/// proportions of the original path, so they keep their spacing.
#include <hexcut/Cut/internal/Matching.hh>
#include <hexcut/Path/PathGraph.hh>
#include <algorithm>

namespace hexcut {

/// Knobs of edge matching.
struct EdgeMatchOptions {
  /// Half-width (x h) of the arc-length window a path node is projected in, and how near the
  /// far end of its curve a path may step onto the goal. The cut surface lies within a cell
  /// or two of the tool; 4 h covers that with room for a path that detours round a taken node.
  double search_window = 4.0;
  /// Rounds of re-matching, failed curves first, when a curve is left without a path.
  int rematch_rounds = 3;
};

namespace detail {
/// Nearest free node to _p among those _ok accepts.
template <class Mesh, class Ok>
int nearest_node(const Mesh& _m, const CutSurface& _Q, const MatchState& _S, const Vec3& _p, Ok&& _ok) {
  int best = -1;
  double bd = 1e300;
  for (std::size_t i = 0; i < _Q.nodes.size(); ++i) {
    if (_S.assigned[i] || !_ok(int(i))) continue;
    double d = (_m.point(_Q.nodes[i]) - _p).norm();
    if (d < bd) { bd = d; best = int(i); }
  }
  return best;
}
}  // namespace detail

namespace detail {
/// One matching pass over the NAGES edges in `_order` (intersection lines still before tool
/// edges); `_failed` receives the edges left without a path.
template <class Mesh, class PathFinder, class PatchNormal>
void match_edges_in_order(const Mesh& _m, const BoundaryModelT<Mesh>& _bm, const Nages& _N, const CutSurface& _Q,
                          const PathFinder& _finder, PatchNormal& _patch_normal, const EdgeMatchOptions& _o,
                          const std::vector<int>& _order, MatchState& _S, std::vector<int>& _failed) {
  PathGraph G;
  G.pos.resize(_Q.nodes.size());
  for (std::size_t i = 0; i < _Q.nodes.size(); ++i) G.pos[i] = _m.point(_Q.nodes[i]);
  G.adj.assign(_Q.nodes.size(), {});
  for (std::size_t e = 0; e < _Q.edges.size(); ++e) {
    G.adj[_Q.edges[e][0]].emplace_back(_Q.edges[e][1], int(e));
    G.adj[_Q.edges[e][1]].emplace_back(_Q.edges[e][0], int(e));
  }
  _S.edge_nodes.assign(_N.edges.size(), {});
  std::vector<unsigned char> rim_edge(_Q.edges.size()), inner_edge(_Q.edges.size());
  for (std::size_t e = 0; e < _Q.edges.size(); ++e) { rim_edge[e] = _Q.is_rim_edge(int(e)); inner_edge[e] = !rim_edge[e]; }

  _S.curve_edge.assign(_Q.edges.size(), 0);
  auto place = [&](int ei, const std::vector<int>& path, double s0, double s1) {
    const Curve& C = _N.edges[ei].curve;
    for (std::size_t k = 1; k < path.size(); ++k)
      for (auto [nb, e] : G.adj[path[k - 1]]) if (nb == path[k]) _S.curve_edge[e] = 1;
    double T = 0;
    std::vector<double> t{0.0};
    for (std::size_t k = 1; k < path.size(); ++k) { T += (G.pos[path[k]] - G.pos[path[k - 1]]).norm(); t.push_back(T); }
    for (std::size_t k = 0; k < path.size(); ++k) {
      int n = path[k];
      bool end = (k == 0 || k + 1 == path.size());
      if (end && _S.constraint[n].kind == NodeConstraint::Fixed) continue;
      double s = T > 0 ? s0 + (s1 - s0) * t[k] / T : s0;
      _S.target[n] = C.at(s);
      _S.constraint[n] = NodeConstraint{NodeConstraint::ToolCurve, ei, C.normalize(s)};
      _S.assigned[n] = 1;
    }
  };
  const auto& qn = _Q.quad_normal;  // outward from the kept side (towards the tool)
  // Crease cost for a ge: an edge whose two quads face the two side patches (n = -m) is free,
  // a flat edge costs twice its length. The cut surface lies up to one cell off the tool, so
  // nearness alone would as often pick a row beside the crease, and the strip between would
  // collapse onto the edge when projected.
  auto crease_cost = [&](const NagesEdge& E, std::vector<double>& cost) {
    cost.assign(_Q.edges.size(), 0.0);
    if (E.kind != NagesKind::ge || E.side_patches[0] < 0 || E.side_patches[1] < 0) return;
    for (std::size_t e = 0; e < _Q.edges.size(); ++e) {
      if (_Q.edge_quads[e].size() != 2) continue;
      Vec3 mid = 0.5 * (G.pos[_Q.edges[e][0]] + G.pos[_Q.edges[e][1]]);
      if (E.curve.project(mid).dist > 3 * _bm.h) continue;
      Vec3 m1 = _patch_normal(mid, E.side_patches[0]), m2 = _patch_normal(mid, E.side_patches[1]);
      const Vec3& n1 = qn[_Q.edge_quads[e][0]];
      const Vec3& n2 = qn[_Q.edge_quads[e][1]];
      double a = 0.5 * std::max(-n1.dot(m1) - n2.dot(m2), -n1.dot(m2) - n2.dot(m1));
      cost[e] = 4.0 * (1.0 - a) * (G.pos[_Q.edges[e][0]] - G.pos[_Q.edges[e][1]]).norm();
    }
  };
  auto run = [&](int ei, const Curve& leg, int from, int to, const std::vector<unsigned char>& allowed) {
    G.edge_allowed = allowed;
    G.blocked = _S.assigned;
    crease_cost(_N.edges[ei], G.edge_extra);
    PathRequest r;
    r.curve = &leg;
    r.from = from;
    r.to = to;
    r.h = _bm.h;
    r.window = _o.search_window;
    // tool edges may not turn inside a quad (PathGraph::node_faces); if that leaves no path, allow it
    G.node_faces = _N.edges[ei].kind == NagesKind::ge ? &_Q.node_quads : nullptr;
    auto path = _finder.find(G, r);
    if (path.empty() && G.node_faces) { G.node_faces = nullptr; path = _finder.find(G, r); }
    return path;
  };
  // il first: they live on the rim and anchor the ge ends
  for (int pass = 0; pass < 2; ++pass) {
    for (int ei : _order) {
      const NagesEdge& E = _N.edges[ei];
      bool il = E.kind == NagesKind::il;
      if ((pass == 0) != il) continue;
      const auto& allowed = il ? rim_edge : inner_edge;
      const Curve& C = E.curve;
      const double L = C.length();
      auto ok = [&](int n) { return il ? bool(_Q.rim_node[n]) : !_Q.rim_node[n]; };
      // anchors on the crease that faces the curve's side patches, as points are matched
      auto anchor = [&](const Vec3& p) {
        int best = -1;
        double bc = 1e300;
        for (std::size_t n = 0; n < _Q.nodes.size(); ++n) {
          if (_S.assigned[n] || !ok(int(n))) continue;
          double d = (G.pos[n] - p).norm();
          if (d > 2.5 * _bm.h) continue;
          double align = 1.0;
          if (!il && E.side_patches[0] >= 0 && E.side_patches[1] >= 0) {
            align = 0;
            for (int t : E.side_patches) {
              Vec3 m = _patch_normal(p, t);
              double b = -1;
              for (int q : _Q.node_quads[n]) b = std::max(b, -qn[q].dot(m));
              align += 0.5 * b;
            }
          }
          double c = d + 2.0 * _bm.h * (1.0 - align);
          if (c < bc) { bc = c; best = int(n); }
        }
        return best >= 0 ? best : detail::nearest_node(_m, _Q, _S, p, ok);
      };
      // The curve is searched in legs between anchors: an open curve in one, from its end
      // nodes; a closed one in three, from anchors at thirds of its length.
      std::vector<int> anc;
      std::vector<double> s;
      // three distinct anchors at thirds of the curve (the first given when _first >= 0, at
      // s = 0), each reserved from the others while they are found
      auto anchors_at_thirds = [&](int _first) {
        anc.clear();
        s.clear();
        if (_first >= 0) { anc.push_back(_first); s.push_back(0.0); _S.assigned[_first] = 1; }
        bool good = true;
        for (int k = int(anc.size()); k < 3; ++k) {
          const int n = anchor(C.at(L * k / 3.0));
          if (n < 0) { good = false; break; }
          anc.push_back(n);
          s.push_back(C.project(G.pos[n]).s);
          _S.assigned[n] = 1;  // reserve it from the other legs
        }
        for (int n : anc) _S.assigned[n] = 0;
        return good && anc[0] != anc[1] && anc[1] != anc[2] && anc[0] != anc[2];
      };
      if (!C.closed()) {
        int a = E.p0 >= 0 ? _S.point_node[E.p0] : -1, b = E.p1 >= 0 ? _S.point_node[E.p1] : -1;
        if (a < 0) a = detail::nearest_node(_m, _Q, _S, C.front(), ok);
        if (b < 0) b = detail::nearest_node(_m, _Q, _S, C.back(), ok);
        if (a < 0 || b < 0) { _failed.push_back(ei); continue; }
        anc = {a, b};
        s = {0.0, L};
        if (a == b) {
          // a loop through one junction: three legs, like a closed curve anchored at the point
          if (!anchors_at_thirds(a) || !(0 < s[1] && s[1] < s[2] && s[2] < L)) { _failed.push_back(ei); continue; }
          anc.push_back(a);
          s.push_back(L);
        }
      } else {
        if (!anchors_at_thirds(-1)) { _failed.push_back(ei); continue; }
        anc.push_back(anc[0]);
        s.push_back(s[0]);  // legs wrap: see below
      }
      // legs between consecutive anchors; nothing is placed unless every leg has a path
      auto run_legs = [&](const std::vector<int>& _anc, const std::vector<double>& _s) {
        const std::vector<unsigned char> before = _S.assigned;
        for (std::size_t k = 1; k + 1 < _anc.size(); ++k) _S.assigned[_anc[k]] = 1;  // inner anchors: not for the other legs
        std::vector<std::vector<int>> paths;
        std::vector<std::pair<double, double>> range;
        for (std::size_t k = 0; k + 1 < _anc.size(); ++k) {
          double sa = _s[k], sb = _s[k + 1];
          if (C.closed()) while (sb <= sa) sb += L;
          if (!C.closed() && sb <= sa) break;
          const bool whole = _anc.size() == 2;
          const Curve leg = whole ? Curve() : C.sub(sa, sb);
          _S.assigned[_anc[k]] = 0;
          _S.assigned[_anc[k + 1]] = 0;
          auto path = run(int(ei), whole ? C : leg, _anc[k], _anc[k + 1], allowed);
          if (path.empty()) break;
          for (int n : path) _S.assigned[n] = 1;
          paths.push_back(std::move(path));
          range.emplace_back(sa, sb);
        }
        if (paths.size() + 1 != _anc.size()) { _S.assigned = before; return false; }
        std::vector<int> full;
        for (std::size_t k = 0; k < paths.size(); ++k) {
          place(int(ei), paths[k], range[k].first, range[k].second);
          full.insert(full.end(), paths[k].begin() + (full.empty() ? 0 : 1), paths[k].end());
        }
        _S.edge_nodes[ei] = std::move(full);
        return true;
      };
      bool all = run_legs(anc, s);
      // An open curve whose ends lie within the search window of each other (a floor arc
      // round a neighbouring hole, a loop split at one junction) is searched again in two
      // legs, from its ends to its middle: in one search, the nodes near the far end are
      // reached first from the near end, the short way, and closed with the wrong arc length.
      if (!all && !C.closed() && (C.front() - C.back()).norm() < _o.search_window * _bm.h &&
          L > _o.search_window * _bm.h) {
        const int m = anchor(C.at(0.5 * L));
        if (m >= 0 && m != anc[0] && m != anc[1]) all = run_legs({anc[0], m, anc[1]}, {0.0, C.project(G.pos[m]).s, L});
      }
      if (!all) { _failed.push_back(ei); continue; }
      ++_S.edges_matched;
    }
  }
}
}  // namespace detail

/// `_patch_normal(p, patch)`: the tool's outward unit normal on `patch` nearest to p; it lets a
/// tool edge's path prefer cut-surface edges whose two quads face the edge's two side patches.
///
/// Curves compete for nodes: where two curves run closer than a cell (near-tangent tools, a
/// narrow wedge), the one matched first may take the row the other needs, and that one is left
/// without a path, which merges two face regions. So when a curve fails, matching starts again
/// from the point matching with the failed curves first in their pass (the paper's step 1 of
/// degrading: re-match the offending entity), and the order that leaves fewer curves unmatched
/// wins; EdgeMatchOptions::rematch_rounds bounds the retries.
template <class Mesh, class PathFinder, class PatchNormal>
void match_edges(const Mesh& _m, const BoundaryModelT<Mesh>& _bm, const Nages& _N, const CutSurface& _Q,
                 const PathFinder& _finder, PatchNormal&& _patch_normal, MatchState& _S,
                 const EdgeMatchOptions& _o = {}) {
  std::vector<int> order(_N.edges.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = int(i);
  const MatchState start = _S;
  MatchState best;
  std::size_t best_failed = std::size_t(-1);
  int rounds = 0;
  for (int round = 0; round <= _o.rematch_rounds; ++round) {
    rounds = round + 1;
    MatchState S = start;
    std::vector<int> failed;
    detail::match_edges_in_order(_m, _bm, _N, _Q, _finder, _patch_normal, _o, order, S, failed);
    S.edges_failed = failed.size();
    S.failed_edges = failed;
    if (failed.size() < best_failed) { best_failed = failed.size(); best = std::move(S); }
    if (failed.empty()) break;
    // the failed ones first, the others in their previous order
    std::vector<int> next(failed);
    for (int e : order) if (std::find(failed.begin(), failed.end(), e) == failed.end()) next.push_back(e);
    if (next == order) break;
    order = std::move(next);
  }
  best.edge_rounds = std::size_t(rounds);
  _S = std::move(best);
}

}  // namespace hexcut
