#pragma once
/// \file Validity.hh
/// Validity of a trilinear hex everywhere inside it, not only at the nine points the scaled
/// Jacobian looks at (eight corners and the centre). A twisted hex can score well there and
/// still fold inside.
///
/// Why this is exact: for x(u,v,w) trilinear, x_u is bilinear in (v,w) and constant in u (and
/// so on), so det J is a polynomial of degree two in each of u, v, w. Its values at the 27
/// points {0, 1/2, 1}^3 give its 27 Bernstein coefficients (per axis: b0 = f(0), b2 = f(1),
/// b1 = 2 f(1/2) - (f(0) + f(1)) / 2), and det J lies in their convex hull. All coefficients
/// > 0: valid everywhere. A sampled value <= 0: invalid. Otherwise the hex is split into its 8
/// sub-hexes at those 27 points (a trilinear map restricted to a sub-box is the trilinear map
/// of the sub-box's corners) and each is checked again, a few levels deep.
#include <hexcut/Core/Types.hh>

#include <algorithm>
#include <array>
#include <cmath>

namespace hexcut {

struct HexValidity {
  bool valid = true;         ///< det J > 0 proven everywhere in the hex
  bool undecided = false;    ///< no sign change found, but not proven within the depth limit
  double min_sampled = 1.0;  ///< least det J / (|x_u| |x_v| |x_w|) over the sampled points
};

namespace detail {

/// x at (u,v,w) in [0,1]^3 of a VTK-ordered hex (0-3 bottom, i+4 above i).
inline Vec3 trilinear(const std::array<Vec3, 8>& _p, double _u, double _v, double _w) {
  const Vec3 b = (1 - _v) * ((1 - _u) * _p[0] + _u * _p[1]) + _v * ((1 - _u) * _p[3] + _u * _p[2]);
  const Vec3 t = (1 - _v) * ((1 - _u) * _p[4] + _u * _p[5]) + _v * ((1 - _u) * _p[7] + _u * _p[6]);
  return (1 - _w) * b + _w * t;
}

/// The three partial derivatives at (u,v,w).
inline void trilinear_jacobian(const std::array<Vec3, 8>& _p, double _u, double _v, double _w, Vec3& _xu, Vec3& _xv,
                               Vec3& _xw) {
  _xu = (1 - _w) * ((1 - _v) * (_p[1] - _p[0]) + _v * (_p[2] - _p[3])) + _w * ((1 - _v) * (_p[5] - _p[4]) + _v * (_p[6] - _p[7]));
  _xv = (1 - _w) * ((1 - _u) * (_p[3] - _p[0]) + _u * (_p[2] - _p[1])) + _w * ((1 - _u) * (_p[7] - _p[4]) + _u * (_p[6] - _p[5]));
  _xw = (1 - _v) * ((1 - _u) * (_p[4] - _p[0]) + _u * (_p[5] - _p[1])) + _v * ((1 - _u) * (_p[7] - _p[3]) + _u * (_p[6] - _p[2]));
}

inline void certify_hex(const std::array<Vec3, 8>& _p, int _depth, HexValidity& _r) {
  static constexpr double t[3] = {0.0, 0.5, 1.0};
  double f[3][3][3];
  std::array<Vec3, 27> x;  // the sample points, corners of the sub-hexes
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) {
        Vec3 a, b, c;
        trilinear_jacobian(_p, t[i], t[j], t[k], a, b, c);
        const double d = a.dot(b.cross(c));
        f[i][j][k] = d;
        const double n = a.norm() * b.norm() * c.norm();
        _r.min_sampled = std::min(_r.min_sampled, n > 0 ? d / n : -1.0);
        x[std::size_t(9 * k + 3 * j + i)] = trilinear(_p, t[i], t[j], t[k]);
      }
  bool sampled_bad = false;
  for (auto& a : f) for (auto& b : a) for (double d : b) sampled_bad = sampled_bad || !(d > 0);
  if (sampled_bad) { _r.valid = false; _r.undecided = false; return; }
  // to Bernstein form, one axis at a time
  auto to_bernstein = [](double& f0, double& fh, double& f1) { fh = 2 * fh - 0.5 * (f0 + f1); };
  for (int j = 0; j < 3; ++j) for (int k = 0; k < 3; ++k) to_bernstein(f[0][j][k], f[1][j][k], f[2][j][k]);
  for (int i = 0; i < 3; ++i) for (int k = 0; k < 3; ++k) to_bernstein(f[i][0][k], f[i][1][k], f[i][2][k]);
  for (int i = 0; i < 3; ++i) for (int j = 0; j < 3; ++j) to_bernstein(f[i][j][0], f[i][j][1], f[i][j][2]);
  double bmin = f[0][0][0];
  for (auto& a : f) for (auto& b : a) for (double d : b) bmin = std::min(bmin, d);
  if (bmin > 0) return;  // proven on this box
  if (_depth <= 0) { _r.undecided = true; return; }
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) {
        auto at = [&](int di, int dj, int dk) { return x[std::size_t(9 * (k + dk) + 3 * (j + dj) + (i + di))]; };
        const std::array<Vec3, 8> sub{at(0, 0, 0), at(1, 0, 0), at(1, 1, 0), at(0, 1, 0),
                                      at(0, 0, 1), at(1, 0, 1), at(1, 1, 1), at(0, 1, 1)};
        certify_hex(sub, _depth - 1, _r);
        if (!_r.valid) return;
      }
}

}  // namespace detail

/// Checks det J > 0 everywhere in the hex (see the file comment); `_depth` subdivision levels.
inline HexValidity hex_validity(const std::array<Vec3, 8>& _p, int _depth = 3) {
  HexValidity r;
  detail::certify_hex(_p, _depth, r);
  if (!r.valid) r.undecided = false;
  return r;
}

}  // namespace hexcut
