/// \file Weights.h
/// \brief Concept (documentation only, never compiled): the paper's two weights.
///
/// \concept Weights
/// The weights of edge and face matching. Models: hexcut::DefaultWeights (lambda = a = 3, the
/// paper's), hexcut::FixedWeightsT<L, A, D> (compile time), hexcut::RuntimeWeights (the
/// command line's --lambda and --a). Checked by hexcut::check_weights (Concepts/PolicyChecks.hh).
namespace hexcut {
class Weights {
public:
  /// Default- and copy-constructible: the cutter holds one, and hands it to the PathFinder and
  /// FaceMatcher it builds.
  Weights();
  Weights(const Weights&);
  /// lambda: the weight of |N Np|, the distance of a path node N to the curve, in the A*
  /// heuristic h = |Op N| + lambda |N Np| + arc(Np, B). 3 in the paper.
  double lambda() const;
  /// a: the base of the distance penalty a^(-dis) in the advancing-front face score
  /// fe = |1 - 2 theta / pi| a^(-dis). 3 in the paper.
  double a() const;
};
}  // namespace hexcut
