/// \file QualityMetric.h
/// \brief Concept (documentation only, never compiled): a per-hex quality measure the cut
/// optimises.
///
/// \concept QualityMetric
/// Models: hexcut::ScaledJacobian (Verdict's, higher is better, the default) and
/// hexcut::ConditionNumber (Verdict's hex condition, lower is better). Checked by
/// hexcut::check_quality_metric (Concepts/PolicyChecks.hh).
///
/// The core never compares raw values. It reads four words of vocabulary (higher_is_better,
/// best, acceptable, is_degenerate) and maps every value to a *score* (Quality/QualityMetric.hh):
/// -1 where degenerate, q / best() when higher is better, best() / q when lower is better. So
/// 1 is a perfect hex, the score falls towards 0 as the hex worsens and is negative where the
/// metric says inverted. Point matching (the best worst-adjacent hex), the smoother (max-min
/// moves and the soft-min energy over corner_values), the relaxation's poor-hex test and the
/// pillow decision all maximise scores; every quality threshold in CutOptions is a score.
/// A metric whose values do not fit that mapping may define `static double score(double)`.
///
/// What the metric does not decide: validity. A hex is inverted by its scaled Jacobian (the
/// evaluator's and Verdict's rule), and the report's quality figures and the hexcut_sj array
/// are scaled Jacobians, whatever metric the cut optimised.
namespace hexcut {
class QualityMetric {
public:
  /// A short name ("scaled_jacobian").
  static constexpr const char* name = "...";
  /// Whether larger values are better.
  static constexpr bool higher_is_better = true;
  /// The value of a perfect hex (a cube). Non-zero.
  static constexpr double best();
  /// The threshold between poor and acceptable hexes (0.2 for the scaled Jacobian).
  static constexpr double acceptable();
  /// Whether a value says the hex is unusable whatever it reads (Verdict's 1e30).
  static bool is_degenerate(double q);
  /// The value of one hex; `p[i][k]`: 8 points in VTK_HEXAHEDRON order.
  template <class Points> static double evaluate(const Points& p);
  /// The value at each of the eight corners (out[i]: corner i) and the centre (out[8]), on the
  /// same scale as evaluate(); inverted corners should read as worse than any valid one.
  template <class Points> static void corner_values(const Points& p, std::array<double, 9>& out);
};
}  // namespace hexcut
