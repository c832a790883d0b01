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

/// det J and det J / (|x_u| |x_v| |x_w|) at the 27 points {0, 1/2, 1}^3, from the derivative
/// tables: x_u depends on (v, w) only, x_v on (u, w), x_w on (u, v), so 27 derivative vectors
/// serve all 27 points (a score evaluated inside the smoother's inner loop: kept lean).
inline double sample_27(const std::array<Vec3, 8>& _p, double (&_f)[3][3][3]) {
  const Vec3 u0 = _p[1] - _p[0], u1 = _p[2] - _p[3], u2 = _p[5] - _p[4], u3 = _p[6] - _p[7];
  const Vec3 v0 = _p[3] - _p[0], v1 = _p[2] - _p[1], v2 = _p[7] - _p[4], v3 = _p[6] - _p[5];
  const Vec3 w0 = _p[4] - _p[0], w1 = _p[5] - _p[1], w2 = _p[7] - _p[3], w3 = _p[6] - _p[2];
  // bilinear in (s, t) over the four edge vectors a (0,0), b (1,0), c (0,1), d (1,1)
  auto bil = [](const Vec3& _a, const Vec3& _b, const Vec3& _c, const Vec3& _d, int _s, int _t) {
    const double s = 0.5 * _s, t = 0.5 * _t;
    return Vec3((1 - t) * ((1 - s) * _a + s * _b) + t * ((1 - s) * _c + s * _d));
  };
  Vec3 xu[3][3], xv[3][3], xw[3][3];
  double nu[3][3], nv[3][3], nw[3][3];
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      xu[a][b] = bil(u0, u1, u2, u3, a, b);  // (v, w)
      xv[a][b] = bil(v0, v1, v2, v3, a, b);  // (u, w)
      xw[a][b] = bil(w0, w1, w2, w3, a, b);  // (u, v)
      nu[a][b] = xu[a][b].norm();
      nv[a][b] = xv[a][b].norm();
      nw[a][b] = xw[a][b].norm();
    }
  double least = 1.0;
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) {
        const double d = xu[j][k].dot(xv[i][k].cross(xw[i][j]));
        _f[i][j][k] = d;
        const double n = nu[j][k] * nv[i][k] * nw[i][j];
        least = std::min(least, n > 0 ? d / n : -1.0);
      }
  return least;
}

inline void certify_hex(const std::array<Vec3, 8>& _p, int _depth, HexValidity& _r) {
  double f[3][3][3];
  _r.min_sampled = std::min(_r.min_sampled, sample_27(_p, f));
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
  static constexpr double t[3] = {0.0, 0.5, 1.0};
  std::array<Vec3, 27> x;  // the sample points, corners of the sub-hexes
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) x[std::size_t(9 * k + 3 * j + i)] = trilinear(_p, t[i], t[j], t[k]);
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

/// The least det J / (|x_u| |x_v| |x_w|) at the 27 points {0, 1/2, 1}^3 (hex_validity's
/// min_sampled without the proof): the strict score of the smoother.
inline double hex_min_sampled(const std::array<Vec3, 8>& _p) {
  double f[3][3][3];
  return detail::sample_27(_p, f);
}

/// Checks det J > 0 everywhere in the hex (see the file comment); `_depth` subdivision levels.
inline HexValidity hex_validity(const std::array<Vec3, 8>& _p, int _depth = 3) {
  HexValidity r;
  detail::certify_hex(_p, _depth, r);
  if (!r.valid) r.undecided = false;
  return r;
}

}  // namespace hexcut
