#pragma once
/// \file PathGraph.hh
/// What a PathFinder policy searches: mesh nodes with positions and the mesh edges allowed for
/// one curve (rim edges for an intersection line, cut-surface edges for a tool edge), and the
/// request: the curve to follow and the two matched end nodes.
///
/// The graph's rules (allowed edges, nodes not used by another curve, no turn inside a quad)
/// live in one place, PathGraph::for_each_step(): a finder asks it for the admissible moves
/// out of a node instead of reading adj and re-checking the rules itself, so a new finder
/// cannot forget one of them.
///
/// PathFinder concept (the CutTraits::PathFinder<Weights> policy, see CutTraits.hh; as that
/// policy it is also constructible from `const Weights&`, checked by
/// Concepts/PolicyChecks.hh's check_path_finder): a class with
///
///     std::vector<int> find(const PathGraph& _g, const PathRequest& _r) const;
///
/// that returns either
///  - an empty vector: no path (edge matching may then search again with looser rules, e.g.
///    without node_faces), or
///  - the node sequence p[0] = _r.from, ..., p.back() = _r.to, both ends included ({from}
///    alone when from == to), in which every step p[k-1] -> p[k] is a move that
///    `_g.for_each_step(k >= 2 ? p[k-2] : -1, p[k-1], _r.to, f)` offers: over an allowed edge,
///    onto a usable node or the target, and not the third node of a turn inside a quad.
///    PathGraph::admits() checks exactly this.
///
/// A finder that only ever steps along for_each_step() moves, and passes the predecessor the
/// returned path will really have (the parent a node is expanded with is its final parent),
/// meets the contract by construction. What a step costs (edge length, distance to the
/// curve, plus the extra_cost for_each_step passes) and which admissible path is chosen is
/// the finder's business. find() must not modify the graph and must stay deterministic:
/// the same graph and request give the same path.
#include <hexcut/Geometry/Curve.hh>
#include <algorithm>
#include <vector>

namespace hexcut {

struct PathGraph {
  std::vector<Vec3> pos;
  std::vector<std::vector<std::pair<int, int>>> adj;  ///< per node: (neighbour, edge id)
  std::vector<unsigned char> blocked;                 ///< per node: used by another curve
  std::vector<unsigned char> edge_allowed;            ///< per edge id
  std::vector<double> edge_extra;                     ///< per edge id: added cost (empty = none)
  /// per node: the quads around it (null = no faces known). When given, a path may not turn
  /// inside a quad (three consecutive path nodes on one quad): once on the curve, such a quad
  /// has three nodes on it, a corner near 180 degrees that no smoothing opens (where the curve
  /// bends, the quad's hex is then left to a corner pillow, which fails at a concave crease
  /// such as a blind floor). Edge matching drops the faces only when no path obeys the rule.
  const std::vector<std::vector<int>>* node_faces = nullptr;
  /// Calls `_f(neighbour, edge, extra_cost)` for every admissible move out of `_node`, in the
  /// order of adj[_node]: the edge is allowed, the neighbour is usable or is `_to` (the
  /// target: it may already belong to another curve), and, when node_faces is set, the step
  /// `_prev` -> `_node` -> neighbour does not turn inside a quad. `_prev` is `_node`'s
  /// predecessor on the path being built, -1 at the start (no turn rule for the first step).
  /// extra_cost is extra(edge). Every finder steps only along these moves (see the PathFinder
  /// concept above).
  template <class F>
  void for_each_step(int _prev, int _node, int _to, F&& _f) const {
    for (const auto& [nb, e] : adj[std::size_t(_node)]) {
      if (!edge_allowed[std::size_t(e)]) continue;
      if (nb != _to && !usable(nb)) continue;
      if (turns_in_face(_prev, _node, nb)) continue;  // node_faces
      _f(nb, e, extra(e));
    }
  }
  /// Whether `_path` keeps the graph's rules: it starts at `_from`, ends at `_to`, and every
  /// step is a move for_each_step() offers given the node before. An empty path is admitted
  /// (it means "no path"). What the PathFinder contract asks of find()'s result.
  bool admits(const std::vector<int>& _path, int _from, int _to) const {
    if (_path.empty()) return true;
    if (_path.front() != _from || _path.back() != _to) return false;
    for (std::size_t k = 1; k < _path.size(); ++k) {
      bool ok = false;
      for_each_step(k >= 2 ? _path[k - 2] : -1, _path[k - 1], _to, [&](int _nb, int, double) { ok = ok || _nb == _path[k]; });
      if (!ok) return false;
    }
    return true;
  }
  bool usable(int _n) const { return !blocked[_n]; }
  double extra(int _e) const { return edge_extra.empty() ? 0.0 : edge_extra[_e]; }
  bool turns_in_face(int _a, int _b, int _c) const {
    if (!node_faces || _a < 0) return false;
    const auto& nf = *node_faces;
    for (int f : nf[_a])
      if (std::find(nf[_b].begin(), nf[_b].end(), f) != nf[_b].end() && std::find(nf[_c].begin(), nf[_c].end(), f) != nf[_c].end())
        return true;
    return false;
  }
};

struct PathRequest {
  const Curve* curve = nullptr;  ///< the curve to follow, from its front() to its back()
  int from = -1, to = -1;
  double h = 1.0;                ///< mean edge length: search windows scale with it
  double window = 4.0;           ///< arc-length window (x h) for projecting path nodes (EdgeMatchOptions)
};

} // namespace hexcut
