#pragma once
/// \file EigenKernelT.hh
/// An intersection kernel policy with no CGAL: Eigen, OpenMesh and the standard library only.
/// A drop-in model of the interface of CgalKernelT (same members, same nested aggregates, same
/// special-case rules), for builds that cannot or do not want to compile CGAL (it is the
/// heaviest dependency by far: a translation unit with the CGAL kernel takes minutes).
///
/// What it is: an axis-aligned bounding-volume hierarchy over the tool triangles (Bvh.hh), one
/// for the whole tool and one per patch (built in set_patches, so every const member is
/// read-only and safe to call from several threads), and double-precision geometry.
///
/// Robustness. There is no exact arithmetic here. Every topological decision (which side of a
/// plane, which side of an edge) is the sign of a 3x3 (or 2x2) determinant with Shewchuk's
/// forward error bound: a sign beyond the bound is certain, a value within it is taken as zero
/// ("on"). So answers are exact wherever the input is not within rounding of a degenerate
/// configuration, and configurations that are exactly degenerate in the common, exactly
/// representable way (a mesh node lying on an axis-aligned tool plane, a mesh face coplanar with
/// a tool face) are seen as degenerate, which is what the cut needs. Specifically:
///  - side(): 0 when the point is within `tolerance()` (1e-12 of the bounding-box diagonal, the
///    same distance CgalKernelT merges segment hits with) of the surface; otherwise the parity
///    of the crossings of a ray, with fixed non-axis-aligned directions tried in turn until one
///    ray meets no edge, vertex or face plane within the error bounds (then a vote).
///    CgalKernelT's side() is exact; the two differ only for points within the tolerance.
///  - closest(): the point-triangle distance in double; the search is exact (pruned by box
///    distances, the boxes padded), its point and distance carry rounding (~1e-16 relative).
///  - segment_hits(), triangle_hits(): certified signs decide what is met; the points are
///    double constructions (interpolations along the segment or along the intersection line).
///
/// Differences with CgalKernelT one may notice: a hint from another
/// patch is ignored by closest_on_patch() (CgalKernelT could return the hint); near-degenerate
/// configurations within rounding resolve to "on / touching" instead of being decided exactly.
#include <hexcut/Core/Types.hh>
#include <hexcut/Kernel/KernelTypes.hh>
#include <hexcut/Kernel/Eigen/Bvh.hh>
#include <hexcut/Tool/ToolMesh.hh>

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace hexcut {

template <class ToolMeshT = ToolMesh>
class EigenKernelT {
public:
  using Closest = KernelClosest;          // (Kernel/KernelTypes.hh)
  using SegmentHit = KernelSegmentHit;
  using TriangleHit = KernelTriangleHit;

  /// Copies the tool (mesh()) and its triangles, builds the hierarchy. Throws ToolError for a
  /// tool with no faces, Error for a non-finite point.
  explicit EigenKernelT(const ToolMeshT& _tool);

  EigenKernelT(EigenKernelT&&) noexcept = default;
  EigenKernelT& operator=(EigenKernelT&&) noexcept = default;
  EigenKernelT(const EigenKernelT&) = delete;
  EigenKernelT& operator=(const EigenKernelT&) = delete;

  const ToolMeshT& mesh() const { return *mesh_; }
  std::size_t n_faces() const { return tri_.size(); }
  const Vec3& bbox_min() const { return lo_; }
  const Vec3& bbox_max() const { return hi_; }
  /// The "on the surface" distance of side() and the merge distance of segment_hits():
  /// 1e-12 of the bounding-box diagonal.
  double tolerance() const { return tol_; }

  /// Strictly inside the tool solid (points on the surface are not inside).
  bool inside(const Vec3& _p) const { return side(_p) < 0; }
  /// -1 inside, 0 on the surface (within tolerance()), +1 outside.
  int side(const Vec3& _p) const;

  Closest closest(const Vec3& _p) const;
  /// The same, starting from a known surface point (point and face, e.g. the previous answer):
  /// the distance to the hint's face bounds the search. The answer does not depend on the hint;
  /// a hint with face < 0 (or out of range) is ignored.
  Closest closest(const Vec3& _p, const Closest& _hint) const;

  /// Face -> patch labelling (FeatureGraph::face_patch) for closest_on_patch(); builds the tree
  /// of every patch now (so the const queries stay read-only). Throws Error for bad labels.
  void set_patches(const std::vector<int>& _face_patch, int _n_patches);
  int n_patches() const { return int(patch_bvh_.size()); }
  /// Closest point among the faces of one patch ({p, -1, inf} for an empty patch). Throws
  /// hexcut::Error for a bad patch id.
  Closest closest_on_patch(const Vec3& _p, int _patch) const;
  /// The same with a hint on that patch (a hint on another patch is ignored).
  Closest closest_on_patch(const Vec3& _p, int _patch, const Closest& _hint) const;

  /// Every point where the segment meets the surface, sorted by t; a point shared by several
  /// faces (crossing through an edge or vertex) is reported once (points closer than
  /// tolerance() are merged, keeping the smallest face). Touching points count. A piece of the
  /// segment lying in a face's plane is reported by its two end points. A degenerate segment
  /// (a == b) gives no hits.
  std::vector<SegmentHit> segment_hits(const Vec3& _a, const Vec3& _b) const;
  /// Does the closed segment meet the surface (touching included)? a == b: side(a) == 0.
  bool do_intersect_segment(const Vec3& _a, const Vec3& _b) const;
  /// Is some point of the surface within distance `_r` of p (the closed ball)?
  bool within(const Vec3& _p, double _r) const;

  /// The segments where the query triangle cuts the tool faces, one per tool face, by face
  /// index. Rule for the special cases: a tool face met in a single point gives nothing; a tool
  /// face coplanar with the query and overlapping it (in a region of positive area) gives
  /// nothing but is counted in *_n_coplanar (a coplanar face sharing only a segment with the
  /// query gives that segment). A degenerate query triangle gives nothing.
  std::vector<std::pair<Vec3, Vec3>> triangle_intersection(const Vec3& _a, const Vec3& _b, const Vec3& _c,
                                                           std::size_t* _n_coplanar = nullptr) const;
  /// The same with the tool face of each segment.
  std::vector<TriangleHit> triangle_hits(const Vec3& _a, const Vec3& _b, const Vec3& _c,
                                         std::size_t* _n_coplanar = nullptr) const;
  /// Does the triangle meet the surface (touching included)? A degenerate triangle is tested
  /// as its longest edge.
  bool do_intersect_triangle(const Vec3& _a, const Vec3& _b, const Vec3& _c) const;
  bool any_intersection(const Vec3& _a, const Vec3& _b, const Vec3& _c) const {
    return do_intersect_triangle(_a, _b, _c);
  }
  /// Does the closed solid box [lo, hi] meet the surface (hold or touch a piece of a face)?
  /// A box deep inside the tool solid, with no face in it, does not.
  bool do_intersect_box(const Vec3& _lo, const Vec3& _hi) const;
  bool any_intersection(const Vec3& _lo, const Vec3& _hi) const { return do_intersect_box(_lo, _hi); }

  /// A message naming one pair of intersecting faces and a point ("self-intersecting: N
  /// pair(s) of faces intersect, e.g. faces i and j at (x, y, z)"), or nothing if the surface
  /// does not intersect itself. Faces sharing an edge intersect only when folded onto each other
  /// (coplanar, on the same side of the edge); faces sharing a vertex only when they meet
  /// elsewhere too.
  static std::optional<std::string> self_intersection(const ToolMeshT& _tool);
  std::optional<std::string> self_intersection() const { return self_intersection(*mesh_); }

private:
  Closest closest_in(const TriangleBvh& _bvh, const Vec3& _p, int _hint_face) const;
  int ray_parity(const Vec3& _p, const Vec3& _dir, bool& _degenerate) const;
  static void check_finite(const Vec3& _p);

  std::unique_ptr<ToolMeshT> mesh_;
  std::vector<Tri3> tri_;  // by face index
  TriangleBvh bvh_;
  std::vector<TriangleBvh> patch_bvh_;
  std::vector<int> face_patch_;
  Vec3 lo_ = Vec3::Zero(), hi_ = Vec3::Zero();
  double tol_ = 0;   // 1e-12 of the bbox diagonal
  double pad_ = 0;   // box padding of the trees
  double diag_ = 0;
};

using EigenKernel = EigenKernelT<>;

} // namespace hexcut

#include <hexcut/Kernel/Eigen/EigenKernelT_impl.hh>
