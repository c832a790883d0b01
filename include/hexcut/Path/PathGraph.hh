#pragma once
/// \file PathGraph.hh
/// What a PathFinder policy searches: mesh nodes with positions and the mesh edges allowed for
/// one curve (rim edges for an intersection line, cut-surface edges for a tool edge), and the
/// request: the curve to follow and the two matched end nodes.
///
/// PathFinder concept: `std::vector<int> find(const PathGraph&, const PathRequest&) const`
/// returning the node sequence from `from` to `to` (both included), empty when no path exists.
#include <hexcut/Cut/Curve.hh>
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
