/// \file IntersectionKernel.h
/// \brief Concept (documentation only, never compiled): geometric queries on a closed triangle
/// surface.
///
/// \concept IntersectionKernel
/// The cut builds two: one on the tool and one on the input mesh's boundary (as triangles).
/// Models: hexcut::CgalKernelT (CGAL's exact predicates over an AABB tree, the default) and
/// hexcut::EigenKernelT (Eigen only: its own BVH, floating-point predicates with tolerances).
/// Checked by hexcut::check_intersection_kernel. All const members must be safe to call from
/// several threads at once. Errors (a bad patch id, a non-finite point) throw hexcut::Error.
///
/// Where the answer decides topology (inside or not, does a segment or triangle meet the
/// surface) a model should be exact or, failing that, consistent: the same question asked twice
/// gets the same answer, and a point on the surface is on it (side() == 0).
namespace hexcut {
class IntersectionKernel {
public:
  struct Closest { Vec3 point; int face; double sq_dist; };   ///< face -1: none (an empty patch)
  struct SegmentHit { double t; Vec3 point; int face; };      ///< t in [0, 1] along a -> b
  explicit IntersectionKernel(const ToolMesh& surface);       ///< copies what it needs
  Vec3 bbox_min() const;
  Vec3 bbox_max() const;
  /// -1 inside, 0 on the surface, +1 outside; inside() is side() < 0.
  int side(const Vec3& p) const;
  bool inside(const Vec3& p) const;
  /// Is a point of the surface within distance r of p (the closed ball)?
  bool within(const Vec3& p, double r) const;
  /// Does the closed segment / the closed box meet the surface (touching counts)?
  bool do_intersect_segment(const Vec3& a, const Vec3& b) const;
  bool do_intersect_box(const Vec3& lo, const Vec3& hi) const;
  /// Every point where the segment meets the surface, sorted by t, each once; a piece lying in
  /// a face's plane is reported by its two ends; a degenerate segment gives none.
  std::vector<SegmentHit> segment_hits(const Vec3& a, const Vec3& b) const;
  /// The segments where triangle abc cuts the surface's faces, one per face; a face met in a
  /// single point gives none; a coplanar overlapping face gives none but is counted.
  std::vector<std::pair<Vec3, Vec3>> triangle_intersection(const Vec3& a, const Vec3& b, const Vec3& c,
                                                           std::size_t* n_coplanar = nullptr) const;
  /// The nearest surface point; with a hint (an earlier answer near p) the search is bounded
  /// by the distance to it, and the answer is the same whatever the hint.
  Closest closest(const Vec3& p) const;
  Closest closest(const Vec3& p, const Closest& hint) const;
  /// Faces labelled by patch (FeatureGraph::face_patch); then the nearest point on one patch.
  void set_patches(const std::vector<int>& face_patch, int n_patches);
  Closest closest_on_patch(const Vec3& p, int patch) const;
  Closest closest_on_patch(const Vec3& p, int patch, const Closest& hint) const;
  /// Optional: a message naming a pair of intersecting faces, or nothing. When present the
  /// cutter refuses self-intersecting tools with it (ToolError).
  static std::optional<std::string> self_intersection(const ToolMesh& surface);
};
}  // namespace hexcut
