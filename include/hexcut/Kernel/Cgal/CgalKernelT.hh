#pragma once
/// \file CgalKernelT.hh
/// The default intersection kernel policy: CGAL's EPICK (exact predicates, inexact
/// constructions) over an AABB tree of the tool faces. Every yes/no answer that decides
/// topology (inside/outside/on, does a segment or triangle meet the surface) comes from exact
/// predicates; points (closest points, crossing points) are double constructions.
///
/// The kernel owns a copy of the tool (the tree points into it), so it can outlive the mesh it
/// was built from and can be moved. All const members are safe to call from several threads.
#include <hexcut/Core/Types.hh>
#include <hexcut/Kernel/KernelTypes.hh>
#include <hexcut/Tool/ToolMesh.hh>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Cartesian_converter.h>
#include <CGAL/boost/graph/graph_traits_TriMesh_ArrayKernelT.h>
#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Side_of_triangle_mesh.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace hexcut {

template <class ToolMeshT = ToolMesh>
class CgalKernelT {
public:
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Point_3 = K::Point_3;
  using Segment_3 = K::Segment_3;
  using Sphere_3 = K::Sphere_3;
  using Triangle_3 = K::Triangle_3;
  // CacheDatum: the triangle is stored in the primitive, queries skip the OpenMesh point map.
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<ToolMeshT, CGAL::Default, CGAL::Tag_true,
                                                             CGAL::Tag_true>;
  using Traits = CGAL::AABB_traits<K, Primitive>;
  using Tree = CGAL::AABB_tree<Traits>;
  using SideOf = CGAL::Side_of_triangle_mesh<ToolMeshT, K, CGAL::Default, Tree>;

  using Closest = KernelClosest;          // (Kernel/KernelTypes.hh)
  using SegmentHit = KernelSegmentHit;
  using TriangleHit = KernelTriangleHit;

  /// Copies the tool, builds the AABB tree (with distance acceleration) and the inside oracle.
  explicit CgalKernelT(const ToolMeshT& _tool);

  CgalKernelT(CgalKernelT&&) noexcept = default;
  CgalKernelT& operator=(CgalKernelT&&) noexcept = default;
  CgalKernelT(const CgalKernelT&) = delete;
  CgalKernelT& operator=(const CgalKernelT&) = delete;

  const ToolMeshT& mesh() const { return *mesh_; }
  std::size_t n_faces() const { return mesh_->n_faces(); }
  const Vec3& bbox_min() const { return lo_; }
  const Vec3& bbox_max() const { return hi_; }

  /// Strictly inside the tool solid (points on the surface are not inside).
  bool inside(const Vec3& _p) const { return side(_p) < 0; }
  /// -1 inside, 0 on the surface, +1 outside (exact).
  int side(const Vec3& _p) const;

  Closest closest(const Vec3& _p) const;
  /// The same, starting from a known surface point `_hint` (point and face, e.g. the previous
  /// answer for a node that moved a little): the tree search is then bounded by the distance to
  /// it, which makes repeated local queries (smoothing, projection sweeps) several times cheaper.
  /// The answer is exact whatever the hint; a hint with face < 0 is ignored.
  Closest closest(const Vec3& _p, const Closest& _hint) const;

  /// Face -> patch labelling (FeatureGraph::face_patch) for closest_on_patch(); one tree per
  /// patch is built on first use.
  void set_patches(const std::vector<int>& _face_patch, int _n_patches);
  int n_patches() const { return int(patch_faces_.size()); }
  /// Closest point among the faces of one patch. Throws hexcut::Error for a bad patch id.
  Closest closest_on_patch(const Vec3& _p, int _patch) const;
  /// The same with a hint on that patch (see closest(p, hint)).
  Closest closest_on_patch(const Vec3& _p, int _patch, const Closest& _hint) const;

  /// Every point where the segment meets the surface, sorted by t; a point shared by several
  /// faces (crossing through an edge or vertex) is reported once. Touching points count. A
  /// piece of the segment lying in a face's plane is reported by its two end points.
  /// A degenerate segment (a == b) gives no hits.
  std::vector<SegmentHit> segment_hits(const Vec3& _a, const Vec3& _b) const;
  bool do_intersect_segment(const Vec3& _a, const Vec3& _b) const;
  /// Is some point of the surface within distance `_r` of p (the closed ball)? Exact, and cheap
  /// where closest() is slow: a point deep inside a sphere is nearly equidistant from every face.
  bool within(const Vec3& _p, double _r) const { return tree_->do_intersect(Sphere_3(to_cgal(_p), _r * _r)); }

  /// The segments where the query triangle cuts the tool faces, one per tool face. Rule for the
  /// special cases: a tool face met in a single point gives nothing; a tool face coplanar with
  /// the query and overlapping it gives nothing but is counted in *_n_coplanar. A degenerate
  /// query triangle gives nothing.
  std::vector<std::pair<Vec3, Vec3>> triangle_intersection(const Vec3& _a, const Vec3& _b, const Vec3& _c,
                                                           std::size_t* _n_coplanar = nullptr) const;
  /// The same with the tool face of each segment.
  std::vector<TriangleHit> triangle_hits(const Vec3& _a, const Vec3& _b, const Vec3& _c,
                                         std::size_t* _n_coplanar = nullptr) const;
  /// Does the triangle meet the surface (touching included)? Exact.
  bool do_intersect_triangle(const Vec3& _a, const Vec3& _b, const Vec3& _c) const;
  bool any_intersection(const Vec3& _a, const Vec3& _b, const Vec3& _c) const {
    return do_intersect_triangle(_a, _b, _c);
  }
  /// Does the closed solid box [lo, hi] meet the surface (hold or touch a piece of a face)?
  /// A box deep inside the tool solid, with no face in it, does not.
  bool do_intersect_box(const Vec3& _lo, const Vec3& _hi) const;
  bool any_intersection(const Vec3& _lo, const Vec3& _hi) const { return do_intersect_box(_lo, _hi); }

  /// A message naming one pair of intersecting faces and a point, or nothing if the surface
  /// does not intersect itself (faces sharing an edge or vertex only touch, that is fine).
  static std::optional<std::string> self_intersection(const ToolMeshT& _tool);
  std::optional<std::string> self_intersection() const { return self_intersection(*mesh_); }

  // Every point enters CGAL here: a NaN or inf would reach GMP's exact arithmetic (SIGFPE).
  static Point_3 to_cgal(const Vec3& _p) {
    if (!_p.allFinite()) throw Error("a non-finite point reached the geometry kernel (coordinates out of range?)");
    return Point_3(_p[0], _p[1], _p[2]);
  }
  static Vec3 to_vec3(const Point_3& _p) { return Vec3(_p.x(), _p.y(), _p.z()); }
  /// Exact constructions, for the one construction the cut's topology depends on
  /// (triangle-triangle intersection in triangle_hits).
  using EK = CGAL::Exact_predicates_exact_constructions_kernel;
  static typename EK::Triangle_3 to_exact(const Triangle_3& _t) { return CGAL::Cartesian_converter<K, EK>()(_t); }
  static Vec3 exact_to_vec3(const typename EK::Point_3& _p) {
    return Vec3(CGAL::to_double(_p.x()), CGAL::to_double(_p.y()), CGAL::to_double(_p.z()));
  }

private:
  Closest closest_in(const Tree& _tree, const Vec3& _p, const Closest* _hint = nullptr) const;
  const Tree& patch_tree(int _patch) const;

  std::unique_ptr<ToolMeshT> mesh_;  // stable address: the primitives point into it
  std::unique_ptr<Tree> tree_;
  std::unique_ptr<SideOf> side_of_;
  Vec3 lo_, hi_;
  double tol_ = 0;  // merge distance for segment hits: 1e-12 of the bbox diagonal

  std::vector<std::vector<typename ToolMeshT::FaceHandle>> patch_faces_;
  std::unique_ptr<std::atomic<const Tree*>[]> patch_trees_;
  std::vector<std::unique_ptr<Tree>> patch_owned_;
  std::unique_ptr<std::mutex> patch_mutex_ = std::make_unique<std::mutex>();
};

using CgalKernel = CgalKernelT<>;

/// check_tool() plus the exact self-intersection test. Throws ToolError.
template <class ToolMeshT>
void check_tool_self_intersection(const ToolMeshT& _tool, const std::string& _name);

} // namespace hexcut

#include <hexcut/Kernel/Cgal/CgalKernelT_impl.hh>
