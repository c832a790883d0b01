#pragma once
/// \file Curve.hh
/// An arc-length parametrised space curve through sample points: the geometry behind NAGES
/// edges (tool feature edges, tool/boundary intersection lines) and the mesh's own sharp edges.
/// Nodes matched to a curve slide along it by parameter; projection searches near a hint so a
/// long curve costs O(window), not O(samples).
#include <hexcut/Core/Types.hh>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace hexcut {

class Curve {
public:
  Curve() = default;
  explicit Curve(std::vector<Vec3> _pts, bool _closed = false) : pts_(std::move(_pts)), closed_(_closed) {
    if (closed_ && pts_.size() > 1 && (pts_.front() - pts_.back()).norm() > 0) pts_.push_back(pts_.front());
    s_.assign(pts_.size(), 0.0);
    for (std::size_t i = 1; i < pts_.size(); ++i) s_[i] = s_[i - 1] + (pts_[i] - pts_[i - 1]).norm();
  }
  bool closed() const { return closed_; }
  double length() const { return s_.empty() ? 0.0 : s_.back(); }
  const std::vector<Vec3>& points() const { return pts_; }
  std::size_t n_segments() const { return pts_.size() < 2 ? 0 : pts_.size() - 1; }
  const Vec3& front() const { return pts_.front(); }
  const Vec3& back() const { return pts_.back(); }
  /// Maps the curve by p -> _scale p + _shift (arc lengths scale with it).
  void transform(double _scale, const Vec3& _shift) {
    for (Vec3& p : pts_) p = _scale * p + _shift;
    for (double& s : s_) s *= _scale;
  }

  /// The point at arc length _s (clamped, or wrapped on a closed curve).
  Vec3 at(double _s) const {
    if (pts_.size() == 1) return pts_[0];
    _s = normalize(_s);
    std::size_t i = segment_of(_s);
    double l = s_[i + 1] - s_[i];
    double t = l > 0 ? (_s - s_[i]) / l : 0.0;
    return (1 - t) * pts_[i] + t * pts_[i + 1];
  }
  /// Unit tangent at arc length _s.
  Vec3 tangent(double _s) const {
    if (pts_.size() < 2) return Vec3(1, 0, 0);
    std::size_t i = segment_of(normalize(_s));
    Vec3 d = pts_[i + 1] - pts_[i];
    double n = d.norm();
    return n > 0 ? Vec3(d / n) : Vec3(1, 0, 0);
  }

  struct Projection { Vec3 point; double s; double dist; };
  /// Closest point on the whole curve.
  Projection project(const Vec3& _p) const { return project_range(_p, 0, n_segments()); }
  /// Closest point among the segments within _window arc length of _hint.
  Projection project_near(const Vec3& _p, double _hint, double _window) const {
    if (n_segments() == 0) return {pts_.empty() ? _p : pts_[0], 0.0, pts_.empty() ? 0.0 : (_p - pts_[0]).norm()};
    if (closed_ && 2 * _window >= length()) return project(_p);
    double lo = _hint - _window, hi = _hint + _window;
    if (!closed_) {
      std::size_t a = segment_of(std::max(0.0, lo)), b = segment_of(std::min(length(), hi)) + 1;
      return project_range(_p, a, b);
    }
    // closed: up to two ranges
    Projection best{_p, 0, std::numeric_limits<double>::infinity()};
    for (double shift : {-length(), 0.0, length()}) {
      double l2 = std::max(0.0, lo + shift), h2 = std::min(length(), hi + shift);
      if (l2 >= h2) continue;
      auto pr = project_range(_p, segment_of(l2), segment_of(h2) + 1);
      if (pr.dist < best.dist) best = pr;
    }
    return best;
  }
  /// Wraps a parameter into [0, length) on a closed curve, clamps it on an open one.
  double normalize(double _s) const {
    double L = length();
    if (L <= 0) return 0;
    if (closed_) { _s = std::fmod(_s, L); if (_s < 0) _s += L; return _s; }
    return std::clamp(_s, 0.0, L);
  }
  /// Signed parameter difference b - a, the short way round on a closed curve.
  double delta(double _a, double _b) const {
    double d = _b - _a;
    if (closed_) { double L = length(); d = std::fmod(d, L); if (d > L / 2) d -= L; if (d < -L / 2) d += L; }
    return d;
  }

  /// Points every ~_spacing of arc length, ends included (a closed curve's start not repeated).
  std::vector<Vec3> samples(double _spacing) const {
    const double L = length();
    int n = std::max(closed_ ? 3 : 1, int(std::ceil(L / std::max(_spacing, 1e-300))));
    std::vector<Vec3> out;
    for (int k = 0; k <= n; ++k) {
      if (closed_ && k == n) break;
      out.push_back(at(L * k / n));
    }
    return out;
  }

  /// The piece between parameters _a and _b (_a < _b; on a closed curve _b may exceed length()).
  Curve sub(double _a, double _b) const {
    std::vector<Vec3> out{at(_a)};
    double L = length();
    for (double base : {0.0, L}) {
      for (std::size_t i = 1; i + 1 < pts_.size() + (closed_ ? 1 : 0) && i < pts_.size(); ++i) {
        double si = s_[i] + base;
        if (si > _a && si < _b) out.push_back(pts_[i]);
      }
      if (!closed_) break;
    }
    out.push_back(at(_b));
    return Curve(std::move(out), false);
  }

private:
  std::size_t segment_of(double _s) const {
    auto it = std::upper_bound(s_.begin(), s_.end(), _s);
    std::size_t i = it == s_.begin() ? 0 : std::size_t(it - s_.begin()) - 1;
    return std::min(i, n_segments() - 1);
  }
  Projection project_range(const Vec3& _p, std::size_t _a, std::size_t _b) const {
    Projection best{pts_.empty() ? _p : pts_[0], 0.0, std::numeric_limits<double>::infinity()};
    _b = std::min(_b, n_segments());
    for (std::size_t i = _a; i < _b; ++i) {
      Vec3 d = pts_[i + 1] - pts_[i];
      double l2 = d.squaredNorm();
      double t = l2 > 0 ? std::clamp((_p - pts_[i]).dot(d) / l2, 0.0, 1.0) : 0.0;
      Vec3 q = pts_[i] + t * d;
      double dist = (q - _p).norm();
      if (dist < best.dist) best = {q, s_[i] + t * (s_[i + 1] - s_[i]), dist};
    }
    return best;
  }

  std::vector<Vec3> pts_;
  std::vector<double> s_;
  bool closed_ = false;
};

} // namespace hexcut
