#pragma once
/// \file Bvh.hh
/// An axis-aligned bounding-volume hierarchy over triangles, for EigenKernelT (the kernel with
/// no CGAL). Built once (median split of the centroids on the longest axis, up to four
/// triangles a leaf), then read only: every query is const and keeps its traversal stack on the
/// caller's stack, so one tree serves several threads at once.
///
/// The tree keeps its own copy of the triangles, in leaf order (queries touch contiguous
/// memory), each with the index of its face in the tool. The node boxes are grown by a small
/// pad given at build time, so box tests made in floating point never prune a triangle that a
/// query touches exactly (a box pruned wrongly would lose a touching hit; an extra leaf visited
/// only costs time).
#include <hexcut/Core/Types.hh>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <utility>
#include <vector>

namespace hexcut {

/// Three corners.
using Tri3 = std::array<Vec3, 3>;

namespace detail {

/// Squared distance from p to the closed box [lo, hi] (0 inside).
inline double bvh_box_sq_dist(const Vec3& _lo, const Vec3& _hi, const Vec3& _p) {
  double d2 = 0;
  for (int k = 0; k < 3; ++k) {
    const double e = _p[k] < _lo[k] ? _lo[k] - _p[k] : (_p[k] > _hi[k] ? _p[k] - _hi[k] : 0.0);
    d2 += e * e;
  }
  return d2;
}

/// Do the closed boxes meet?
inline bool bvh_boxes_meet(const Vec3& _lo0, const Vec3& _hi0, const Vec3& _lo1, const Vec3& _hi1) {
  return _lo0[0] <= _hi1[0] && _lo1[0] <= _hi0[0] && _lo0[1] <= _hi1[1] && _lo1[1] <= _hi0[1] &&
         _lo0[2] <= _hi1[2] && _lo1[2] <= _hi0[2];
}

/// Does the segment a + t d, t in [0, 1], meet the closed box (slab test)?
inline bool bvh_segment_meets_box(const Vec3& _a, const Vec3& _d, const Vec3& _lo, const Vec3& _hi) {
  double t0 = 0, t1 = 1;
  for (int k = 0; k < 3; ++k) {
    if (_d[k] == 0) {
      if (_a[k] < _lo[k] || _a[k] > _hi[k]) return false;
      continue;
    }
    const double inv = 1.0 / _d[k];
    double u = (_lo[k] - _a[k]) * inv, v = (_hi[k] - _a[k]) * inv;
    if (u > v) std::swap(u, v);
    t0 = std::max(t0, u);
    t1 = std::min(t1, v);
    if (t0 > t1) return false;
  }
  return true;
}

} // namespace detail

/// The hierarchy. Empty trees (no triangles) answer every query with nothing.
class TriangleBvh {
public:
  /// Inner node: count == 0, children at this index + 1 and at `right`. Leaf: triangles
  /// [first, first + count) of the leaf-ordered arrays.
  struct Node {
    Vec3 lo, hi;
    int first = 0, count = 0, right = 0;
  };
  static constexpr int max_leaf = 4;
  static constexpr int max_depth = 120;  // the traversal stack; median splits stay far below

  TriangleBvh() = default;

  /// The triangles `_tris[i]` for i in `_ids`, each remembered with its index i (the face).
  /// `_pad` grows every box (absolute, in model units).
  TriangleBvh(const std::vector<Tri3>& _tris, const std::vector<int>& _ids, double _pad) { build(_tris, _ids, _pad); }

  void build(const std::vector<Tri3>& _tris, const std::vector<int>& _ids, double _pad) {
    nodes_.clear();
    tri_.clear();
    face_.clear();
    if (_ids.empty()) return;
    std::vector<int> order(_ids);
    std::vector<Vec3> cen(_tris.size());
    for (int f : order) cen[f] = (_tris[f][0] + _tris[f][1] + _tris[f][2]) / 3.0;
    nodes_.reserve(2 * order.size() / max_leaf + 2);
    build_node(_tris, cen, order, 0, int(order.size()), _pad, 0);
    tri_.reserve(order.size());
    face_.reserve(order.size());
    for (int f : order) {
      tri_.push_back(_tris[f]);
      face_.push_back(f);
    }
  }

  bool empty() const { return tri_.empty(); }
  std::size_t size() const { return tri_.size(); }
  const std::vector<Node>& nodes() const { return nodes_; }
  /// Leaf-ordered triangle i and its face index.
  const Tri3& triangle(int _i) const { return tri_[std::size_t(_i)]; }
  int face(int _i) const { return face_[std::size_t(_i)]; }

  /// Depth-first over the nodes whose box passes `_box(lo, hi)`; `_leaf(i)` for every
  /// triangle of a passing leaf. Stops and returns true as soon as `_leaf` returns true.
  template <class BoxTest, class Leaf>
  bool any(BoxTest&& _box, Leaf&& _leaf) const {
    if (nodes_.empty()) return false;
    int stack[max_depth];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& n = nodes_[std::size_t(stack[--top])];
      if (!_box(n.lo, n.hi)) continue;
      if (n.count > 0) {
        for (int i = n.first; i < n.first + n.count; ++i)
          if (_leaf(i)) return true;
        continue;
      }
      const int self = int(&n - nodes_.data());
      stack[top++] = n.right;
      stack[top++] = self + 1;
    }
    return false;
  }

  /// Every triangle of every passing leaf (`_leaf(i)` returns nothing).
  template <class BoxTest, class Leaf>
  void each(BoxTest&& _box, Leaf&& _leaf) const {
    any(_box, [&](int _i) {
      _leaf(_i);
      return false;
    });
  }

  /// Nearest triangle to p: `_sq_dist(i, point)` gives the squared distance to triangle i and
  /// its closest point. `_best` (squared distance) bounds the search on entry (infinity, or the
  /// distance of a known surface point) and holds the answer's on exit; returns the leaf index
  /// of the best triangle, or -1 if none is nearer than the bound. Nearer child first, boxes
  /// farther than the best so far are skipped.
  template <class SqDist>
  int nearest(const Vec3& _p, double& _best, Vec3& _best_point, SqDist&& _sq_dist) const {
    if (nodes_.empty()) return -1;
    int best_i = -1;
    struct Item { int node; double d2; };
    Item stack[max_depth];
    int top = 0;
    stack[top++] = Item{0, detail::bvh_box_sq_dist(nodes_[0].lo, nodes_[0].hi, _p)};
    while (top > 0) {
      const Item it = stack[--top];
      if (it.d2 > _best) continue;
      const Node& n = nodes_[std::size_t(it.node)];
      if (n.count > 0) {
        for (int i = n.first; i < n.first + n.count; ++i) {
          Vec3 q;
          const double d2 = _sq_dist(i, q);
          if (d2 < _best || (best_i < 0 && d2 <= _best)) {
            _best = d2;
            _best_point = q;
            best_i = i;
          }
        }
        continue;
      }
      const int l = it.node + 1, r = n.right;
      const double dl = detail::bvh_box_sq_dist(nodes_[std::size_t(l)].lo, nodes_[std::size_t(l)].hi, _p);
      const double dr = detail::bvh_box_sq_dist(nodes_[std::size_t(r)].lo, nodes_[std::size_t(r)].hi, _p);
      // push the farther first: the nearer is popped next
      if (dl <= dr) {
        if (dr <= _best) stack[top++] = Item{r, dr};
        if (dl <= _best) stack[top++] = Item{l, dl};
      } else {
        if (dl <= _best) stack[top++] = Item{l, dl};
        if (dr <= _best) stack[top++] = Item{r, dr};
      }
    }
    return best_i;
  }

private:
  int build_node(const std::vector<Tri3>& _tris, const std::vector<Vec3>& _cen, std::vector<int>& _order, int _b,
                 int _e, double _pad, int _depth) {
    const int id = int(nodes_.size());
    nodes_.emplace_back();
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    Vec3 clo = lo, chi = hi;
    for (int i = _b; i < _e; ++i) {
      const int f = _order[std::size_t(i)];
      for (const Vec3& p : _tris[std::size_t(f)]) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
      clo = clo.cwiseMin(_cen[std::size_t(f)]);
      chi = chi.cwiseMax(_cen[std::size_t(f)]);
    }
    nodes_[std::size_t(id)].lo = lo - Vec3::Constant(_pad);
    nodes_[std::size_t(id)].hi = hi + Vec3::Constant(_pad);
    // depth cap: the stacks hold max_depth entries; a median split never gets near it
    if (_e - _b <= max_leaf || _depth >= max_depth / 2 - 2) {
      nodes_[std::size_t(id)].first = _b;
      nodes_[std::size_t(id)].count = _e - _b;
      return id;
    }
    int axis = 0;
    const Vec3 ext = chi - clo;
    if (ext[1] > ext[axis]) axis = 1;
    if (ext[2] > ext[axis]) axis = 2;
    const int m = _b + (_e - _b) / 2;
    std::nth_element(_order.begin() + _b, _order.begin() + m, _order.begin() + _e, [&](int _x, int _y) {
      const double cx = _cen[std::size_t(_x)][axis], cy = _cen[std::size_t(_y)][axis];
      return cx != cy ? cx < cy : _x < _y;
    });
    build_node(_tris, _cen, _order, _b, m, _pad, _depth + 1);
    const int r = build_node(_tris, _cen, _order, m, _e, _pad, _depth + 1);
    nodes_[std::size_t(id)].right = r;
    nodes_[std::size_t(id)].count = 0;
    return id;
  }

  std::vector<Node> nodes_;
  std::vector<Tri3> tri_;
  std::vector<int> face_;
};

} // namespace hexcut
