#pragma once
/// \file AStarPathFinderT.hh
/// The paper's A* edge matching. For a node N reached from O, with Np and Op their closest
/// points on the curve and B the curve's end:
///   g(N) = g(O) + arc(Op, Np)            (progress along the curve)
///   h(N) = |Op N| + lambda |N Np| + arc(Np, B)
/// lambda (Weights::lambda(), 3 in the paper) keeps the path close to the curve. g also adds the
/// graph's per-edge extra cost (PathGraph::edge_extra, passed by PathGraph::for_each_step), which edge matching uses to prefer the
/// crease of the cut surface that has the curve's two side faces on its two sides.
#include <hexcut/Path/CurveAStar.hh>
#include <hexcut/Weights/Weights.hh>
#include <cmath>

namespace hexcut {

template <class Weights = DefaultWeights>
class AStarPathFinderT {
public:
  AStarPathFinderT() = default;
  explicit AStarPathFinderT(const Weights& _w) : w_(_w) {}
  const Weights& weights() const { return w_; }

  std::vector<int> find(const PathGraph& _g, const PathRequest& _r) const {
    const double L = _r.curve->length();
    return detail::curve_astar(_g, _r, [&](int, int nb, int, double x, double go, double so, const Vec3& op, const Curve::Projection& pr) {
      return std::make_pair(go + std::abs(pr.s - so) + x,
                            (_g.pos[nb] - op).norm() + w_.lambda() * pr.dist + std::abs(L - pr.s));
    });
  }

private:
  Weights w_{};
};

using AStarPathFinder = AStarPathFinderT<DefaultWeights>;

} // namespace hexcut
