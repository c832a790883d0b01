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
#include <hexcut/Path/CurveAStar.hh>
#include <hexcut/Weights/Weights.hh>
#include <cmath>

namespace hexcut {

template <class Weights = DefaultWeights>
class CostAStarPathFinderT {
public:
  CostAStarPathFinderT() = default;
  explicit CostAStarPathFinderT(const Weights& _w) : w_(_w) {}
  const Weights& weights() const { return w_; }

  std::vector<int> find(const PathGraph& _g, const PathRequest& _r) const {
    const double L = _r.curve->length();
    return detail::curve_astar(_g, _r, [&](int o, int nb, int, double x, double go, double so, const Vec3&, const Curve::Projection& pr) {
      const double len = (_g.pos[nb] - _g.pos[o]).norm();
      return std::make_pair(go + std::abs(pr.s - so) + w_.lambda() * pr.dist * len / _r.h + x, std::abs(L - pr.s));
    });
  }

private:
  Weights w_{};
};

using CostAStarPathFinder = CostAStarPathFinderT<DefaultWeights>;

} // namespace hexcut
