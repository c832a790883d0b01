#pragma once
/// \file ConditionNumber.hh
/// A second quality metric policy, one where lower is better: the hex condition number, after
/// Verdict's hex_condition. At each of the nine frames of the scaled Jacobian (the eight
/// corners and the centre, ScaledJacobian.hh), with A = [a b c] the frame's three edges,
///
///   kappa = |A|_F |A^-1|_F / 3 = sqrt((|a|^2+|b|^2+|c|^2)(|b x c|^2+|c x a|^2+|a x b|^2)) / (3 |det A|)
///
/// which is 1 for a cube corner and grows without bound as the corner flattens. The hex's
/// value is the largest of the nine; a hex with a frame of zero or negative det J (flat,
/// inverted) or a zero-length edge reads +1e30, Verdict's answer. corner_values() keeps the
/// sign for the optimisers: an inverted corner reads -kappa, so its score -1/kappa rises
/// continuously through 0 as the corner unfolds.
///
/// Unlike the scaled Jacobian, kappa also penalises a corner whose edges have very different
/// lengths (a stretched but square corner scores 1 in SJ): the cut optimised with it keeps
/// hexes nearer to cubes, at some cost to the least angle.
#include <hexcut/Quality/ScaledJacobian.hh>
#include <array>
#include <cmath>

namespace hexcut {

namespace detail {
/// Signed condition number of one frame; +1e30 for a zero edge or a zero det.
inline double frame_condition(const SjVec& a, const SjVec& b, const SjVec& c) {
  const double la = sj_len_sq(a), lb = sj_len_sq(b), lc = sj_len_sq(c);
  if (la <= sj_len_sq_min || lb <= sj_len_sq_min || lc <= sj_len_sq_min) return sj_dbl_max;
  const double det = sj_triple(a, b, c);
  if (!(det != 0.0)) return sj_dbl_max;
  auto cross_sq = [](const SjVec& u, const SjVec& v) {
    const double x = u.y * v.z - u.z * v.y, y = u.z * v.x - u.x * v.z, z = u.x * v.y - u.y * v.x;
    return x * x + y * y + z * z;
  };
  const double k = std::sqrt((la + lb + lc) * (cross_sq(b, c) + cross_sq(c, a) + cross_sq(a, b))) / (3.0 * std::abs(det));
  return det > 0 ? std::fmin(k, sj_dbl_max) : -std::fmin(k, sj_dbl_max);
}
}  // namespace detail

/// A model of the QualityMetric concept (doc/Concepts/QualityMetric.hh) where lower is better:
/// best 1 (a cube), acceptable up to 8 (the upper end of Verdict's acceptable range for
/// hex_condition), score 1/kappa.
struct ConditionNumber {
  static constexpr const char* name = "condition_number";
  static constexpr bool higher_is_better = false;
  static constexpr double best() { return 1.0; }
  static constexpr double acceptable() { return 8.0; }
  static constexpr bool is_degenerate(double _q) { return _q > 1e29; }

  /// out[0..7]: the corners' signed kappa (corner i = node i), out[8]: the centre's.
  template <class Points>
  static void corner_values(const Points& _p, std::array<double, 9>& _out) {
    detail::SjVec n[8];
    detail::sj_load(_p, n);
    for (int i = 0; i < 8; ++i) {
      const int* k = detail::sj_corner[i];
      _out[i] = detail::frame_condition(detail::sj_sub(n[k[1]], n[k[0]]), detail::sj_sub(n[k[2]], n[k[0]]),
                                        detail::sj_sub(n[k[3]], n[k[0]]));
    }
    detail::SjVec a, b, c;
    detail::sj_centre(n, a, b, c);
    _out[8] = detail::frame_condition(a, b, c);
  }
  /// The largest kappa of the nine frames, or +1e30 if any frame is inverted or degenerate.
  template <class Points>
  static double evaluate(const Points& _p) {
    std::array<double, 9> v;
    corner_values(_p, v);
    double m = 0;
    for (double x : v) {
      if (!(x > 0)) return detail::sj_dbl_max;
      m = std::fmax(m, x);
    }
    return m;
  }
};

}  // namespace hexcut
