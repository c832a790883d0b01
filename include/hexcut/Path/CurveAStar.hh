#pragma once
/// \file CurveAStar.hh
/// The search both A* path finders share: best-first over the PathGraph from `from` to `to`,
/// each node carrying its arc length s on the curve (projected near its parent's), stepping
/// only along PathGraph::for_each_step() (allowed edges, usable nodes, no turn inside a quad)
/// and admitting the goal only at the curve's far end. The finders differ only in what a step
/// costs and what is left: `_step(o, nb, e, x, go, so, op, pr)` returns {g at N reached from O
/// over edge e, heuristic at N}, with x the edge's extra cost (from for_each_step), go, so and
/// op the cost, arc length and curve point of O, pr the projection of N.
#include <hexcut/Path/PathGraph.hh>
#include <algorithm>
#include <limits>
#include <queue>
#include <utility>

namespace hexcut {
namespace detail {

template <class Step>
std::vector<int> curve_astar(const PathGraph& _g, const PathRequest& _r, Step&& _step) {
  const Curve& C = *_r.curve;
  const double L = C.length();
  const double win = _r.window * _r.h;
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
    // parent[o] is final: o is closed, and a closed node's parent never changes
    _g.for_each_step(parent[o], o, _r.to, [&](int nb, int e, double x) {
      if (closed[nb]) return;
      // the goal counts only at the curve's far end: where the two ends of a curve lie close
      // together (a loop split at one junction), stepping onto the goal early would match
      // the whole curve with one short edge
      if (nb == _r.to && L - s[o] > win) return;
      auto pr = C.project_near(_g.pos[nb], s[o], win);
      const auto [gn, hn] = _step(o, nb, e, x, g[o], s[o], op, pr);
      if (gn < g[nb]) {
        g[nb] = gn;
        s[nb] = pr.s;
        parent[nb] = o;
        open.emplace(gn + hn, nb);
      }
    });
  }
  std::vector<int> path;
  if (_r.from != _r.to && parent[_r.to] < 0) return path;
  for (int v = _r.to; v >= 0; v = parent[v]) { path.push_back(v); if (v == _r.from) break; }
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace detail
}  // namespace hexcut
