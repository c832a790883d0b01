#pragma once
/// \file CgalKernelT_impl.hh
/// Template bodies of CgalKernelT.
#include <hexcut/Kernel/Cgal/CgalKernelT.hh>

#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace hexcut {

namespace detail {

/// One point of a CGAL intersection result (a point, segment, triangle or polygon).
template <class K>
struct CgalAnyPoint : boost::static_visitor<typename K::Point_3> {
  typename K::Point_3 operator()(const typename K::Point_3& _p) const { return _p; }
  typename K::Point_3 operator()(const typename K::Segment_3& _s) const { return CGAL::midpoint(_s.source(), _s.target()); }
  typename K::Point_3 operator()(const typename K::Triangle_3& _t) const { return CGAL::centroid(_t); }
  typename K::Point_3 operator()(const std::vector<typename K::Point_3>& _v) const { return _v.front(); }
};

template <class MeshT>
inline typename CGAL::Exact_predicates_inexact_constructions_kernel::Triangle_3
cgal_face_triangle(const MeshT& _m, typename MeshT::FaceHandle _f) {
  using P = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;
  P p[3];
  int k = 0;
  for (auto v : _m.fv_range(_f)) {
    const auto& q = _m.point(v);
    p[k++ % 3] = P(q[0], q[1], q[2]);
  }
  return {p[0], p[1], p[2]};
}

} // namespace detail

template <class ToolMeshT>
CgalKernelT<ToolMeshT>::CgalKernelT(const ToolMeshT& _tool) : mesh_(std::make_unique<ToolMeshT>(_tool)) {
  if (mesh_->n_faces() == 0) throw ToolError("CgalKernelT: the tool has no faces");
  lo_ = Vec3::Constant(std::numeric_limits<double>::infinity());
  hi_ = -lo_;
  for (auto v : mesh_->vertices()) {
    const Vec3 p = detail::tool_vec3(mesh_->point(v));
    lo_ = lo_.cwiseMin(p);
    hi_ = hi_.cwiseMax(p);
  }
  tol_ = 1e-12 * std::max(1e-300, (hi_ - lo_).norm());
  tree_ = std::make_unique<Tree>(faces(*mesh_).first, faces(*mesh_).second, *mesh_);
  tree_->build();
  // Built now, not lazily on the first query: const queries stay thread-safe.
  tree_->accelerate_distance_queries();
  side_of_ = std::make_unique<SideOf>(*tree_);
}

template <class ToolMeshT>
int CgalKernelT<ToolMeshT>::side(const Vec3& _p) const {
  switch ((*side_of_)(to_cgal(_p))) {
    case CGAL::ON_BOUNDED_SIDE: return -1;
    case CGAL::ON_BOUNDARY: return 0;
    default: return +1;
  }
}

template <class ToolMeshT>
typename CgalKernelT<ToolMeshT>::Closest CgalKernelT<ToolMeshT>::closest_in(const Tree& _tree, const Vec3& _p,
                                                                            const Closest* _hint) const {
  const auto r = _hint && _hint->face >= 0
                     ? _tree.closest_point_and_primitive(
                           to_cgal(_p), typename Tree::Point_and_primitive_id(
                                            to_cgal(_hint->point), typename Primitive::Id(_hint->face)))
                     : _tree.closest_point_and_primitive(to_cgal(_p));
  const Vec3 q = to_vec3(r.first);
  return Closest{q, int(r.second.idx()), (q - _p).squaredNorm()};
}

template <class ToolMeshT>
typename CgalKernelT<ToolMeshT>::Closest CgalKernelT<ToolMeshT>::closest(const Vec3& _p) const {
  return closest_in(*tree_, _p);
}

template <class ToolMeshT>
typename CgalKernelT<ToolMeshT>::Closest CgalKernelT<ToolMeshT>::closest(const Vec3& _p, const Closest& _hint) const {
  return closest_in(*tree_, _p, &_hint);
}

template <class ToolMeshT>
void CgalKernelT<ToolMeshT>::set_patches(const std::vector<int>& _face_patch, int _n_patches) {
  if (_face_patch.size() != mesh_->n_faces())
    throw Error("CgalKernelT::set_patches: " + std::to_string(_face_patch.size()) +
                                " labels for " + std::to_string(mesh_->n_faces()) + " faces");
  patch_faces_.assign(std::size_t(std::max(0, _n_patches)), {});
  for (auto f : mesh_->faces()) {
    const int p = _face_patch[f.idx()];
    if (p < 0 || p >= _n_patches)
      throw Error("CgalKernelT::set_patches: face " + std::to_string(f.idx()) + " has patch " +
                                  std::to_string(p) + ", not in [0, " + std::to_string(_n_patches) + ")");
    patch_faces_[p].push_back(f);
  }
  patch_owned_.clear();
  patch_owned_.resize(patch_faces_.size());
  patch_trees_.reset(new std::atomic<const Tree*>[patch_faces_.size()]);
  for (std::size_t i = 0; i < patch_faces_.size(); ++i) patch_trees_[i].store(nullptr);
}

template <class ToolMeshT>
const typename CgalKernelT<ToolMeshT>::Tree& CgalKernelT<ToolMeshT>::patch_tree(int _patch) const {
  const Tree* t = patch_trees_[_patch].load(std::memory_order_acquire);
  if (!t) {
    std::lock_guard<std::mutex> lock(*patch_mutex_);
    t = patch_trees_[_patch].load(std::memory_order_relaxed);
    if (!t) {
      // const member building a cache: the owner vector is sized in set_patches, only the slot
      // of this patch is written, under the lock.
      auto& slot = const_cast<std::unique_ptr<Tree>&>(patch_owned_[_patch]);
      slot = std::make_unique<Tree>(patch_faces_[_patch].begin(), patch_faces_[_patch].end(), *mesh_);
      slot->build();
      slot->accelerate_distance_queries();
      t = slot.get();
      patch_trees_[_patch].store(t, std::memory_order_release);
    }
  }
  return *t;
}

template <class ToolMeshT>
typename CgalKernelT<ToolMeshT>::Closest CgalKernelT<ToolMeshT>::closest_on_patch(const Vec3& _p,
                                                                                  int _patch) const {
  return closest_on_patch(_p, _patch, Closest{_p, -1, 0.0});  // face -1: no hint
}

template <class ToolMeshT>
typename CgalKernelT<ToolMeshT>::Closest CgalKernelT<ToolMeshT>::closest_on_patch(const Vec3& _p, int _patch,
                                                                                  const Closest& _hint) const {
  if (_patch < 0 || _patch >= n_patches())
    throw Error("CgalKernelT::closest_on_patch: patch " + std::to_string(_patch) + " of " +
                            std::to_string(n_patches()) + " (call set_patches first)");
  if (patch_faces_[_patch].empty())
    return Closest{_p, -1, std::numeric_limits<double>::infinity()};
  return closest_in(patch_tree(_patch), _p, &_hint);
}

template <class ToolMeshT>
std::vector<typename CgalKernelT<ToolMeshT>::SegmentHit>
CgalKernelT<ToolMeshT>::segment_hits(const Vec3& _a, const Vec3& _b) const {
  std::vector<SegmentHit> hits;
  if (_a == _b) return hits;
  const Segment_3 s(to_cgal(_a), to_cgal(_b));
  using Result = typename Tree::template Intersection_and_primitive_id<Segment_3>::Type;
  std::vector<Result> raw;
  tree_->all_intersections(s, std::back_inserter(raw));
  const Vec3 d = _b - _a;
  const double l2 = d.squaredNorm();
  auto add = [&](const Point_3& _q, int _f) {
    const Vec3 q = to_vec3(_q);
    const double t = std::min(1.0, std::max(0.0, (q - _a).dot(d) / l2));
    hits.push_back(SegmentHit{t, q, _f});
  };
  for (const auto& r : raw) {
    const int f = int(r.second.idx());
    if (const Point_3* p = boost::get<Point_3>(&r.first)) add(*p, f);
    else if (const Segment_3* g = boost::get<Segment_3>(&r.first)) {
      add(g->source(), f);
      add(g->target(), f);
    }
  }
  return detail::sorted_merged_hits(std::move(hits), std::sqrt(l2), tol_);
}

template <class ToolMeshT>
bool CgalKernelT<ToolMeshT>::do_intersect_segment(const Vec3& _a, const Vec3& _b) const {
  if (_a == _b) return side(_a) == 0;
  return tree_->do_intersect(Segment_3(to_cgal(_a), to_cgal(_b)));
}

namespace detail {
} // namespace detail

template <class ToolMeshT>
std::vector<typename CgalKernelT<ToolMeshT>::TriangleHit>
CgalKernelT<ToolMeshT>::triangle_hits(const Vec3& _a, const Vec3& _b, const Vec3& _c,
                                      std::size_t* _n_coplanar) const {
  std::vector<TriangleHit> out;
  if (_n_coplanar) *_n_coplanar = 0;
  const Triangle_3 q(to_cgal(_a), to_cgal(_b), to_cgal(_c));
  if (q.is_degenerate()) return out;
  std::vector<typename Primitive::Id> ids;
  tree_->all_intersected_primitives(q, std::back_inserter(ids));
  std::sort(ids.begin(), ids.end());  // deterministic: by face index
  for (auto f : ids) {
    const auto t = detail::cgal_face_triangle(*mesh_, f);
    // exact constructions: EPICK's triangle-triangle intersection (CGAL 5.5) can build NaN
    // points and hand them to its own exact predicates, where GMP raises SIGFPE, on plain
    // transversal pairs; it can also return nothing for a pair its predicate says meets
    const auto r = CGAL::intersection(to_exact(q), to_exact(t));
    if (!r) continue;
    if (const auto* s = boost::get<typename EK::Segment_3>(&*r)) {
      out.push_back(TriangleHit{exact_to_vec3(s->source()), exact_to_vec3(s->target()), int(f.idx())});
    } else if (!boost::get<typename EK::Point_3>(&*r)) {
      if (_n_coplanar) ++*_n_coplanar;  // a triangle or polygon: coplanar overlap
    }
  }
  return out;
}

template <class ToolMeshT>
std::vector<std::pair<Vec3, Vec3>>
CgalKernelT<ToolMeshT>::triangle_intersection(const Vec3& _a, const Vec3& _b, const Vec3& _c,
                                              std::size_t* _n_coplanar) const {
  return detail::hit_segments(triangle_hits(_a, _b, _c, _n_coplanar));
}

template <class ToolMeshT>
bool CgalKernelT<ToolMeshT>::do_intersect_triangle(const Vec3& _a, const Vec3& _b, const Vec3& _c) const {
  const Triangle_3 q(to_cgal(_a), to_cgal(_b), to_cgal(_c));
  if (q.is_degenerate()) {
    // Fall back on the longest edge (a segment) or the point.
    const Vec3* e[3][2] = {{&_a, &_b}, {&_b, &_c}, {&_c, &_a}};
    int best = 0;
    for (int i = 1; i < 3; ++i)
      if ((*e[i][0] - *e[i][1]).squaredNorm() > (*e[best][0] - *e[best][1]).squaredNorm()) best = i;
    return do_intersect_segment(*e[best][0], *e[best][1]);
  }
  return tree_->do_intersect(q);
}

template <class ToolMeshT>
bool CgalKernelT<ToolMeshT>::do_intersect_box(const Vec3& _lo, const Vec3& _hi) const {
  return tree_->do_intersect(CGAL::Bbox_3(_lo[0], _lo[1], _lo[2], _hi[0], _hi[1], _hi[2]));
}

template <class ToolMeshT>
std::optional<std::string> CgalKernelT<ToolMeshT>::self_intersection(const ToolMeshT& _tool) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  using FD = typename boost::graph_traits<ToolMeshT>::face_descriptor;
  std::vector<std::pair<FD, FD>> pairs;
  PMP::self_intersections(_tool, std::back_inserter(pairs));
  if (pairs.empty()) return std::nullopt;
  for (auto& p : pairs)
    if (p.second < p.first) std::swap(p.first, p.second);
  std::sort(pairs.begin(), pairs.end());
  const auto& p = pairs.front();
  const auto t0 = detail::cgal_face_triangle(_tool, p.first), t1 = detail::cgal_face_triangle(_tool, p.second);
  // the place, constructed exactly: built with inexact constructions, the intersection of two
  // nearly degenerate triangles can be NaN, and the exact predicates CGAL then runs on it raise
  // SIGFPE in GMP (a tool with one vertex's coordinate negated did)
  using EK = CGAL::Exact_predicates_exact_constructions_kernel;
  const CGAL::Cartesian_converter<K, EK> exact;
  Vec3 at = to_vec3(CGAL::centroid(t0));
  if (const auto r = CGAL::intersection(exact(t0), exact(t1))) {
    const EK::Point_3 q = boost::apply_visitor(detail::CgalAnyPoint<EK>(), *r);
    at = Vec3(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()));
  }
  std::ostringstream s;
  s << "self-intersecting: " << pairs.size() << " pair(s) of faces intersect, e.g. faces " << p.first.idx()
    << " and " << p.second.idx() << " at " << detail::tool_fmt_point(at);
  return s.str();
}

template <class ToolMeshT>
void check_tool_self_intersection(const ToolMeshT& _tool, const std::string& _name) {
  if (auto msg = CgalKernelT<ToolMeshT>::self_intersection(_tool))
    throw ToolError((_name.empty() ? std::string("tool") : _name) + ": " + *msg);
}

} // namespace hexcut
