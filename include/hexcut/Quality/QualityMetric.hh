#pragma once
/// \file QualityMetric.hh
/// How the core reads a quality metric policy (the QualityMetric concept,
/// doc/Concepts/QualityMetric.hh): through four words of vocabulary -- `higher_is_better`,
/// `best()`, `acceptable()` and `is_degenerate(q)` -- from which it derives one common scale,
/// the *score*:
///
///   score(q) = -1                 where is_degenerate(q) (an unusable hex, whatever it reads)
///            = q / best()         when higher is better (the scaled Jacobian: q itself)
///            = best() / q         when lower is better (a condition number: 1/kappa)
///
/// so 1 is a perfect hex, the score falls towards 0 as the hex worsens, and it is negative
/// where the metric says inverted. Every quality threshold of the cut (SmoothingOptions,
/// RelaxOptions, CutOptions::pillow_skip_min) is a score, and every optimiser (point matching,
/// the smoother, the relaxation, the pillow decision) maximises scores, so a metric where lower
/// is better is optimised the right way round. A metric whose values do not fit this mapping
/// may define `static double score(double)` itself; it is used instead.
///
/// Validity is not a matter of the metric: a hex is inverted when its scaled Jacobian says so
/// (ResultCheck.hh), the evaluator's and Verdict's rule, whatever metric the cut optimises.
#include <hexcut/Quality/ScaledJacobian.hh>
#include <type_traits>
#include <utility>

namespace hexcut {

namespace detail {
template <class Q, class = void>
struct has_own_score : std::false_type {};
template <class Q>
struct has_own_score<Q, std::void_t<decltype(Q::score(0.0))>> : std::true_type {};
}  // namespace detail

/// The score of a value of metric Q (see the file comment). NaN stays NaN.
template <class Q>
inline double quality_score(double _q) {
  if constexpr (detail::has_own_score<Q>::value) {
    return Q::score(_q);
  } else {
    if (Q::is_degenerate(_q)) return -1.0;
    if constexpr (Q::higher_is_better) return _q / Q::best();
    else return Q::best() / _q;
  }
}

/// The score of one hex.
template <class Q, class Points>
inline double hex_score(const Points& _p) {
  return quality_score<Q>(Q::evaluate(_p));
}

/// The score below which metric Q calls a hex poor.
template <class Q>
inline double acceptable_score() {
  return quality_score<Q>(Q::acceptable());
}

}  // namespace hexcut
