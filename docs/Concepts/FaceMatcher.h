/// \file FaceMatcher.h
/// \brief Concept (documentation only, never compiled): face matching.
///
/// \concept FaceMatcher
/// Assigns every quad of the cut surface Q a tool patch and every node not yet owned by a
/// point or a curve a target on that patch. Model: hexcut::RegionFaceMatcherT<W> (the paper's
/// advancing front, max fe = |1 - 2 theta / pi| a^(-dis), then projection and Laplacian
/// smoothing). A CutTraits bundle names it as `template <class W> using FaceMatcher = ...;`.
/// Checked by hexcut::check_face_matcher.
namespace hexcut {
class FaceMatcher {
public:
  /// Built from the cut's weights (W models Weights; a() is the base of the distance penalty).
  template <class W> explicit FaceMatcher(const W& weights);
  /// Fills S.quad_patch, S.target and S.constraint for the nodes S.assigned leaves free.
  /// `face_patch`: tool face -> patch; `face_normal(f)`: the tool's outward unit normal of face
  /// f; h: the mesh's mean boundary edge length. Nodes that points and curves own must not move.
  template <class Mesh, class Kernel, class FaceNormal>
  void match(Mesh& m, const CutSurface& Q, const Nages& N, const Kernel& tool_kernel, const std::vector<int>& face_patch,
             FaceNormal face_normal, double h, MatchState& S);
};
}  // namespace hexcut
