#pragma once
/// \file ScaledJacobian.hh
/// Hex scaled Jacobian, value-for-value equal to Verdict's hex_scaled_jacobian as shipped in
/// VTK 9.1 (what vtkMeshQuality::SetHexQualityMeasureToScaledJacobian reports, and what the
/// evaluator scores). Node order is VTK_HEXAHEDRON: 0-3 the bottom quad, i+4 above i.
///
/// Verdict's rules, reproduced exactly:
/// - nine Jacobians: the centre one (from the three averaged edge directions) and one per
///   corner (the three edges leaving that corner, in right-handed order);
/// - each is det / (|a| |b| |c|), computed as dot(a, cross(b, c)) / sqrt(|a|^2 |b|^2 |c|^2);
/// - if any of the 27 vectors has squared length <= 1e-30 (an absolute threshold: VTK 9.1's
///   Verdict does not rescale the element), the whole element scores +1e30 ("degenerate"),
///   not 0 -- a collapsed edge looks *perfect* to the evaluator's mean, so avoid producing one;
/// - otherwise the result is the minimum (NaN terms never win a `<`), clamped to [-1e30, 1e30].
#include <hexcut/Core/Types.hh>

#include <array>
#include <cmath>

namespace hexcut {

namespace detail {

/// Verdict's VERDICT_DBL_MIN / VERDICT_DBL_MAX in the VTK 9.1 snapshot.
constexpr double sj_len_sq_min = 1.0e-30;
constexpr double sj_dbl_max = 1.0e30;

struct SjVec {
  double x, y, z;
};

inline SjVec sj_sub(const SjVec& a, const SjVec& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline double sj_len_sq(const SjVec& a) { return a.x * a.x + a.y * a.y + a.z * a.z; }

/// dot(a, cross(b, c)), with Verdict's operand order so rounding matches.
inline double sj_triple(const SjVec& a, const SjVec& b, const SjVec& c) {
  const double cx = b.y * c.z - b.z * c.y;
  const double cy = b.z * c.x - b.x * c.z;
  const double cz = b.x * c.y - b.y * c.x;
  return a.x * cx + a.y * cy + a.z * cz;
}

/// The three edges leaving corner i, as (xi, eta, zeta) node indices: Verdict's table.
constexpr int sj_corner[8][4] = {
    {0, 1, 3, 4}, {1, 2, 0, 5}, {2, 3, 1, 6}, {3, 0, 2, 7},
    {4, 7, 5, 0}, {5, 4, 6, 1}, {6, 5, 7, 2}, {7, 6, 4, 3},
};

template <class Points>
inline void sj_load(const Points& _p, SjVec (&_n)[8]) {
  for (int i = 0; i < 8; ++i)
    _n[i] = {double(_p[i][0]), double(_p[i][1]), double(_p[i][2])};
}

/// Centre Jacobian columns: each summed in Verdict's order (calc_hex_efg 1, 2, 3).
inline void sj_centre(const SjVec (&n)[8], SjVec& a, SjVec& b, SjVec& c) {
  auto acc = [&](int i0, int j0, int i1, int j1, int i2, int j2, int i3, int j3) {
    SjVec e = sj_sub(n[i0], n[j0]);
    const SjVec e1 = sj_sub(n[i1], n[j1]), e2 = sj_sub(n[i2], n[j2]), e3 = sj_sub(n[i3], n[j3]);
    e = {e.x + e1.x, e.y + e1.y, e.z + e1.z};
    e = {e.x + e2.x, e.y + e2.y, e.z + e2.z};
    e = {e.x + e3.x, e.y + e3.y, e.z + e3.z};
    return e;
  };
  a = acc(1, 0, 2, 3, 5, 4, 6, 7);
  b = acc(2, 0, 3, 1, 6, 4, 7, 5);
  c = acc(4, 0, 5, 1, 6, 2, 7, 3);
}

/// Scaled Jacobian of one frame; false when an edge is (numerically) zero-length.
inline bool sj_scaled(const SjVec& a, const SjVec& b, const SjVec& c, double& out) {
  const double det = sj_triple(a, b, c);
  const double l1 = sj_len_sq(a), l2 = sj_len_sq(b), l3 = sj_len_sq(c);
  if (l1 <= sj_len_sq_min || l2 <= sj_len_sq_min || l3 <= sj_len_sq_min) {
    out = sj_dbl_max;
    return false;
  }
  out = det / std::sqrt(l1 * l2 * l3);
  return true;
}

/// Fills out[0..7] (corners) and out[8] (centre); degenerate frames get +1e30.
/// Returns false if any frame was degenerate.
inline bool sj_all(const SjVec (&n)[8], double (&out)[9]) {
  bool ok = true;
  for (int i = 0; i < 8; ++i) {
    const int* k = sj_corner[i];
    ok &= sj_scaled(sj_sub(n[k[1]], n[k[0]]), sj_sub(n[k[2]], n[k[0]]), sj_sub(n[k[3]], n[k[0]]),
                    out[i]);
  }
  SjVec a, b, c;
  sj_centre(n, a, b, c);
  ok &= sj_scaled(a, b, c, out[8]);
  return ok;
}

/// Verdict's final step: minimum with `<` (so NaN terms are skipped), then clamping.
inline double sj_reduce(const double (&v)[9]) {
  double m = sj_dbl_max;
  for (double x : v)
    if (x < m) m = x;
  return m > 0 ? std::fmin(m, sj_dbl_max) : std::fmax(m, -sj_dbl_max);
}

} // namespace detail

/// Quality metric policy: Verdict / VTK hex scaled Jacobian, in [-1, 1] (1 = perfect box),
/// or +1e30 for an element with a zero-length edge (see the file comment).
/// A model of the QualityMetric concept (doc/Concepts/QualityMetric.hh): higher is better,
/// best 1, acceptable from 0.2 (the evaluator's and the paper's line between bad and usable
/// hexes), so its score (QualityMetric.hh) is the value itself.
struct ScaledJacobian {
  static constexpr const char* name = "scaled_jacobian";
  /// What Verdict returns for an element with a (numerically) zero-length edge.
  static constexpr double degenerate_value = detail::sj_dbl_max;
  static constexpr bool higher_is_better = true;
  static constexpr double best() { return 1.0; }
  static constexpr double acceptable() { return 0.2; }
  /// Verdict's sentinel for a zero-length edge (NaN is not degenerate: it never wins a `<`).
  static constexpr bool is_degenerate(double _q) { return _q > 1e29; }

  /// Any 8 points indexable as p[i][k] (std::array<Vec3,8>, double[8][3], OpenMesh points...).
  template <class Points>
  static double evaluate(const Points& _p) {
    detail::SjVec n[8];
    detail::sj_load(_p, n);
    double v[9];
    if (!detail::sj_all(n, v)) return degenerate_value;
    return detail::sj_reduce(v);
  }
  static double evaluate(const std::array<Vec3, 8>& _p) { return evaluate<std::array<Vec3, 8>>(_p); }

  /// out[0..7]: corner scaled Jacobians (corner i = node i), out[8]: the centre one.
  /// A degenerate frame reads +1e30; evaluate() is +1e30 if any entry is, else min(out).
  template <class Points>
  static void corner_values(const Points& _p, std::array<double, 9>& _out) {
    detail::SjVec n[8];
    detail::sj_load(_p, n);
    double v[9];
    detail::sj_all(n, v);
    for (int i = 0; i < 9; ++i) _out[i] = v[i];
  }
  static void corner_values(const std::array<Vec3, 8>& _p, std::array<double, 9>& _out) {
    corner_values<std::array<Vec3, 8>>(_p, _out);
  }

  /// Cheap inversion test for an optimizer: min of the 8 unscaled corner determinants
  /// (same edge frames as above; > 0 for every corner of a valid hex). No sqrt, no centre term.
  template <class Points>
  static double min_corner_determinant(const Points& _p) {
    detail::SjVec n[8];
    detail::sj_load(_p, n);
    double m = 0;
    for (int i = 0; i < 8; ++i) {
      const int* k = detail::sj_corner[i];
      const double d = detail::sj_triple(detail::sj_sub(n[k[1]], n[k[0]]), detail::sj_sub(n[k[2]], n[k[0]]),
                                         detail::sj_sub(n[k[3]], n[k[0]]));
      if (i == 0 || d < m) m = d;
    }
    return m;
  }
  static double min_corner_determinant(const std::array<Vec3, 8>& _p) {
    return min_corner_determinant<std::array<Vec3, 8>>(_p);
  }
};

} // namespace hexcut
