#pragma once
/// \file DijkstraPathFinder.hh
/// A plain alternative PathFinder: shortest path by edge length plus a penalty for the
/// distance of each node from the curve. Shows how to swap the policy (see CutTraits.hh).
#include <hexcut/Path/PathGraph.hh>
#include <algorithm>
#include <limits>
#include <queue>

namespace hexcut {

class DijkstraPathFinder {
public:
  std::vector<int> find(const PathGraph& _g, const PathRequest& _r) const {
    const std::size_t n = _g.pos.size();
    std::vector<double> d(n, std::numeric_limits<double>::infinity());
    std::vector<int> parent(n, -1);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
    d[_r.from] = 0;
    open.emplace(0.0, _r.from);
    while (!open.empty()) {
      auto [dist, o] = open.top();
      open.pop();
      if (dist > d[o]) continue;
      if (o == _r.to) break;
      // the graph's rules (allowed edges, usable nodes, no turn inside a quad) are its own
      _g.for_each_step(parent[o], o, _r.to, [&](int nb, int, double x) {
        double w = (_g.pos[nb] - _g.pos[o]).norm() + 2.0 * _r.curve->project(_g.pos[nb]).dist + x;
        if (d[o] + w < d[nb]) { d[nb] = d[o] + w; parent[nb] = o; open.emplace(d[nb], nb); }
      });
    }
    std::vector<int> path;
    if (_r.from != _r.to && parent[_r.to] < 0) return path;
    for (int v = _r.to; v >= 0; v = parent[v]) { path.push_back(v); if (v == _r.from) break; }
    std::reverse(path.begin(), path.end());
    return path;
  }
};

} // namespace hexcut
