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
#include <hexcut/Core/MeshParts.hh>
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
#include <algorithm>
#include <limits>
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
  /// A mesh of several bodies (hexes connected through faces; blocks whose interfaces have
  /// nodes of their own, parts in contact) has each body the tool's box reaches cut alone, and
  /// the bodies joined again in their order (cut_bodies): an interface between two bodies is
  /// boundary of each, which no single cut of the whole could match from both sides.
  const CutReport& cut(Mesh& _m, const ToolMesh& _tool);

private:
  /// One body: into the frame, cut_refining_if_needed, back; the report filled, never thrown.
  void cut_body(Mesh& _m, const ToolMesh& _tool);
  /// cut_body for each body the tool's box reaches, the bodies joined, the reports merged.
  void cut_bodies(Mesh& _m, const ToolMesh& _tool, const std::vector<int>& _body, int _n_bodies);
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
/// A cut gave a feature up: relaxation unmatched feature nodes (unmatch_*), a curve had no
/// path, or no valid mesh was reached. (widen only lets more nodes move; loosen keeps every
/// feature within its tolerance; let_go is decided before the cut, by the faces' width.)
inline bool gave_up_features(const CutReport& _r) {
  if (_r.unchanged) return false;
  if (!_r.valid) return true;
  for (const auto& e : _r.relaxed)
    if (e.step.rfind("unmatch", 0) == 0 || e.step == "no_path") return true;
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
/// Adds the report of body `_k` (cut alone, its cells numbered from `_cells_before` in the
/// joined mesh) to the report of the whole.
inline void merge_body_report(CutReport& _t, const CutReport& _b, int _k, std::size_t _cells_before) {
  _t.unchanged = _t.unchanged && _b.unchanged;
  _t.refined_hexes += _b.refined_hexes;
  _t.h = _t.h > 0 && _b.h > 0 ? std::min(_t.h, _b.h) : std::max(_t.h, _b.h);
  const std::string body = "body " + std::to_string(_k) + ": ";
  if (!_b.notice.empty()) _t.notice += (_t.notice.empty() ? "" : "; ") + body + _b.notice;
  _t.nages_gp += _b.nages_gp;
  _t.nages_ip += _b.nages_ip;
  _t.nages_ge += _b.nages_ge;
  _t.nages_il += _b.nages_il;
  _t.nages_f += _b.nages_f;
  _t.validity.checked += _b.validity.checked;
  _t.validity.twisted += _b.validity.twisted;
  _t.validity.undecided += _b.validity.undecided;
  _t.validity.min_sampled = std::min(_t.validity.min_sampled, _b.validity.min_sampled);
  _t.out_of_work = _t.out_of_work || _b.out_of_work;
  if (!_b.valid) {
    _t.valid = false;
    _t.invalid_reason += (_t.invalid_reason.empty() ? "" : "; ") + body + _b.invalid_reason;
  }
  _t.check.inverted += _b.check.inverted;
  _t.check.twisted += _b.check.twisted;
  _t.check.inside_tool += _b.check.inside_tool;
  _t.check.nonmanifold_edges += _b.check.nonmanifold_edges;
  _t.check.overfull_faces += _b.check.overfull_faces;
  for (int c : _b.invalid_cells) _t.invalid_cells.push_back(c + int(_cells_before));
  for (RelaxedEntity e : _b.relaxed) {
    e.reason = body + e.reason;
    _t.relaxed.push_back(std::move(e));
  }
  for (const auto& st : _b.stages) {
    StageReport& s = _t.stage(st.name);
    s.seconds += st.seconds;
    s.peak_rss_mb = std::max(s.peak_rss_mb, st.peak_rss_mb);
    for (const auto& [key, x] : st.counts) {
      bool found = false;
      for (auto& kv : s.counts) if (kv.first == key) { kv.second += x; found = true; }
      if (!found) s.counts.emplace_back(key, x);
    }
  }
}
/// Appends the NAGES of one body to those of the whole (point ids of its curves shifted).
inline void append_nages(Nages& _all, const Nages& _b) {
  const int off = int(_all.points.size());
  _all.points.insert(_all.points.end(), _b.points.begin(), _b.points.end());
  for (NagesEdge e : _b.edges) {
    if (e.p0 >= 0) e.p0 += off;
    if (e.p1 >= 0) e.p1 += off;
    _all.edges.push_back(std::move(e));
  }
  _all.faces.insert(_all.faces.end(), _b.faces.begin(), _b.faces.end());
  _all.gaps_closed += _b.gaps_closed;
  _all.spurs_pruned += _b.spurs_pruned;
  _all.points_merged += _b.points_merged;
}
/// The joined mesh's totals: counts, scaled Jacobian statistics, histogram, worst hexes.
template <class Mesh>
void finish_joined_report(CutReport& _r, const Mesh& _m) {
  _r.n_hex_out = _m.n_cells();
  _r.n_nodes_out = _m.n_vertices();
  std::vector<double> vals;
  vals.reserve(_m.n_cells());
  for (CellHandle c : _m.cells()) vals.push_back(ScaledJacobian::evaluate(_m.cell_points(c)));
  _r.quality = quality_stats_from_values(vals);
  _r.histogram = histogram(vals, 10, -1.0, 1.0);
  std::vector<int> idx(vals.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = int(i);
  const std::size_t k = std::min<std::size_t>(5, idx.size());
  std::partial_sort(idx.begin(), idx.begin() + k, idx.end(), [&](int a, int b) { return vals[a] < vals[b]; });
  _r.worst_cells.clear();
  _r.worst_values.clear();
  _r.worst_centres.clear();
  for (std::size_t i = 0; i < k; ++i) {
    _r.worst_cells.push_back(idx[i]);
    _r.worst_values.push_back(vals[std::size_t(idx[i])]);
    _r.worst_centres.push_back(_m.cell_centroid(CellHandle(idx[i])));
  }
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
  int n_bodies = 0;
  const std::vector<int> body = cell_bodies(_m, n_bodies);
  if (n_bodies > 1) cut_bodies(_m, _tool, body, n_bodies);
  else cut_body(_m, _tool);
  if (!report_.valid && opt_.throw_if_invalid) throw InvalidCutError(report_.invalid_reason);
  if (opt_.provenance) end_provenance(_m, snapshot, final_constraint_, report_.h);
  report_.seconds_total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_all).count();
  return report_;
}

template <class Mesh, class Traits>
void HexCutterT<Mesh, Traits>::cut_body(Mesh& _m, const ToolMesh& _tool) {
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
  opt_.throw_if_invalid = false;  // decided by cut(), once back in the world frame
  try {
    cut_refining_if_needed(_m, tool);
  } catch (...) {
    opt_.throw_if_invalid = want_throw;
    back();
    throw;
  }
  opt_.throw_if_invalid = want_throw;
  back();
}

template <class Mesh, class Traits>
void HexCutterT<Mesh, Traits>::cut_bodies(Mesh& _m, const ToolMesh& _tool, const std::vector<int>& _body, int _n_bodies) {
  Vec3 tlo = Vec3::Constant(std::numeric_limits<double>::max()), thi = -tlo;
  for (auto v : _tool.vertices()) {
    const Vec3 p = detail::tool_vec3(_tool.point(v));
    tlo = tlo.cwiseMin(p);
    thi = thi.cwiseMax(p);
  }
  CutReport total = report_;
  total.unchanged = true;
  Nages all;
  std::vector<NodeConstraint> constraint;
  Mesh joined;
  std::size_t n_cut = 0, n_gone = 0, cells_before = 0;
  for (int k = 0; k < _n_bodies; ++k) {
    Mesh b = body_mesh(_m, _body, k);
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max()), hi = -lo;
    for (auto v : b.vertices()) { lo = lo.cwiseMin(b.point(v)); hi = hi.cwiseMax(b.point(v)); }
    const bool reached = !((hi.array() < tlo.array()).any() || (lo.array() > thi.array()).any());
    if (reached) {
      report_ = CutReport{};
      report_.n_hex_in = b.n_cells();
      report_.n_nodes_in = b.n_vertices();
      final_constraint_.clear();
      nages_ = Nages{};
      try {
        cut_body(b, _tool);
      } catch (const SwallowedError&) {
        ++n_gone;  // the tool swallows this body whole: it goes
        continue;
      }
      ++n_cut;
      detail::merge_body_report(total, report_, k, cells_before);
      // the body's point and curve ids become those of the joined NAGES
      const int point_off = int(all.points.size()), edge_off = int(all.edges.size());
      for (NodeConstraint c : final_constraint_) {
        if ((c.kind == NodeConstraint::Fixed && c.id >= 0) || c.kind == NodeConstraint::NearPoint) c.id += point_off;
        else if (c.kind == NodeConstraint::ToolCurve || c.kind == NodeConstraint::NearToolCurve) c.id += edge_off;
        constraint.push_back(c);
      }
      detail::append_nages(all, nages_);
      if (final_constraint_.size() < b.n_vertices()) constraint.resize(constraint.size() + b.n_vertices() - final_constraint_.size());
    } else {
      constraint.resize(constraint.size() + b.n_vertices());
    }
    cells_before += b.n_cells();
    joined.append(b);
  }
  if (joined.n_cells() == 0) throw SwallowedError("the tool swallows the whole mesh: all " + std::to_string(total.n_hex_in) + " hexes of its " +
                                                  std::to_string(_n_bodies) + " bodies lie inside it");
  joined.update_topology();
  _m = std::move(joined);
  nages_ = std::move(all);
  final_constraint_ = std::move(constraint);
  if (n_gone) {
    const std::string note = "the tool swallows " + std::to_string(n_gone) + " of the " + std::to_string(_n_bodies) + " bodies whole; they are removed";
    total.notice = total.notice.empty() ? note : total.notice + "; " + note;
    total.unchanged = false;
  }
  if (n_cut == 0 && n_gone == 0) total.notice = "the tool misses the mesh; the mesh is unchanged";
  report_ = std::move(total);
  detail::finish_joined_report(report_, _m);
}

template <class Mesh, class Traits>
void HexCutterT<Mesh, Traits>::cut_refining_if_needed(Mesh& _m, const ToolMesh& _tool) {
  const bool may_retry = opt_.refinement.enabled && opt_.refinement.retry && !opt_.refinement.force;
  std::optional<Mesh> input;
  if (may_retry) input = _m;  // in the frame
  const CutReport fresh = report_;  // what a second attempt starts from
  cut_in_frame(_m, _tool);
  // (a first cut that spent its work bound is retried too: features the cells cannot resolve
  // are what makes the relaxation spend it, and the retry has its own bound)
  if (!may_retry || !detail::gave_up_features(report_)) return;
  CutReport first = report_;
  Nages first_nages = nages_;
  std::vector<NodeConstraint> first_constraint = final_constraint_;
  // where the first cut gave up: the retry refines round these only
  std::vector<Vec3> focus;
  for (const auto& e : first.relaxed)
    if (e.step != "widen" && e.step != "let_go" && e.step != "loosen") focus.push_back(e.at);
  for (int c : first.invalid_cells)
    if (c >= 0 && std::size_t(c) < _m.n_cells_storage()) focus.push_back(_m.cell_centroid(CellHandle(c)));
  Mesh first_mesh = std::move(_m);
  _m = std::move(*input);
  report_ = fresh;
  opt_.refinement.force = true;
  opt_.refinement.focus = std::move(focus);
  try {
    cut_in_frame(_m, _tool);
  } catch (...) {
    opt_.refinement.force = false;
    opt_.refinement.focus.clear();
    throw;
  }
  opt_.refinement.force = false;
  opt_.refinement.focus.clear();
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
  defeature_tool(c);         //    tool faces narrower than the cells let go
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
