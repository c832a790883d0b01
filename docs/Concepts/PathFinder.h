/// \file PathFinder.h
/// \brief Concept (documentation only, never compiled): edge matching's path search.
///
/// \concept PathFinder
/// Finds the chain of mesh edges a NAGES curve is matched to. Models:
/// hexcut::CostAStarPathFinderT<W> (the default: the paper's A* terms, summed along the path,
/// searched exactly), hexcut::AStarPathFinderT<W> (the paper's own search),
/// hexcut::DijkstraPathFinder_for<W>. A CutTraits bundle names it as
/// `template <class W> using PathFinder = ...;`. Checked by hexcut::check_path_finder.
///
/// The rules every path obeys (allowed edges only, no node another curve holds, no turn inside
/// a quad) are the graph's, not the finder's: a finder moves only along
/// PathGraph::for_each_step (Path/PathGraph.hh), which offers exactly the admissible moves.
namespace hexcut {
class PathFinder {
public:
  /// Built from the cut's weights (W models Weights).
  template <class W> explicit PathFinder(const W& weights);
  /// The node sequence from `r.from` to `r.to`, both included, following `*r.curve`; empty
  /// when no admissible path exists. Must be const and reentrant (one finder serves every curve).
  std::vector<int> find(const PathGraph& g, const PathRequest& r) const;
};
}  // namespace hexcut
