#pragma once
/// \file Matching.hh
/// What point, edge and face matching decide for each node of the cut surface Q: where it goes
/// (`target`) and what it stays bound to afterwards (`constraint`). Pillowing then puts a new
/// node at `target` and the smoother keeps it on its constraint.
#include <hexcut/Cut/internal/CutSurface.hh>
#include <hexcut/Cut/internal/Nages.hh>

namespace hexcut {

struct MatchState {
  std::vector<Vec3> target;                 ///< per Q node
  std::vector<NodeConstraint> constraint;   ///< per Q node (ToolPatch, ToolCurve or Fixed)
  std::vector<unsigned char> assigned;      ///< per Q node: a point or curve owns it
  std::vector<int> point_node;              ///< per NAGES point: matched Q node, or -1
  std::vector<std::vector<int>> edge_nodes; ///< per NAGES edge: the matched node path
  std::vector<int> quad_patch;              ///< per Q quad: tool patch from face matching
  std::vector<unsigned char> curve_edge;    ///< per Q edge: on a matched curve path
  std::size_t points_matched = 0, edges_matched = 0, edges_failed = 0, regions = 0;
  std::vector<int> failed_edges;  ///< NAGES edges left without a path
  std::size_t edge_rounds = 0;  ///< edge matching rounds run (more than 1: failed curves re-matched first)
};

} // namespace hexcut
