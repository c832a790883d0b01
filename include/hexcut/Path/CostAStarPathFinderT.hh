#pragma once
/// \file CostAStarPathFinderT.hh
/// A* that returns the cheapest path for one stated cost, every term summed along the path:
///   cost(path) = sum over its edges (O, N) of  arc(Op, Np) + lambda |N Np| |O N| / h + extra(e)
/// (Op, Np the closest curve points of O and N; extra the graph's per-edge cost, the crease
/// term of edge matching). The heuristic is the arc length left to the curve's end, which no
/// path can beat, so the search is exact.
///
/// Why not the paper's form (AStarPathFinderT): there lambda |N Np| sits in the heuristic only,
/// so it orders the search but is never paid; the first path to reach the goal wins, and the
/// per-edge extra cost (the crease that faces the curve's two side patches) loses to a row of
/// nodes a little nearer the curve. At a blind floor that row runs beside the crease and the
/// quads between it and the crease get the wrong face.
#include <hexcut/Path/PathGraph.hh>
#include <hexcut/Weights/Weights.hh>
#include <cmath>
#include <limits>
#include <queue>

namespace hexcut {

template <class Weights = DefaultWeights>
class CostAStarPathFinderT {
public:
  CostAStarPathFinderT() = default;
  explicit CostAStarPathFinderT(const Weights& _w) : w_(_w) {}
  const Weights& weights() const { return w_; }

  std::vector<int> find(const PathGraph& _g, const PathRequest& _r) const {
    const Curve& C = *_r.curve;
    const double L = C.length();
    const double win = 4.0 * _r.h;
    const std::size_t n = _g.pos.size();
    std::vector<double> g(n, std::numeric_limits<double>::infinity()), s(n, 0.0);
    std::vector<int> parent(n, -1);
    std::vector<unsigned char> closed(n, 0);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
    g[_r.from] = 0.0;
    s[_r.from] = C.project_near(_g.pos[_r.from], 0.0, win).s;
    open.emplace(std::abs(L - s[_r.from]), _r.from);
    while (!open.empty()) {
      int o = open.top().second;
      open.pop();
      if (closed[o]) continue;
      closed[o] = 1;
      if (o == _r.to) break;
      for (auto [nb, e] : _g.adj[o]) {
        if (!_g.edge_allowed[e] || closed[nb]) continue;
        if (nb != _r.to && !_g.usable(nb)) continue;
        // the goal counts only at the curve's far end (see AStarPathFinderT)
        if (nb == _r.to && L - s[o] > win) continue;
        if (_g.turns_in_face(parent[o], o, nb)) continue;  // PathGraph::node_faces
        auto pr = C.project_near(_g.pos[nb], s[o], win);
        const double len = (_g.pos[nb] - _g.pos[o]).norm();
        double gn = g[o] + std::abs(pr.s - s[o]) + w_.lambda() * pr.dist * len / _r.h + _g.extra(e);
        if (gn < g[nb]) {
          g[nb] = gn;
          s[nb] = pr.s;
          parent[nb] = o;
          open.emplace(gn + std::abs(L - pr.s), nb);
        }
      }
    }
    std::vector<int> path;
    if (_r.from != _r.to && parent[_r.to] < 0) return path;
    for (int v = _r.to; v >= 0; v = parent[v]) { path.push_back(v); if (v == _r.from) break; }
    std::reverse(path.begin(), path.end());
    return path;
  }

private:
  Weights w_{};
};

using CostAStarPathFinder = CostAStarPathFinderT<DefaultWeights>;

} // namespace hexcut
