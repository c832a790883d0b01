#pragma once
/// \file AStarPathFinderT.hh
/// The paper's A* edge matching. For a node N reached from O, with Np and Op their closest
/// points on the curve and B the curve's end:
///   g(N) = g(O) + arc(Op, Np)            (progress along the curve)
///   h(N) = |Op N| + lambda |N Np| + arc(Np, B)
/// lambda (Weights::lambda(), 3 in the paper) keeps the path close to the curve. g also adds the
/// graph's per-edge extra cost (PathGraph::edge_extra), which edge matching uses to prefer the
/// crease of the cut surface that has the curve's two side faces on its two sides.
#include <hexcut/Path/PathGraph.hh>
#include <hexcut/Weights/Weights.hh>
#include <cmath>
#include <limits>
#include <queue>

namespace hexcut {

template <class Weights = DefaultWeights>
class AStarPathFinderT {
public:
  AStarPathFinderT() = default;
  explicit AStarPathFinderT(const Weights& _w) : w_(_w) {}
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
    open.emplace(0.0, _r.from);
    while (!open.empty()) {
      int o = open.top().second;
      open.pop();
      if (closed[o]) continue;
      closed[o] = 1;
      if (o == _r.to) break;
      const Vec3 op = C.at(s[o]);
      for (auto [nb, e] : _g.adj[o]) {
        if (!_g.edge_allowed[e] || closed[nb]) continue;
        if (nb != _r.to && !_g.usable(nb)) continue;
        // the goal counts only at the curve's far end: where the two ends of a curve lie close
        // together (a loop split at one junction), stepping onto the goal early would match
        // the whole curve with one short edge
        if (nb == _r.to && L - s[o] > win) continue;
        auto pr = C.project_near(_g.pos[nb], s[o], win);
        // no turn inside a quad (PathGraph::node_faces)
        if (_g.turns_in_face(parent[o], o, nb)) continue;
        double gn = g[o] + std::abs(pr.s - s[o]) + _g.extra(e);
        if (gn < g[nb]) {
          g[nb] = gn;
          s[nb] = pr.s;
          parent[nb] = o;
          double hn = (_g.pos[nb] - op).norm() + w_.lambda() * pr.dist + std::abs(L - pr.s);
          open.emplace(gn + hn, nb);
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

using AStarPathFinder = AStarPathFinderT<DefaultWeights>;

} // namespace hexcut
