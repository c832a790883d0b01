#pragma once
/// \file BSpline.hh
/// An interpolating cubic B-spline through the points of a NAGES curve, parametrised by arc
/// length (chord length of the samples), with point evaluation and closest-point projection.
///
/// Open curves have natural ends (the spline starts and ends at the end samples); closed curves
/// are periodic. Fit through evenly spaced samples (Curve::samples) so the index-uniform basis
/// follows arc length. The
/// control points come from one banded (tridiagonal, or cyclic) solve with Eigen. Matching uses
/// the exact polyline (Curve), which lies on the tessellated tool; the spline is the smooth
/// description of the same line (its deviation from the samples is reported by max_deviation()).
#include <hexcut/Core/Types.hh>
#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <vector>

namespace hexcut {

class BSplineCurve {
public:
  BSplineCurve() = default;

  /// Fits through _pts (at least 2). On a closed curve the first point is not repeated at the end.
  BSplineCurve(const std::vector<Vec3>& _pts, bool _closed) : closed_(_closed) {
    const int n = int(_pts.size());
    if (n < 2) { if (n == 1) { ctrl_ = {_pts[0]}; knots_ = {0.0}; } return; }
    // chord-length parameters
    std::vector<double> t(n, 0.0);
    for (int i = 1; i < n; ++i) t[i] = t[i - 1] + (_pts[i] - _pts[i - 1]).norm();
    length_ = closed_ ? t[n - 1] + (_pts[0] - _pts[n - 1]).norm() : t[n - 1];
    knots_ = t;
    // Uniform-in-index cubic B-spline interpolation: P(i) = (c[i-1] + 4 c[i] + c[i+1]) / 6.
    // Open: natural ends c[-1] = 2c[0]-c[1] (so P(0) = c[0]); closed: periodic.
    Eigen::SparseMatrix<double> A(n, n);
    std::vector<Eigen::Triplet<double>> trip;
    for (int i = 0; i < n; ++i) {
      if (!closed_ && (i == 0 || i == n - 1)) { trip.emplace_back(i, i, 1.0); continue; }
      trip.emplace_back(i, (i - 1 + n) % n, 1.0 / 6);
      trip.emplace_back(i, i, 4.0 / 6);
      trip.emplace_back(i, (i + 1) % n, 1.0 / 6);
    }
    A.setFromTriplets(trip.begin(), trip.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(A);
    Eigen::MatrixXd B(n, 3);
    for (int i = 0; i < n; ++i) B.row(i) = _pts[i].transpose();
    Eigen::MatrixXd C = lu.solve(B);
    ctrl_.resize(n);
    for (int i = 0; i < n; ++i) ctrl_[i] = C.row(i).transpose();
  }

  bool closed() const { return closed_; }
  double length() const { return length_; }
  /// Maps the curve by p -> _scale p + _shift (a B-spline is affine invariant: its control
  /// points map; knots are arc lengths and scale).
  void transform(double _scale, const Vec3& _shift) {
    for (Vec3& c : ctrl_) c = _scale * c + _shift;
    for (double& k : knots_) k *= _scale;
    length_ *= _scale;
  }
  std::size_t n_points() const { return ctrl_.size(); }

  /// The point at arc-length parameter _s (chord length of the fitted samples).
  Vec3 at(double _s) const {
    const int n = int(ctrl_.size());
    if (n == 0) return Vec3::Zero();
    if (n == 1) return ctrl_[0];
    double u = index_of(_s);
    int i = int(std::floor(u));
    double f = u - i;
    // segment between samples i and i+1 uses controls i-1..i+2
    auto c = [&](int k) {
      if (closed_) return ctrl_[((k % n) + n) % n];
      if (k < 0) return Vec3(2 * ctrl_[0] - ctrl_[1]);
      if (k >= n) return Vec3(2 * ctrl_[n - 1] - ctrl_[n - 2]);
      return ctrl_[k];
    };
    const double b0 = (1 - f) * (1 - f) * (1 - f) / 6, b1 = (3 * f * f * f - 6 * f * f + 4) / 6,
                 b2 = (-3 * f * f * f + 3 * f * f + 3 * f + 1) / 6, b3 = f * f * f / 6;
    return b0 * c(i - 1) + b1 * c(i) + b2 * c(i + 1) + b3 * c(i + 2);
  }

  struct Projection { Vec3 point; double s; double dist; };
  /// Closest point: a sampled search, then golden-section refinement on the best span.
  Projection project(const Vec3& _p, int _samples_per_span = 4) const {
    Projection best{at(0), 0.0, (at(0) - _p).norm()};
    const int m = std::max(1, int(ctrl_.size()) - (closed_ ? 0 : 1)) * _samples_per_span;
    const double ds = length_ / m;
    for (int k = 0; k <= m; ++k) {
      double s = k * ds;
      double d = (at(s) - _p).norm();
      if (d < best.dist) best = {at(s), s, d};
    }
    double lo = best.s - ds, hi = best.s + ds;
    if (!closed_) { lo = std::max(0.0, lo); hi = std::min(length_, hi); }
    const double g = 0.5 * (std::sqrt(5.0) - 1);
    for (int it = 0; it < 40; ++it) {
      double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
      if ((at(a) - _p).norm() < (at(b) - _p).norm()) hi = b; else lo = a;
    }
    double s = 0.5 * (lo + hi);
    Vec3 q = at(s);
    double d = (q - _p).norm();
    if (d < best.dist) best = {q, closed_ ? std::fmod(s + length_, length_) : s, d};
    return best;
  }

  /// Largest distance between the fitted curve and the polyline through the samples, checked at
  /// the mid-parameters of the spans (the spline passes through the samples themselves).
  double max_deviation(const std::vector<Vec3>& _pts) const {
    double worst = 0;
    const int n = int(_pts.size());
    for (int i = 0; i + 1 < n + (closed_ ? 1 : 0); ++i) {
      const Vec3& a = _pts[i];
      const Vec3& b = _pts[(i + 1) % n];
      double sa = knots_[i], sb = (i + 1 < n) ? knots_[i + 1] : length_;
      Vec3 q = at(0.5 * (sa + sb));
      Vec3 d = b - a;
      double l2 = d.squaredNorm();
      double t = l2 > 0 ? std::clamp((q - a).dot(d) / l2, 0.0, 1.0) : 0.0;
      worst = std::max(worst, (a + t * d - q).norm());
    }
    return worst;
  }

private:
  /// Arc length -> fractional sample index.
  double index_of(double _s) const {
    const int n = int(knots_.size());
    if (closed_) { _s = std::fmod(_s, length_); if (_s < 0) _s += length_; }
    else _s = std::clamp(_s, 0.0, length_);
    auto it = std::upper_bound(knots_.begin(), knots_.end(), _s);
    int i = std::max(0, int(it - knots_.begin()) - 1);
    if (!closed_ && i >= n - 1) return double(n - 1) - 1e-12;
    double sa = knots_[i], sb = (i + 1 < n) ? knots_[i + 1] : length_;
    return i + (sb > sa ? (_s - sa) / (sb - sa) : 0.0);
  }

  std::vector<Vec3> ctrl_;
  std::vector<double> knots_;
  double length_ = 0.0;
  bool closed_ = false;
};

}  // namespace hexcut
