#pragma once
/// \file JacobianGradient.hh
/// The nine scaled Jacobians of a hex (ScaledJacobian.hh: eight corner frames and the centre
/// one) with their exact gradients with respect to one node, for optimisers that move one node
/// at a time.
///
/// A frame is three edge vectors a, b, c; its value q = det[a b c] / (|a| |b| |c|) and
///   dq/da = (b x c) / (|a| |b| |c|) - q a / |a|^2   (and cyclically for b and c).
/// A node enters a frame's vectors with coefficients -1, 0 or +1 (a corner frame: the corner
/// node with -1 in all three, an edge's far node with +1 in its own; the centre frame: each
/// node with +-1 in each of the three averaged directions), so the node's gradient is the sum
/// of the coefficients times those.
#include <hexcut/Quality/ScaledJacobian.hh>

#include <array>
#include <cmath>

namespace hexcut {

/// Per frame of one hex: the value and its gradient with respect to one node.
struct FrameGradients {
  std::array<double, 9> q;
  std::array<Vec3, 9> g;
  bool degenerate = false;  ///< a frame has a (numerically) zero-length vector: no gradient
};

namespace detail {

/// Coefficient of node `_n` in vector `_axis` (0 a, 1 b, 2 c) of frame `_f` (0-7 corners, 8 centre).
inline double frame_coefficient(int _f, int _axis, int _n) {
  if (_f < 8) {
    const int* k = sj_corner[_f];
    if (_n == k[0]) return -1.0;
    return _n == k[1 + _axis] ? 1.0 : 0.0;
  }
  // centre: a = (1-0)+(2-3)+(5-4)+(6-7), b = (2-0)+(3-1)+(6-4)+(7-5), c = (4-0)+(5-1)+(6-2)+(7-3)
  static constexpr double coef[3][8] = {{-1, 1, 1, -1, -1, 1, 1, -1}, {-1, -1, 1, 1, -1, -1, 1, 1}, {-1, -1, -1, -1, 1, 1, 1, 1}};
  return coef[_axis][_n];
}

/// q and dq/d(a, b, c) of one frame; false when a vector is too short to scale by.
inline bool frame_value_gradient(const Vec3& _a, const Vec3& _b, const Vec3& _c, double& _q, Vec3& _ga, Vec3& _gb, Vec3& _gc) {
  const double la = _a.squaredNorm(), lb = _b.squaredNorm(), lc = _c.squaredNorm();
  if (la <= sj_len_sq_min || lb <= sj_len_sq_min || lc <= sj_len_sq_min) return false;
  const Vec3 bc = _b.cross(_c), ca = _c.cross(_a), ab = _a.cross(_b);
  const double inv = 1.0 / std::sqrt(la * lb * lc);
  _q = _a.dot(bc) * inv;
  _ga = bc * inv - (_q / la) * _a;
  _gb = ca * inv - (_q / lb) * _b;
  _gc = ab * inv - (_q / lc) * _c;
  return true;
}

}  // namespace detail

/// The nine frame values of hex `_p` and their gradients with respect to its node `_node`
/// (0-7, VTK order). Values agree with ScaledJacobian::corner_values up to rounding.
inline FrameGradients frame_gradients(const std::array<Vec3, 8>& _p, int _node) {
  FrameGradients r;
  for (int f = 0; f < 9; ++f) {
    Vec3 v[3];
    if (f < 8) {
      const int* k = detail::sj_corner[f];
      for (int a = 0; a < 3; ++a) v[a] = _p[k[1 + a]] - _p[k[0]];
    } else {
      for (int a = 0; a < 3; ++a) {
        v[a] = Vec3::Zero();
        for (int n = 0; n < 8; ++n) v[a] += detail::frame_coefficient(8, a, n) * _p[n];
      }
    }
    Vec3 g[3];
    if (!detail::frame_value_gradient(v[0], v[1], v[2], r.q[f], g[0], g[1], g[2])) {
      r.degenerate = true;
      r.q[f] = -1.0;
      r.g[f] = Vec3::Zero();
      continue;
    }
    r.g[f] = Vec3::Zero();
    for (int a = 0; a < 3; ++a) r.g[f] += detail::frame_coefficient(f, a, _node) * g[a];
  }
  return r;
}

}  // namespace hexcut
