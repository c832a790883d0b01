#pragma once
/// \file PathGraph.hh
/// What a PathFinder policy searches: mesh nodes with positions and the mesh edges allowed for
/// one curve (rim edges for an intersection line, cut-surface edges for a tool edge), and the
/// request: the curve to follow and the two matched end nodes.
///
/// PathFinder concept: `std::vector<int> find(const PathGraph&, const PathRequest&) const`
/// returning the node sequence from `from` to `to` (both included), empty when no path exists.
#include <hexcut/Cut/Curve.hh>
#include <vector>

namespace hexcut {

struct PathGraph {
  std::vector<Vec3> pos;
  std::vector<std::vector<std::pair<int, int>>> adj;  ///< per node: (neighbour, edge id)
  std::vector<unsigned char> blocked;                 ///< per node: used by another curve
  std::vector<unsigned char> edge_allowed;            ///< per edge id
  std::vector<double> edge_extra;                     ///< per edge id: added cost (empty = none)
  bool usable(int _n) const { return !blocked[_n]; }
  double extra(int _e) const { return edge_extra.empty() ? 0.0 : edge_extra[_e]; }
};

struct PathRequest {
  const Curve* curve = nullptr;  ///< the curve to follow, from its front() to its back()
  int from = -1, to = -1;
  double h = 1.0;                ///< mean edge length: search windows scale with it
};

} // namespace hexcut
