#pragma once
/// \file HexCutterT.hh
/// \class HexCutterT HexCutterT.hh <hexcut/Cut/HexCutterT.hh>
/// The whole cut, mesh minus tool, as the paper's pipeline: NAGES -> cell classification ->
/// point, edge and face matching -> pillowing -> deletion -> constrained smoothing, then the
/// validity-first relaxation. One stage per header (Cut/internal/*Stage*.hh), each taking the
/// cut's context (CutContext.hh) and reporting its time and counts into the CutReport.
///
/// \tparam Mesh   a HexMeshT
/// \tparam Traits a policy bundle (the CutTraits concept, doc/Concepts/CutTraits.hh):
///                Kernel<ToolMesh>, PathFinder<Weights>, FaceMatcher<Weights>, Quality, Weights.
///                Each is checked where the cutter is instantiated (Concepts/PolicyChecks.hh).
#include <hexcut/Concepts/PolicyChecks.hh>
#include <hexcut/Cut/internal/CutContext.hh>
#include <hexcut/Cut/CutOptions.hh>
#include <hexcut/Cut/CutReport.hh>
#include <hexcut/Cut/CutTraits.hh>
#include <hexcut/Cut/internal/Provenance.hh>
#include <hexcut/Cut/internal/ClassifyStage.hh>
#include <hexcut/Cut/internal/InputStage.hh>
#include <hexcut/Cut/internal/MatchStages.hh>
#include <hexcut/Cut/internal/NagesStage.hh>
#include <hexcut/Cut/internal/PillowStages.hh>
#include <hexcut/Cut/internal/RelaxStage.hh>
#include <hexcut/Cut/internal/ReportStage.hh>
#include <hexcut/Cut/internal/SetupStages.hh>
#include <hexcut/Cut/internal/SmoothStage.hh>
#include <chrono>
#include <cstdio>
#include <optional>

namespace hexcut {

template <class Mesh = HexMesh, class Traits = void>
class HexCutterT {
  static_assert(!std::is_void_v<Traits>, "HexCutterT: give a traits bundle, e.g. hexcut::DefaultCutTraits");
  static_assert(check_cut_traits<Traits>(), "HexCutterT: the traits bundle does not model CutTraits (see the message above)");

public:
  using Context = CutContextT<Mesh, Traits>;
  using Kernel = typename Context::Kernel;
  using Weights = typename Context::Weights;
  using PathFinder = typename Context::PathFinder;
  using FaceMatcher = typename Context::FaceMatcher;
  using Quality = typename Context::Quality;

  explicit HexCutterT(Weights _w = {}, CutOptions _o = {}) : weights_(_w), opt_(std::move(_o)) {}
  CutOptions& options() { return opt_; }
  const Weights& weights() const { return weights_; }
  const Nages& nages() const { return nages_; }
  const CutReport& report() const { return report_; }

  /// Cuts `_m` (with its topology built) by the closed tool surface, in place. Throws Error when
  /// the tool swallows the mesh. A tool that misses leaves the mesh as it was (report().unchanged).
  const CutReport& cut(Mesh& _m, const ToolMesh& _tool);

private:
  /// The cut proper, on mesh and tool in the frame: the paper's stages in order.
  const CutReport& cut_in_frame(Mesh& _m, const ToolMesh& _tool);
  /// cut_in_frame, and once more from the input refined round the whole tool when the first
  /// cut had to let a feature go or found no valid mesh (the validity fallback's refinement
  /// step); the better cut stays.
  void cut_refining_if_needed(Mesh& _m, const ToolMesh& _tool);

  Weights weights_;
  CutOptions opt_;
  Nages nages_;
  CutReport report_;
  CutFrame frame_;
  std::vector<NodeConstraint> final_constraint_;  ///< per vertex after the cut (provenance)
};

namespace detail {
/// A cut let a feature go: relaxation freed feature nodes (loosen, unmatch_*), a curve had no
/// path, or no valid mesh was reached. (widen only lets more nodes move.)
inline bool gave_up_features(const CutReport& _r) {
  if (_r.unchanged) return false;
  if (!_r.valid) return true;
  for (const auto& e : _r.relaxed)
    if (e.step != "widen") return true;
  return false;
}
/// Whether cut _a is better than _b: valid first, then fewer features given up (unmatched
/// first, loosened next), then the higher least scaled Jacobian.
inline bool better_cut(const CutReport& _a, const CutReport& _b) {
  if (_a.valid != _b.valid) return _a.valid;
  auto count = [](const CutReport& _r, bool _unmatch) {
    std::size_t n = 0;
    for (const auto& e : _r.relaxed)
      n += _unmatch ? (e.step.rfind("unmatch", 0) == 0 || e.step == "no_path") : e.step == "loosen";
    return n;
  };
  if (count(_a, true) != count(_b, true)) return count(_a, true) < count(_b, true);
  if (count(_a, false) != count(_b, false)) return count(_a, false) < count(_b, false);
  return _a.quality.min > _b.quality.min;
}
}  // namespace detail

template <class Mesh, class Traits>
const CutReport& HexCutterT<Mesh, Traits>::cut(Mesh& _m, const ToolMesh& _tool) {
  const auto t_all = std::chrono::steady_clock::now();
  report_ = CutReport{};
  report_.n_hex_in = _m.n_cells();
  report_.n_nodes_in = _m.n_vertices();
  internal::check_inputs<Kernel>(_m, _tool, opt_.check_tool);
  // provenance in the world frame, so that a second cut (another frame) compares alike
  final_constraint_.clear();
  ProvenanceSnapshot snapshot;
  if (opt_.provenance) snapshot = begin_provenance(_m);

  // into the frame, and back on every way out
  frame_ = internal::fit_frame(_m, _tool);
  const ToolMesh tool = internal::tool_in_frame(_tool, frame_);
  for (auto v : _m.vertices()) _m.set_point(v, frame_.to_frame(_m.point(v)));
  auto back = [&] {
    for (auto v : _m.vertices()) _m.set_point(v, frame_.to_world(_m.point(v)));
    nages_.transform(1.0 / frame_.scale, frame_.centre);
    report_.h /= frame_.scale;
    for (auto& r : report_.relaxed) r.at = frame_.to_world(r.at);
    for (auto& g : report_.worst_centres) g = frame_.to_world(g);
  };
  const bool want_throw = opt_.throw_if_invalid;
  opt_.throw_if_invalid = false;  // decided here, once back in the world frame
  try {
    cut_refining_if_needed(_m, tool);
  } catch (...) {
    opt_.throw_if_invalid = want_throw;
    back();
    throw;
  }
  opt_.throw_if_invalid = want_throw;
  back();
  if (!report_.valid && want_throw) throw InvalidCutError(report_.invalid_reason);
  if (opt_.provenance) end_provenance(_m, snapshot, final_constraint_, report_.h);
  report_.seconds_total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_all).count();
  return report_;
}

template <class Mesh, class Traits>
void HexCutterT<Mesh, Traits>::cut_refining_if_needed(Mesh& _m, const ToolMesh& _tool) {
  const bool may_retry = opt_.refinement.enabled && opt_.refinement.retry && !opt_.refinement.force;
  std::optional<Mesh> input;
  if (may_retry) input = _m;  // in the frame
  const CutReport fresh = report_;  // what a second attempt starts from
  cut_in_frame(_m, _tool);
  if (!may_retry || !detail::gave_up_features(report_)) return;
  CutReport first = report_;
  Nages first_nages = nages_;
  std::vector<NodeConstraint> first_constraint = final_constraint_;
  Mesh first_mesh = std::move(_m);
  _m = std::move(*input);
  report_ = fresh;
  opt_.refinement.force = true;
  try {
    cut_in_frame(_m, _tool);
  } catch (...) {
    opt_.refinement.force = false;
    throw;
  }
  opt_.refinement.force = false;
  if (detail::better_cut(report_, first)) {
    char why[160];
    std::snprintf(why, sizeof why, "the unrefined cut %s; cut again with %zu hexes refined",
                  first.valid ? "let features go" : "reached no valid mesh", report_.refined_hexes);
    report_.relaxed.insert(report_.relaxed.begin(), RelaxedEntity{"refine", "region", -1, Vec3::Zero(), why});
  } else {  // (seconds_total is set by cut(), over both attempts)
    _m = std::move(first_mesh);
    report_ = std::move(first);
    nages_ = std::move(first_nages);
    final_constraint_ = std::move(first_constraint);
  }
}

template <class Mesh, class Traits>
const CutReport& HexCutterT<Mesh, Traits>::cut_in_frame(Mesh& _m, const ToolMesh& _tool) {
  using namespace internal;
  Context c(_m, _tool, opt_, weights_, report_, nages_, frame_);
  build_tool_features(c);    // setup: the tool's patches, curves, corners and its kernel
  refine_near_tool(c);       // 0. local refinement where the tool curves tightly
  model_input_boundary(c);   //    the input's boundary model and kernel, h
  generate_nages(c);         // 1. NAGES
  if (opt_.stop_after_nages) return finish_report(c);
  classify_hexes(c);         // 3. (decided first) the hexes inside the tool, and Q
  if (ends_before_matching(c)) return report_;
  match_nages_points(c);     // 2. matching: points, edges, faces
  match_nages_edges(c);
  match_nages_faces(c);
  pillow_cut_surface(c);     // 4. pillowing, then 3. deletion
  delete_tool_hexes(c);
  pillow_curve_corner_hexes(c);
  smooth_changed_region(c);  // 5. smoothing, then validity first
  relax_until_valid(c);
  final_constraint_ = c.constraint->values();
  return finish_report(c);
}

}  // namespace hexcut
