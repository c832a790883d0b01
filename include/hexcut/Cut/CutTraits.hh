#pragma once
/// \file CutTraits.hh
/// The policy bundle of a cut, one type a user derives from to override one member:
///
/// \code
///   struct MyCut : hexcut::DefaultCutTraits { using Weights = hexcut::FixedWeightsT<5, 2>; };
///   struct MyPaths : hexcut::DefaultCutTraits {
///     template <class W> using PathFinder = hexcut::DijkstraPathFinder_for<W>; };
/// \endcode
///
/// Members: `Kernel<ToolMesh>` (intersection kernel), `PathFinder<Weights>` (edge matching),
/// `FaceMatcher<Weights>` (face matching), `Quality` (metric), `Weights` (lambda and a).
/// PathFinder and FaceMatcher are templates of the weights, so overriding Weights alone
/// re-weights both. This header has no kernel: DefaultCutTraits (Kernel/Cgal/DefaultCutTraits.hh)
/// adds the CGAL one, so code that brings its own kernel never compiles CGAL.
#include <hexcut/Cut/internal/FaceMatching.hh>
#include <hexcut/Path/AStarPathFinderT.hh>
#include <hexcut/Path/CostAStarPathFinderT.hh>
#include <hexcut/Path/DijkstraPathFinder.hh>
#include <hexcut/Quality/ScaledJacobian.hh>
#include <hexcut/Weights/Weights.hh>

namespace hexcut {

/// Adapts the weight-free Dijkstra finder to the PathFinder<Weights> slot.
template <class W>
struct DijkstraPathFinder_for : DijkstraPathFinder {
  DijkstraPathFinder_for() = default;
  explicit DijkstraPathFinder_for(const W&) {}
};

/// Everything but the kernel: the paper's face matching and weights; its A* terms, summed
/// along the path and searched exactly (CostAStarPathFinderT.hh says why; the paper's own
/// search is AStarPathFinderT, one `using` away).
struct CutTraitsBase {
  using Weights = DefaultWeights;
  template <class W> using PathFinder = CostAStarPathFinderT<W>;
  template <class W> using FaceMatcher = RegionFaceMatcherT<W>;
  using Quality = ScaledJacobian;
};

} // namespace hexcut
