#pragma once
/// \file EigenKernelT_impl.hh
/// Template bodies of EigenKernelT, and its double-precision geometry (filtered orientation
/// signs, point-triangle distance, segment-triangle, triangle-triangle and triangle-box tests).
#include <hexcut/Kernel/Eigen/EigenKernelT.hh>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace hexcut {

namespace detail {

/// A determinant and its certified sign: +1 / -1 when |value| exceeds the forward error bound,
/// 0 when it does not (zero or within rounding of zero).
struct EkSign {
  double v;
  int s;
};

/// Shewchuk's orient3d with his first-stage error bound (errboundA): the sign of the
/// determinant of (a - d, b - d, c - d), certain when not 0.
inline EkSign ek_orient3d(const Vec3& _a, const Vec3& _b, const Vec3& _c, const Vec3& _d) {
  const double adx = _a[0] - _d[0], bdx = _b[0] - _d[0], cdx = _c[0] - _d[0];
  const double ady = _a[1] - _d[1], bdy = _b[1] - _d[1], cdy = _c[1] - _d[1];
  const double adz = _a[2] - _d[2], bdz = _b[2] - _d[2], cdz = _c[2] - _d[2];
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  const double det = adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
  const double perm = (std::abs(bdxcdy) + std::abs(cdxbdy)) * std::abs(adz) +
                      (std::abs(cdxady) + std::abs(adxcdy)) * std::abs(bdz) +
                      (std::abs(adxbdy) + std::abs(bdxady)) * std::abs(cdz);
  const double err = 7.7715611723761027e-16 * perm;  // (7 + 56 eps) eps, eps = 2^-53
  return EkSign{det, det > err ? 1 : (det < -err ? -1 : 0)};
}

/// orient2d in the coordinate plane (i, j): sign of the area of (a, b, c), certain when not 0.
inline EkSign ek_orient2d(const Vec3& _a, const Vec3& _b, const Vec3& _c, int _i, int _j) {
  const double l = (_a[_i] - _c[_i]) * (_b[_j] - _c[_j]);
  const double r = (_a[_j] - _c[_j]) * (_b[_i] - _c[_i]);
  const double det = l - r;
  const double err = 3.3306690738754716e-16 * (std::abs(l) + std::abs(r));  // (3 + 16 eps) eps
  return EkSign{det, det > err ? 1 : (det < -err ? -1 : 0)};
}

/// The value with uncertain signs set to exactly zero.
inline double ek_certain(const EkSign& _s) { return _s.s == 0 ? 0.0 : _s.v; }

/// Index of the largest |component|.
inline int ek_dominant_axis(const Vec3& _n) {
  int k = 0;
  if (std::abs(_n[1]) > std::abs(_n[k])) k = 1;
  if (std::abs(_n[2]) > std::abs(_n[k])) k = 2;
  return k;
}

/// Are the three points collinear (within the error bounds, in all three coordinate planes)?
inline bool ek_collinear(const Vec3& _a, const Vec3& _b, const Vec3& _c) {
  return ek_orient2d(_a, _b, _c, 0, 1).s == 0 && ek_orient2d(_a, _b, _c, 1, 2).s == 0 &&
         ek_orient2d(_a, _b, _c, 2, 0).s == 0;
}

/// Closest point of the closed segment [a, b] to p.
inline Vec3 ek_closest_on_segment(const Vec3& _p, const Vec3& _a, const Vec3& _b) {
  const Vec3 d = _b - _a;
  const double l2 = d.squaredNorm();
  if (!(l2 > 0)) return _a;
  const double t = std::min(1.0, std::max(0.0, (_p - _a).dot(d) / l2));
  return t == 1.0 ? _b : Vec3(_a + t * d);
}

/// Closest point of the closed triangle to p (Ericson, Real-Time Collision Detection 5.1.5);
/// degenerate triangles fall back on their edges.
inline Vec3 ek_closest_on_triangle(const Vec3& _p, const Tri3& _t) {
  const Vec3 &a = _t[0], &b = _t[1], &c = _t[2];
  const Vec3 ab = b - a, ac = c - a, ap = _p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = _p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0 && d1 - d3 > 0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = _p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0 && d2 - d6 > 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0 && (d4 - d3) + (d5 - d6) > 0)
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double den = va + vb + vc;
  if (den > 0 && std::isfinite(den)) {
    const double v = vb / den, w = vc / den;
    return a + v * ab + w * ac;
  }
  // degenerate (or rounding made the regions inconsistent): the best of the three edges
  Vec3 best = ek_closest_on_segment(_p, a, b);
  for (const Vec3& q : {ek_closest_on_segment(_p, b, c), ek_closest_on_segment(_p, c, a)})
    if ((q - _p).squaredNorm() < (best - _p).squaredNorm()) best = q;
  return best;
}

/// Where the closed segment [a, b] meets the closed triangle: 0, 1 or 2 points (2: a piece of
/// the segment lying in the triangle's plane, by its end points), with their parameters on the
/// segment, increasing. `_tol_t`: two parameters closer than this are one point.
inline int ek_segment_triangle(const Vec3& _a, const Vec3& _b, const Tri3& _t, double _tol_t, double _par[2],
                               Vec3 _pt[2]) {
  const EkSign oa = ek_orient3d(_t[0], _t[1], _t[2], _a), ob = ek_orient3d(_t[0], _t[1], _t[2], _b);
  if (oa.s == ob.s && oa.s != 0) return 0;
  const Vec3 d = _b - _a;
  auto at = [&](double _s) { return _s == 0.0 ? _a : (_s == 1.0 ? _b : Vec3(_a + _s * d)); };
  if (oa.s == 0 && ob.s == 0) {
    // the segment lies in the plane: clip its parameter range by the three edges, in the
    // coordinate plane the triangle projects best on
    const Vec3 n = (_t[1] - _t[0]).cross(_t[2] - _t[0]);
    const int k = ek_dominant_axis(n), i = (k + 1) % 3, j = (k + 2) % 3;
    const int ori = ek_orient2d(_t[0], _t[1], _t[2], i, j).s;
    if (ori == 0) return 0;  // degenerate triangle
    double t0 = 0, t1 = 1;
    for (int e = 0; e < 3; ++e) {
      const Vec3 &u = _t[e], &w = _t[(e + 1) % 3];
      const double ga = ori * ek_certain(ek_orient2d(u, w, _a, i, j));
      const double gb = ori * ek_certain(ek_orient2d(u, w, _b, i, j));
      if (ga < 0 && gb < 0) return 0;
      if (ga >= 0 && gb >= 0) continue;
      const double tc = ga / (ga - gb);
      if (ga < 0) t0 = std::max(t0, tc);
      else t1 = std::min(t1, tc);
    }
    if (t0 > t1 + _tol_t) return 0;
    if (t1 - t0 <= _tol_t) {
      const double tm = t0 == 0.0 || t1 == 0.0 ? 0.0 : (t0 == 1.0 || t1 == 1.0 ? 1.0 : 0.5 * (t0 + t1));
      _par[0] = tm;
      _pt[0] = at(tm);
      return 1;
    }
    _par[0] = t0;
    _pt[0] = at(t0);
    _par[1] = t1;
    _pt[1] = at(t1);
    return 2;
  }
  // one crossing of the plane: is it in the triangle? (signs of the line against the edges)
  const int s0 = ek_orient3d(_a, _b, _t[0], _t[1]).s, s1 = ek_orient3d(_a, _b, _t[1], _t[2]).s,
            s2 = ek_orient3d(_a, _b, _t[2], _t[0]).s;
  const bool pos = s0 > 0 || s1 > 0 || s2 > 0, neg = s0 < 0 || s1 < 0 || s2 < 0;
  if ((pos && neg) || (!pos && !neg)) return 0;
  double s;
  if (oa.s == 0) s = 0.0;
  else if (ob.s == 0) s = 1.0;
  else s = std::min(1.0, std::max(0.0, oa.v / (oa.v - ob.v)));
  _par[0] = s;
  _pt[0] = at(s);
  return 1;
}

/// How two triangles meet.
enum class EkMeet { none, point, segment, coplanar };
struct EkTriTri {
  EkMeet kind = EkMeet::none;
  Vec3 p = Vec3::Zero(), q = Vec3::Zero();  ///< the point, or the segment
};

/// The points of triangle v on the plane of the other (whose orientations are _o): 1 or 2.
inline int ek_plane_section(const Tri3& _v, const EkSign _o[3], Vec3 _out[3]) {
  int n = 0;
  for (int i = 0; i < 3; ++i)
    if (_o[i].s == 0) _out[n++] = _v[i];
  for (int i = 0; i < 3 && n < 3; ++i) {
    const int j = (i + 1) % 3;
    if (_o[i].s * _o[j].s < 0) _out[n++] = _v[i] + (_o[i].v / (_o[i].v - _o[j].v)) * (_v[j] - _v[i]);
  }
  return n;
}

/// Two coplanar triangles: T clipped by the three edges of Q (Sutherland-Hodgman, certified
/// signs), then classified by its distinct points.
inline EkTriTri ek_coplanar_tri_tri(const Tri3& _q, const Tri3& _t, double _tol) {
  EkTriTri r;
  const Vec3 n = (_q[1] - _q[0]).cross(_q[2] - _q[0]);
  const int k = ek_dominant_axis(n), i = (k + 1) % 3, j = (k + 2) % 3;
  const int ori = ek_orient2d(_q[0], _q[1], _q[2], i, j).s;
  if (ori == 0) return r;
  std::vector<Vec3> poly(_t.begin(), _t.end()), next;
  for (int e = 0; e < 3 && !poly.empty(); ++e) {
    const Vec3 &u = _q[e], &w = _q[(e + 1) % 3];
    next.clear();
    const std::size_t m = poly.size();
    std::vector<double> g(m);
    for (std::size_t a = 0; a < m; ++a) g[a] = ori * ek_certain(ek_orient2d(u, w, poly[a], i, j));
    for (std::size_t a = 0; a < m; ++a) {
      const std::size_t b = (a + 1) % m;
      if (g[a] >= 0) next.push_back(poly[a]);
      if ((g[a] > 0 && g[b] < 0) || (g[a] < 0 && g[b] > 0))
        next.push_back(poly[a] + (g[a] / (g[a] - g[b])) * (poly[b] - poly[a]));
    }
    poly.swap(next);
  }
  std::vector<Vec3> pts;
  for (const Vec3& p : poly) {
    bool dup = false;
    for (const Vec3& q : pts) dup = dup || (p - q).norm() <= _tol;
    if (!dup) pts.push_back(p);
  }
  if (pts.empty()) return r;
  if (pts.size() == 1) {
    r.kind = EkMeet::point;
    r.p = r.q = pts[0];
    return r;
  }
  // the farthest pair, and the area
  std::size_t fa = 0, fb = 1;
  double far = -1;
  for (std::size_t a = 0; a < pts.size(); ++a)
    for (std::size_t b = a + 1; b < pts.size(); ++b)
      if ((pts[a] - pts[b]).squaredNorm() > far) {
        far = (pts[a] - pts[b]).squaredNorm();
        fa = a;
        fb = b;
      }
  Vec3 area = Vec3::Zero();
  for (std::size_t a = 1; a + 1 < pts.size(); ++a) area += (pts[a] - pts[0]).cross(pts[a + 1] - pts[0]);
  if (pts.size() >= 3 && 0.5 * area.norm() > _tol * std::sqrt(far)) {
    r.kind = EkMeet::coplanar;
    return r;
  }
  r.kind = EkMeet::segment;
  r.p = pts[fa];
  r.q = pts[fb];
  return r;
}

/// How query triangle Q and tool triangle T meet. `_tol`: points closer than this are one.
inline EkTriTri ek_tri_tri(const Tri3& _q, const Tri3& _t, double _tol) {
  EkTriTri r;
  EkSign ot[3], oq[3];
  for (int i = 0; i < 3; ++i) ot[i] = ek_orient3d(_q[0], _q[1], _q[2], _t[i]);
  if (ot[0].s == ot[1].s && ot[1].s == ot[2].s) {
    if (ot[0].s != 0) return r;
    return ek_coplanar_tri_tri(_q, _t, _tol);
  }
  for (int i = 0; i < 3; ++i) oq[i] = ek_orient3d(_t[0], _t[1], _t[2], _q[i]);
  if (oq[0].s == oq[1].s && oq[1].s == oq[2].s) {
    if (oq[0].s != 0) return r;
    return ek_coplanar_tri_tri(_q, _t, _tol);  // inconsistent rounding: nearly coplanar
  }
  Vec3 pt[3], pq[3];
  const int nt = ek_plane_section(_t, ot, pt), nq = ek_plane_section(_q, oq, pq);
  if (nt == 0 || nq == 0) return r;
  // both sections lie on the line of the two planes: intersect them there
  const Vec3* longer = nt == 2 && (nq < 2 || (pt[1] - pt[0]).squaredNorm() >= (pq[1] - pq[0]).squaredNorm()) ? pt : pq;
  const int nl = longer == pt ? nt : nq;
  if (nl < 2 || (longer[1] - longer[0]).squaredNorm() == 0) {
    // both are single points (or vanishing segments)
    if ((pt[0] - pq[0]).norm() <= _tol) {
      r.kind = EkMeet::point;
      r.p = r.q = pt[0];
    }
    return r;
  }
  const Vec3 base = longer[0], u = (longer[1] - longer[0]).normalized();
  auto s_of = [&](const Vec3& _x) { return (_x - base).dot(u); };
  // intervals, each with the points at its ends
  auto interval = [&](const Vec3* _p, int _n, double& _lo, double& _hi, Vec3& _plo, Vec3& _phi) {
    _lo = _hi = s_of(_p[0]);
    _plo = _phi = _p[0];
    for (int a = 1; a < _n; ++a) {
      const double s = s_of(_p[a]);
      if (s < _lo) { _lo = s; _plo = _p[a]; }
      if (s > _hi) { _hi = s; _phi = _p[a]; }
    }
  };
  double tl, th, ql, qh;
  Vec3 tpl, tph, qpl, qph;
  interval(pt, nt, tl, th, tpl, tph);
  interval(pq, nq, ql, qh, qpl, qph);
  const double lo = std::max(tl, ql), hi = std::min(th, qh);
  if (lo > hi + _tol) return r;
  const Vec3 plo = tl >= ql ? tpl : qpl, phi = th <= qh ? tph : qph;
  if (hi - lo <= _tol || (phi - plo).norm() <= _tol) {
    r.kind = EkMeet::point;
    r.p = r.q = plo;
    return r;
  }
  r.kind = EkMeet::segment;
  r.p = plo;
  r.q = phi;
  return r;
}

/// Does the closed triangle meet the closed box [lo, hi]? Separating axes (Akenine-Moeller),
/// with a slack of rounding size on the non-coordinate axes: touching counts.
inline bool ek_triangle_box(const Tri3& _t, const Vec3& _lo, const Vec3& _hi) {
  for (int k = 0; k < 3; ++k) {
    const double mn = std::min({_t[0][k], _t[1][k], _t[2][k]}), mx = std::max({_t[0][k], _t[1][k], _t[2][k]});
    if (mn > _hi[k] || mx < _lo[k]) return false;
  }
  const Vec3 c = 0.5 * (_lo + _hi), h = 0.5 * (_hi - _lo);
  const Vec3 v[3] = {_t[0] - c, _t[1] - c, _t[2] - c};
  const double scale = std::max({v[0].cwiseAbs().maxCoeff(), v[1].cwiseAbs().maxCoeff(), v[2].cwiseAbs().maxCoeff(),
                                 h.cwiseAbs().maxCoeff(), c.cwiseAbs().maxCoeff()});
  auto separated = [&](const Vec3& _ax) {
    const double p0 = _ax.dot(v[0]), p1 = _ax.dot(v[1]), p2 = _ax.dot(v[2]);
    const double rad = h.dot(_ax.cwiseAbs());
    const double slack = 1e-14 * _ax.cwiseAbs().sum() * scale;
    return std::min({p0, p1, p2}) > rad + slack || std::max({p0, p1, p2}) < -rad - slack;
  };
  const Vec3 e[3] = {v[1] - v[0], v[2] - v[1], v[0] - v[2]};
  if (separated(e[0].cross(e[1]))) return false;
  for (int a = 0; a < 3; ++a)
    for (int k = 0; k < 3; ++k) {
      Vec3 unit = Vec3::Zero();
      unit[k] = 1;
      const Vec3 ax = unit.cross(e[a]);
      if (ax.squaredNorm() > 0 && separated(ax)) return false;
    }
  return true;
}

template <class MeshT>
inline Tri3 ek_face_triangle(const MeshT& _m, typename MeshT::FaceHandle _f) {
  Tri3 t{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  int k = 0;
  for (auto v : _m.fv_range(_f)) t[std::size_t(k++ % 3)] = tool_vec3(_m.point(v));
  return t;
}

inline void ek_tri_box(const Tri3& _t, Vec3& _lo, Vec3& _hi) {
  _lo = _t[0].cwiseMin(_t[1]).cwiseMin(_t[2]);
  _hi = _t[0].cwiseMax(_t[1]).cwiseMax(_t[2]);
}

} // namespace detail

template <class ToolMeshT>
void EigenKernelT<ToolMeshT>::check_finite(const Vec3& _p) {
  if (!_p.allFinite()) throw Error("a non-finite point reached the geometry kernel (coordinates out of range?)");
}

template <class ToolMeshT>
EigenKernelT<ToolMeshT>::EigenKernelT(const ToolMeshT& _tool) : mesh_(std::make_unique<ToolMeshT>(_tool)) {
  if (mesh_->n_faces() == 0) throw ToolError("EigenKernelT: the tool has no faces");
  lo_ = Vec3::Constant(std::numeric_limits<double>::infinity());
  hi_ = -lo_;
  for (auto v : mesh_->vertices()) {
    const Vec3 p = detail::tool_vec3(mesh_->point(v));
    check_finite(p);
    lo_ = lo_.cwiseMin(p);
    hi_ = hi_.cwiseMax(p);
  }
  diag_ = (hi_ - lo_).norm();
  tol_ = 1e-12 * std::max(1e-300, diag_);
  pad_ = 1e-9 * std::max(1e-300, diag_) + 1e-14 * std::max(lo_.cwiseAbs().maxCoeff(), hi_.cwiseAbs().maxCoeff());
  tri_.assign(mesh_->n_faces(), Tri3{lo_, lo_, lo_});
  std::vector<int> ids;
  ids.reserve(mesh_->n_faces());
  for (auto f : mesh_->faces()) {
    tri_[std::size_t(f.idx())] = detail::ek_face_triangle(*mesh_, f);
    ids.push_back(f.idx());
  }
  bvh_.build(tri_, ids, pad_);
}

template <class ToolMeshT>
typename EigenKernelT<ToolMeshT>::Closest EigenKernelT<ToolMeshT>::closest_in(const TriangleBvh& _bvh, const Vec3& _p,
                                                                              int _hint_face) const {
  check_finite(_p);
  double best = std::numeric_limits<double>::infinity();
  Vec3 best_point = _p;
  int best_face = -1;
  if (_hint_face >= 0 && std::size_t(_hint_face) < tri_.size()) {
    best_point = detail::ek_closest_on_triangle(_p, tri_[std::size_t(_hint_face)]);
    best = (best_point - _p).squaredNorm();
    best_face = _hint_face;
  }
  const int i = _bvh.nearest(_p, best, best_point, [&](int _i, Vec3& _q) {
    _q = detail::ek_closest_on_triangle(_p, _bvh.triangle(_i));
    return (_q - _p).squaredNorm();
  });
  if (i >= 0) best_face = _bvh.face(i);
  return Closest{best_point, best_face, best};
}

template <class ToolMeshT>
typename EigenKernelT<ToolMeshT>::Closest EigenKernelT<ToolMeshT>::closest(const Vec3& _p) const {
  return closest_in(bvh_, _p, -1);
}

template <class ToolMeshT>
typename EigenKernelT<ToolMeshT>::Closest EigenKernelT<ToolMeshT>::closest(const Vec3& _p, const Closest& _hint) const {
  return closest_in(bvh_, _p, _hint.face);
}

template <class ToolMeshT>
void EigenKernelT<ToolMeshT>::set_patches(const std::vector<int>& _face_patch, int _n_patches) {
  if (_face_patch.size() != mesh_->n_faces())
    throw Error("EigenKernelT::set_patches: " + std::to_string(_face_patch.size()) + " labels for " +
                std::to_string(mesh_->n_faces()) + " faces");
  std::vector<std::vector<int>> ids(std::size_t(std::max(0, _n_patches)));
  for (auto f : mesh_->faces()) {
    const int p = _face_patch[std::size_t(f.idx())];
    if (p < 0 || p >= _n_patches)
      throw Error("EigenKernelT::set_patches: face " + std::to_string(f.idx()) + " has patch " + std::to_string(p) +
                  ", not in [0, " + std::to_string(_n_patches) + ")");
    ids[std::size_t(p)].push_back(f.idx());
  }
  std::vector<TriangleBvh> trees(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) trees[i].build(tri_, ids[i], pad_);
  patch_bvh_.swap(trees);
  face_patch_ = _face_patch;
}

template <class ToolMeshT>
typename EigenKernelT<ToolMeshT>::Closest EigenKernelT<ToolMeshT>::closest_on_patch(const Vec3& _p, int _patch) const {
  return closest_on_patch(_p, _patch, Closest{_p, -1, 0.0});
}

template <class ToolMeshT>
typename EigenKernelT<ToolMeshT>::Closest EigenKernelT<ToolMeshT>::closest_on_patch(const Vec3& _p, int _patch,
                                                                                    const Closest& _hint) const {
  if (_patch < 0 || _patch >= n_patches())
    throw Error("EigenKernelT::closest_on_patch: patch " + std::to_string(_patch) + " of " +
                std::to_string(n_patches()) + " (call set_patches first)");
  check_finite(_p);
  const TriangleBvh& t = patch_bvh_[std::size_t(_patch)];
  if (t.empty()) return Closest{_p, -1, std::numeric_limits<double>::infinity()};
  const int hint = _hint.face >= 0 && std::size_t(_hint.face) < face_patch_.size() &&
                           face_patch_[std::size_t(_hint.face)] == _patch
                       ? _hint.face
                       : -1;
  return closest_in(t, _p, hint);
}

template <class ToolMeshT>
bool EigenKernelT<ToolMeshT>::within(const Vec3& _p, double _r) const {
  check_finite(_p);
  if (!(_r >= 0)) return false;
  const double r2 = _r * _r;
  return bvh_.any([&](const Vec3& _lo, const Vec3& _hi) { return detail::bvh_box_sq_dist(_lo, _hi, _p) <= r2; },
                  [&](int _i) {
                    const Vec3 q = detail::ek_closest_on_triangle(_p, bvh_.triangle(_i));
                    return (q - _p).squaredNorm() <= r2;
                  });
}

template <class ToolMeshT>
int EigenKernelT<ToolMeshT>::ray_parity(const Vec3& _p, const Vec3& _dir, bool& _degenerate) const {
  // the ray ends well outside the box of the tool: its far end is on no face
  const double margin = 0.01 * diag_ + 1e-3;
  double len = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (_dir[k] > 0) len = std::min(len, (hi_[k] + margin - _p[k]) / _dir[k]);
    else if (_dir[k] < 0) len = std::min(len, (lo_[k] - margin - _p[k]) / _dir[k]);
  }
  const Vec3 q = _p + std::max(len, margin) * _dir;
  const Vec3 d = q - _p;
  int count = 0;
  _degenerate = bvh_.any(
      [&](const Vec3& _lo, const Vec3& _hi) { return detail::bvh_segment_meets_box(_p, d, _lo, _hi); },
      [&](int _i) {
        const Tri3& t = bvh_.triangle(_i);
        const int op = detail::ek_orient3d(t[0], t[1], t[2], _p).s, oq = detail::ek_orient3d(t[0], t[1], t[2], q).s;
        if (op == 0 && oq == 0) return true;  // the ray in the plane of a face
        if (op == oq || op == 0 || oq == 0) return false;  // p is off the surface, q outside the box
        const int s0 = detail::ek_orient3d(_p, q, t[0], t[1]).s, s1 = detail::ek_orient3d(_p, q, t[1], t[2]).s,
                  s2 = detail::ek_orient3d(_p, q, t[2], t[0]).s;
        const bool pos = s0 > 0 || s1 > 0 || s2 > 0, neg = s0 < 0 || s1 < 0 || s2 < 0;
        if (pos && neg) return false;
        if (s0 == 0 || s1 == 0 || s2 == 0) return true;  // through an edge or a vertex
        ++count;
        return false;
      });
  return count & 1;
}

template <class ToolMeshT>
int EigenKernelT<ToolMeshT>::side(const Vec3& _p) const {
  check_finite(_p);
  for (int k = 0; k < 3; ++k)
    if (_p[k] < lo_[k] - 2 * tol_ || _p[k] > hi_[k] + 2 * tol_) return +1;
  if (within(_p, tol_)) return 0;
  // fixed directions, away from the axes, the diagonals and each other
  static const double dirs[][3] = {{0.8262, 0.4173, 0.3783},  {-0.3127, 0.8591, 0.4051}, {0.2713, -0.3352, 0.9022},
                                   {-0.6644, -0.5281, -0.5288}, {0.5417, -0.7913, -0.2837}, {-0.8818, 0.1291, -0.4535},
                                   {0.1736, 0.6428, -0.7463},  {-0.4472, -0.2236, 0.8660}, {0.7071, 0.1045, -0.6993},
                                   {-0.0917, -0.9532, 0.2879}, {0.3947, 0.3150, -0.8632}, {-0.7236, 0.6180, 0.3071}};
  int odd = 0, even = 0;
  for (const auto& d : dirs) {
    bool deg = false;
    const int par = ray_parity(_p, Vec3(d[0], d[1], d[2]).normalized(), deg);
    if (!deg) return par ? -1 : +1;
    (par ? odd : even) += 1;
  }
  return odd > even ? -1 : +1;  // every ray grazed something: vote
}

template <class ToolMeshT>
std::vector<typename EigenKernelT<ToolMeshT>::SegmentHit> EigenKernelT<ToolMeshT>::segment_hits(const Vec3& _a,
                                                                                                  const Vec3& _b) const {
  check_finite(_a);
  check_finite(_b);
  std::vector<SegmentHit> hits;
  if (_a == _b) return hits;
  const Vec3 d = _b - _a;
  const double len = d.norm();
  const double tol_t = tol_ / len;
  bvh_.each([&](const Vec3& _lo, const Vec3& _hi) { return detail::bvh_segment_meets_box(_a, d, _lo, _hi); },
            [&](int _i) {
              double t[2];
              Vec3 q[2];
              const int n = detail::ek_segment_triangle(_a, _b, bvh_.triangle(_i), tol_t, t, q);
              for (int k = 0; k < n; ++k) hits.push_back(SegmentHit{t[k], q[k], bvh_.face(_i)});
            });
  return detail::sorted_merged_hits(std::move(hits), len, tol_);
}

template <class ToolMeshT>
bool EigenKernelT<ToolMeshT>::do_intersect_segment(const Vec3& _a, const Vec3& _b) const {
  check_finite(_a);
  check_finite(_b);
  if (_a == _b) return side(_a) == 0;
  const Vec3 d = _b - _a;
  const double tol_t = tol_ / d.norm();
  return bvh_.any([&](const Vec3& _lo, const Vec3& _hi) { return detail::bvh_segment_meets_box(_a, d, _lo, _hi); },
                  [&](int _i) {
                    double t[2];
                    Vec3 q[2];
                    return detail::ek_segment_triangle(_a, _b, bvh_.triangle(_i), tol_t, t, q) > 0;
                  });
}

template <class ToolMeshT>
std::vector<typename EigenKernelT<ToolMeshT>::TriangleHit>
EigenKernelT<ToolMeshT>::triangle_hits(const Vec3& _a, const Vec3& _b, const Vec3& _c, std::size_t* _n_coplanar) const {
  std::vector<TriangleHit> out;
  if (_n_coplanar) *_n_coplanar = 0;
  check_finite(_a);
  check_finite(_b);
  check_finite(_c);
  if (detail::ek_collinear(_a, _b, _c)) return out;
  const Tri3 q{_a, _b, _c};
  Vec3 lo, hi;
  detail::ek_tri_box(q, lo, hi);
  std::vector<int> cand;
  bvh_.each([&](const Vec3& _lo, const Vec3& _hi) { return detail::bvh_boxes_meet(_lo, _hi, lo, hi); },
            [&](int _i) {
              Vec3 tl, th;
              detail::ek_tri_box(bvh_.triangle(_i), tl, th);
              if (detail::bvh_boxes_meet(tl, th, lo, hi)) cand.push_back(_i);
            });
  std::sort(cand.begin(), cand.end(), [&](int _x, int _y) { return bvh_.face(_x) < bvh_.face(_y); });
  for (int i : cand) {
    const auto r = detail::ek_tri_tri(q, bvh_.triangle(i), tol_);
    if (r.kind == detail::EkMeet::segment) out.push_back(TriangleHit{r.p, r.q, bvh_.face(i)});
    else if (r.kind == detail::EkMeet::coplanar && _n_coplanar) ++*_n_coplanar;
  }
  return out;
}

template <class ToolMeshT>
std::vector<std::pair<Vec3, Vec3>> EigenKernelT<ToolMeshT>::triangle_intersection(const Vec3& _a, const Vec3& _b,
                                                                                  const Vec3& _c,
                                                                                  std::size_t* _n_coplanar) const {
  return detail::hit_segments(triangle_hits(_a, _b, _c, _n_coplanar));
}

template <class ToolMeshT>
bool EigenKernelT<ToolMeshT>::do_intersect_triangle(const Vec3& _a, const Vec3& _b, const Vec3& _c) const {
  check_finite(_a);
  check_finite(_b);
  check_finite(_c);
  if (detail::ek_collinear(_a, _b, _c)) {
    // the longest edge (a segment) or the point
    const Vec3* e[3][2] = {{&_a, &_b}, {&_b, &_c}, {&_c, &_a}};
    int best = 0;
    for (int i = 1; i < 3; ++i)
      if ((*e[i][0] - *e[i][1]).squaredNorm() > (*e[best][0] - *e[best][1]).squaredNorm()) best = i;
    return do_intersect_segment(*e[best][0], *e[best][1]);
  }
  const Tri3 q{_a, _b, _c};
  Vec3 lo, hi;
  detail::ek_tri_box(q, lo, hi);
  return bvh_.any([&](const Vec3& _lo, const Vec3& _hi) { return detail::bvh_boxes_meet(_lo, _hi, lo, hi); },
                  [&](int _i) { return detail::ek_tri_tri(q, bvh_.triangle(_i), tol_).kind != detail::EkMeet::none; });
}

template <class ToolMeshT>
bool EigenKernelT<ToolMeshT>::do_intersect_box(const Vec3& _lo, const Vec3& _hi) const {
  check_finite(_lo);
  check_finite(_hi);
  return bvh_.any([&](const Vec3& _nlo, const Vec3& _nhi) { return detail::bvh_boxes_meet(_nlo, _nhi, _lo, _hi); },
                  [&](int _i) { return detail::ek_triangle_box(bvh_.triangle(_i), _lo, _hi); });
}

template <class ToolMeshT>
std::optional<std::string> EigenKernelT<ToolMeshT>::self_intersection(const ToolMeshT& _tool) {
  const std::size_t nf = _tool.n_faces();
  if (nf == 0) return std::nullopt;
  std::vector<Tri3> tri(nf, Tri3{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()});
  std::vector<std::array<int, 3>> fv(nf, std::array<int, 3>{-1, -2, -3});
  std::vector<int> ids;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (auto f : _tool.faces()) {
    tri[std::size_t(f.idx())] = detail::ek_face_triangle(_tool, f);
    int k = 0;
    for (auto v : _tool.fv_range(f)) fv[std::size_t(f.idx())][std::size_t(k++ % 3)] = v.idx();
    for (const Vec3& p : tri[std::size_t(f.idx())]) {
      check_finite(p);
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    ids.push_back(f.idx());
  }
  const double diag = std::max(1e-300, (hi - lo).norm());
  const double tol = 1e-12 * diag;
  const TriangleBvh bvh(tri, ids, 1e-9 * diag);
  std::vector<std::pair<int, int>> pairs;
  Vec3 first_at = Vec3::Zero();
  std::pair<int, int> first{-1, -1};
  for (int f : ids) {
    const Tri3& tf = tri[std::size_t(f)];
    Vec3 flo, fhi;
    detail::ek_tri_box(tf, flo, fhi);
    bvh.each([&](const Vec3& _lo, const Vec3& _hi) { return detail::bvh_boxes_meet(_lo, _hi, flo, fhi); },
             [&](int _i) {
               const int g = bvh.face(_i);
               if (g <= f) return;
               const Tri3& tg = tri[std::size_t(g)];
               const auto& a = fv[std::size_t(f)];
               const auto& b = fv[std::size_t(g)];
               int shared = 0, fa[3] = {-1, -1, -1}, gb[3] = {-1, -1, -1};
               for (int x = 0; x < 3; ++x)
                 for (int y = 0; y < 3; ++y)
                   if (a[std::size_t(x)] == b[std::size_t(y)]) {
                     fa[shared] = x;
                     gb[shared] = y;
                     ++shared;
                   }
               bool hit = false;
               Vec3 at = (tf[0] + tf[1] + tf[2]) / 3.0;
               if (shared == 0) {
                 const auto r = detail::ek_tri_tri(tf, tg, tol);
                 hit = r.kind != detail::EkMeet::none;
                 if (hit && r.kind != detail::EkMeet::coplanar) at = 0.5 * (r.p + r.q);
               } else if (shared == 1) {
                 // they meet elsewhere than at the common vertex: an opposite edge meets the other face
                 double t[2];
                 Vec3 q[2];
                 const int x = fa[0], y = gb[0];
                 const double tt = 0;
                 if (detail::ek_segment_triangle(tg[std::size_t((y + 1) % 3)], tg[std::size_t((y + 2) % 3)], tf, tt, t, q) >
                     0) {
                   hit = true;
                   at = q[0];
                 } else if (detail::ek_segment_triangle(tf[std::size_t((x + 1) % 3)], tf[std::size_t((x + 2) % 3)], tg, tt,
                                                        t, q) > 0) {
                   hit = true;
                   at = q[0];
                 }
               } else if (shared == 2) {
                 // folded onto each other: the opposite vertices coplanar and on the same side
                 const Vec3& p = tf[std::size_t(fa[0])];
                 const Vec3& q = tf[std::size_t(fa[1])];
                 const Vec3& r = tf[std::size_t(3 - fa[0] - fa[1])];
                 const Vec3& s = tg[std::size_t(3 - gb[0] - gb[1])];
                 if (detail::ek_orient3d(p, q, r, s).s == 0 && (q - p).cross(r - p).dot((q - p).cross(s - p)) > 0) hit = true;
               } else {
                 hit = true;  // the same three vertices twice
               }
               if (!hit) return;
               pairs.emplace_back(f, g);
               if (first.first < 0 || std::make_pair(f, g) < first) {
                 first = {f, g};
                 first_at = at;
               }
             });
  }
  if (pairs.empty()) return std::nullopt;
  std::ostringstream s;
  s << "self-intersecting: " << pairs.size() << " pair(s) of faces intersect, e.g. faces " << first.first << " and "
    << first.second << " at " << detail::tool_fmt_point(first_at);
  return s.str();
}

} // namespace hexcut
