#pragma once
/// \file HexCutterT.hh
/// \class HexCutterT HexCutterT.hh <hexcut/Cut/HexCutterT.hh>
/// The whole cut, mesh minus tool, as the paper's pipeline: NAGES -> cell classification ->
/// point, edge and face matching -> pillowing -> deletion -> constrained smoothing. One stage
/// per header; each reports its time and counts into the CutReport.
///
/// \tparam Mesh   a HexMeshT
/// \tparam Traits a policy bundle (see CutTraits.hh): Kernel<ToolMesh>, PathFinder<Weights>,
///                FaceMatcher<Weights>, Quality, Weights.
#include <hexcut/Core/Memory.hh>
#include <hexcut/Core/Parallel.hh>
#include <hexcut/Cut/CellDeletion.hh>
#include <hexcut/Cut/CornerPillowing.hh>
#include <hexcut/Cut/CutReport.hh>
#include <hexcut/Cut/CutSurface.hh>
#include <hexcut/Cut/CutTraits.hh>
#include <hexcut/Cut/EdgeMatching.hh>
#include <hexcut/Cut/FaceMatching.hh>
#include <hexcut/Cut/LocalRefinement.hh>
#include <hexcut/Cut/Nages.hh>
#include <hexcut/Cut/Pillowing.hh>
#include <hexcut/Cut/PointMatching.hh>
#include <hexcut/Cut/Provenance.hh>
#include <hexcut/Cut/Relaxation.hh>
#include <hexcut/Cut/ResultCheck.hh>
#include <hexcut/Cut/Smoothing.hh>
#include <hexcut/Quality/Validity.hh>
#include <hexcut/Tool/ToolCheck.hh>
#include <functional>
#include <cmath>
#include <limits>
#include <optional>
#include <memory>

namespace hexcut {

namespace detail {
/// Does the kernel offer `static optional<string> self_intersection(const Tool&)`?
template <class K, class T, class = void>
struct has_self_intersection : std::false_type {};
template <class K, class T>
struct has_self_intersection<K, T, std::void_t<decltype(K::self_intersection(std::declval<const T&>()))>> : std::true_type {};
}  // namespace detail

/// Run-time knobs of a cut.
struct CutOptions {
  double feature_angle_deg = 30.0;  ///< dihedral angle above which an edge is sharp (tool and mesh)
  /// A sharp tool chain continues along edges above this fraction of feature_angle_deg that
  /// carry on in its direction: an edge of the model near the threshold is tessellated a little
  /// above and below it, and must not break into creases that stop in a smooth patch.
  double feature_continue_ratio = 0.5;
  /// Intersection lines are closed loops; dangling ends nearer than this (x h) are numerical
  /// gaps and get joined (half a cell: the mesh cannot resolve a shorter piece anyway).
  double nages_gap_close = 0.5;
  /// NAGES points nearer than this (x h) are one point: a point is exact within 0.05 h, so two
  /// that near cannot be told apart, and matched apart they would squeeze a hex between them.
  double nages_point_merge = 0.05;
  PillowMode pillow = PillowMode::Auto;
  /// Auto: no pillow layer when matching alone leaves every kept hex at the cut at least this
  /// good (and none inverted); the layer's own hexes would only lower the minimum there.
  double pillow_skip_min = 0.5;
  /// Pillow the hexes whose boundary quad has three nodes on one curve (CornerPillowing.hh).
  bool pillow_corners = true;
  int smoothing_rings = 4;          ///< nodes within this many edges of the cut may move
  double delete_depth = 0.05;       ///< a hex goes when a node is deeper than this (x h) in the tool
  /// ... unless its centre lies in a wall between two tool faces closer than this (x h): a wall
  /// 2 h thick always holds a full column of hexes, a thinner one at an angle may not (0: off).
  double thin_wall = 2.0;
  double active_distance = 2.5;     ///< input nodes farther than this (x h) from the tool keep their coordinates
  PointMatchOptions point_matching; ///< candidate window round a NAGES point (PointMatching.hh)
  EdgeMatchOptions edge_matching;   ///< path search window, re-matching rounds (EdgeMatching.hh)
  RefineOptions refinement;         ///< 3-refinement where the tool curves tightly (LocalRefinement.hh)
  /// Add the provenance arrays (hexcut_origin_cell, hexcut_changed, hexcut_sj per hex;
  /// hexcut_origin_node, hexcut_entity per node) and interpolate real point data at moved and
  /// new nodes (Provenance.hh). Off: point data is copied from the node a new one grew from.
  bool provenance = true;
  SmoothingOptions smoothing;
  RelaxOptions relax;               ///< the validity-first steps after smoothing (Relaxation.hh)
  /// What cut() does when no valid mesh was reached: throw InvalidCutError (the default, so no
  /// caller gets an invalid mesh unawares) or keep it, with report().valid false and the bad
  /// hexes in report().invalid_cells.
  bool throw_if_invalid = true;
  /// Check the tool (closed, manifold, outward, not self-intersecting) before cutting. A caller
  /// that checked it already (the command line, with the file name) may switch it off.
  bool check_tool = true;
  bool stop_after_nages = false;
  /// Called at the start of each stage (progress lines on the command line).
  std::function<void(const std::string&)> on_stage;
  /// Called with diagnostic lines (matched points and paths, bad hexes before relaxation); the
  /// library itself never prints.
  std::function<void(const std::string&)> on_debug;
};

template <class Mesh = HexMesh, class Traits = void>
class HexCutterT {
  static_assert(!std::is_void_v<Traits>, "HexCutterT: give a traits bundle, e.g. hexcut::DefaultCutTraits");

public:
  using Kernel = typename Traits::template Kernel<ToolMesh>;
  using Weights = typename Traits::Weights;
  using PathFinder = typename Traits::template PathFinder<Weights>;
  using FaceMatcher = typename Traits::template FaceMatcher<Weights>;
  using Quality = typename Traits::Quality;

  explicit HexCutterT(Weights _w = {}, CutOptions _o = {}) : weights_(_w), opt_(std::move(_o)) {}
  CutOptions& options() { return opt_; }
  const Weights& weights() const { return weights_; }
  const Nages& nages() const { return nages_; }
  const CutReport& report() const { return report_; }

  /// Cuts `_m` (with its topology built) by the closed tool surface, in place. Throws Error when
  /// the tool swallows the mesh. A tool that misses leaves the mesh as it was (report().unchanged).
  const CutReport& cut(Mesh& _m, const ToolMesh& _tool);

private:
  /// The frame the cut computes in: p -> (p - centre) * scale, with scale the power of two
  /// that brings the largest side of the box around mesh and tool into [0.5, 1), and centre
  /// (for a model far from the origin) that box's middle on a coarse binary grid. Both steps
  /// are exact, so the frame holds the input's own geometry; results do not depend on the
  /// model's units or place, and no construction meets a huge or tiny coordinate.
  struct Frame {
    Vec3 centre = Vec3::Zero();
    double scale = 1.0;
    Vec3 to_frame(const Vec3& _p) const { return (_p - centre) * scale; }
    Vec3 to_world(const Vec3& _p) const { return _p / scale + centre; }
  };
  /// The cut proper, on mesh and tool in the frame.
  const CutReport& cut_in_frame(Mesh& _m, const ToolMesh& _tool);

  template <class F>
  auto timed(const std::string& _name, F&& _f) {
    if (opt_.on_stage) opt_.on_stage(_name);
    auto t0 = std::chrono::steady_clock::now();
    auto& st = report_.stage(_name);
    if constexpr (std::is_void_v<decltype(_f(st))>) {
      _f(st);
      st.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      st.peak_rss_mb = double(peak_rss_bytes()) / 1e6;
    } else {
      auto r = _f(st);
      st.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      st.peak_rss_mb = double(peak_rss_bytes()) / 1e6;
      return r;
    }
  }
  /// Quality of some hexes, with an optional override of node positions (`_at(v, p)` may
  /// replace p), in parallel.
  template <class At>
  static QualityStats cells_quality(const Mesh& _m, const std::vector<CellHandle>& _cells, At&& _at,
                                    std::vector<double>* _values = nullptr) {
    std::vector<double> v(_cells.size());
    parallel_for(_cells.size(), [&](std::size_t i) {
      auto p = _m.cell_points(_cells[i]);
      const auto& cv = _m.cell_vertices(_cells[i]);
      for (int k = 0; k < 8; ++k) _at(cv[k], p[k]);
      v[i] = Quality::evaluate(p);
    });
    auto s = quality_stats_from_values(v);
    if (_values) _values->swap(v);
    return s;
  }
  static QualityStats cells_quality(const Mesh& _m, const std::vector<CellHandle>& _cells) {
    return cells_quality(_m, _cells, [](VertexHandle, Vec3&) {});
  }
  /// The live hexes with a node among the flagged ones (the region a stage changed), each once.
  static std::vector<CellHandle> cells_at(const Mesh& _m, const std::vector<unsigned char>& _flag) {
    std::vector<unsigned char> seen(_m.n_cells_storage(), 0);
    std::vector<CellHandle> out;
    for (std::size_t v = 0; v < _flag.size() && v < _m.n_vertices(); ++v)
      if (_flag[v])
        for (CellHandle c : _m.vertex_cells(VertexHandle(int(v))))
          if (!seen[c.idx()]) { seen[c.idx()] = 1; out.push_back(c); }
    return out;
  }
  static QualityStats mesh_quality(const Mesh& _m) {
    std::vector<CellHandle> cells;
    cells.reserve(_m.n_cells());
    for (CellHandle c : _m.cells()) cells.push_back(c);
    return cells_quality(_m, cells);
  }


  /// A closed part of the tool (faces connected through vertices) that lies inside the mesh
  /// while no mesh node lies inside it: one of its vertices, else nothing.
  static std::optional<Vec3> void_shell(const Mesh& _m, const ToolMesh& _tool, const Kernel& _tk, const Kernel& _bk) {
    // shells by union-find over the faces' vertices
    std::vector<int> up(_tool.n_vertices());
    for (std::size_t i = 0; i < up.size(); ++i) up[i] = int(i);
    auto find = [&](int x) { while (up[x] != x) x = up[x] = up[up[x]]; return x; };
    for (auto f : _tool.faces()) {
      int first = -1;
      for (auto v : _tool.fv_range(f)) {
        if (first < 0) first = find(v.idx());
        else up[find(v.idx())] = first;
      }
    }
    struct Box { Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300); int vertex = -1; bool has_node = false; };
    std::vector<Box> box(up.size());
    for (auto v : _tool.vertices()) {
      if (_tool.status(v).deleted() || _tool.valence(v) == 0) continue;
      Box& b = box[find(v.idx())];
      const Vec3 p = detail::tool_vec3(_tool.point(v));
      b.lo = b.lo.cwiseMin(p);
      b.hi = b.hi.cwiseMax(p);
      if (b.vertex < 0) b.vertex = v.idx();
    }
    std::vector<int> shells;
    for (std::size_t i = 0; i < box.size(); ++i) if (box[i].vertex >= 0) shells.push_back(int(i));
    for (VertexHandle v : _m.vertices()) {
      const Vec3& p = _m.point(v);
      for (int s : shells) {
        Box& b = box[s];
        if (b.has_node || (p.array() < b.lo.array()).any() || (p.array() > b.hi.array()).any()) continue;
        if (_tk.inside(p)) b.has_node = true;
      }
    }
    for (int s : shells) {
      const Box& b = box[s];
      if (b.has_node) continue;
      const Vec3 p = detail::tool_vec3(_tool.point(ToolMesh::VertexHandle(b.vertex)));
      if (_bk.inside(p)) return p;
    }
    return std::nullopt;
  }

  void set_verdict(const Mesh& _m, const ResultCheck& _c) {
    report_.valid = _c.valid();
    report_.check = {_c.inverted.size(), _c.twisted.size(), _c.inside_tool.size(), _c.nonmanifold_edges, _c.overfull_faces};
    report_.invalid_cells.clear();
    for (CellHandle c : _c.bad_cells()) report_.invalid_cells.push_back(c.idx());
    report_.invalid_reason = report_.valid ? std::string() : "the cut could not reach a valid mesh: " + describe(_c, _m, [this](const Vec3& _p) { return frame_.to_world(_p); });
  }

  Weights weights_;
  CutOptions opt_;
  Nages nages_;
  CutReport report_;
  Frame frame_;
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

/// A cutter with the default policies: `hexcut::HexCutter<> cutter; cutter.cut(mesh, tool);`
template <class Mesh, class Traits>
const CutReport& HexCutterT<Mesh, Traits>::cut(Mesh& _m, const ToolMesh& _tool) {
  auto t_all = std::chrono::steady_clock::now();
  report_ = CutReport{};
  report_.n_hex_in = _m.n_cells();
  report_.n_nodes_in = _m.n_vertices();
  // Coordinates whose squares overflow (|x| > 1e150) make distances infinite; refuse them here,
  // with the place, rather than deep inside a stage.
  constexpr double max_coordinate = 1e150;
  auto in_range = [&](const Vec3& _p) { return _p.allFinite() && _p.cwiseAbs().maxCoeff() <= max_coordinate; };
  for (auto v : _m.vertices())
    if (!in_range(_m.point(v)))
      throw Error("mesh node " + std::to_string(v.idx()) + ": coordinate non-finite or beyond 1e150");
  for (auto v : _tool.vertices())
    if (!in_range(detail::tool_vec3(_tool.point(v))))
      throw Error("tool vertex " + std::to_string(v.idx()) + ": coordinate non-finite or beyond 1e150");
  if (opt_.check_tool) {
    hexcut::check_tool(_tool, "tool");
    if constexpr (detail::has_self_intersection<Kernel, ToolMesh>::value)
      if (auto bad = Kernel::self_intersection(_tool)) throw ToolError("tool: " + *bad);
  }

  // provenance in the world frame, so that a second cut (another frame) compares alike
  final_constraint_.clear();
  ProvenanceSnapshot snapshot;
  if (opt_.provenance) snapshot = begin_provenance(_m);

  // ---- into the frame, and back on every way out ----
  {
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max()), hi = -lo;
    for (auto v : _m.vertices()) { lo = lo.cwiseMin(_m.point(v)); hi = hi.cwiseMax(_m.point(v)); }
    for (auto v : _tool.vertices()) { const Vec3 p = detail::tool_vec3(_tool.point(v)); lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
    frame_ = Frame{};
    if ((hi.array() >= lo.array()).all()) {
      const double side = (hi - lo).maxCoeff();
      if (side > 0) {
        frame_.scale = std::ldexp(1.0, -std::ilogb(side) - 1);
        // The shift is exact too: the box centre rounded to a multiple of 2^k >= the side,
        // of which every coordinate in the box is a multiple of the ulp, so p - centre needs
        // no rounding and the frame holds exactly the input's geometry (coplanar stays
        // coplanar). A model within a few sizes of the origin is not shifted at all.
        const Vec3 mid = 0.5 * (lo + hi);
        if (mid.cwiseAbs().maxCoeff() > 4.0 * side) {
          const double grid = std::ldexp(1.0, std::ilogb(side) + 1);
          for (int k = 0; k < 3; ++k) frame_.centre[k] = std::round(mid[k] / grid) * grid;
        }
      }
    }
  }
  ToolMesh tool(_tool);
  for (auto v : tool.vertices()) {
    const Vec3 p = frame_.to_frame(detail::tool_vec3(tool.point(v)));
    tool.set_point(v, ToolMesh::Point(p.x(), p.y(), p.z()));
  }
  tool.update_face_normals();
  for (auto v : _m.vertices()) _m.set_point(v, frame_.to_frame(_m.point(v)));
  auto back = [&] {
    for (auto v : _m.vertices()) _m.set_point(v, frame_.to_world(_m.point(v)));
    nages_.transform(1.0 / frame_.scale, frame_.centre);
    report_.h /= frame_.scale;
    for (auto& r : report_.relaxed) r.at = frame_.to_world(r.at);
    for (auto& g : report_.worst_centres) g = frame_.to_world(g);
  };
  // The validity fallback's refinement step: a cut that had to let a feature go, or found no
  // valid mesh, is made again from the input refined round the whole tool; the better stays.
  const bool want_throw = opt_.throw_if_invalid;
  const bool may_retry = opt_.refinement.enabled && opt_.refinement.retry && !opt_.refinement.force;
  std::optional<Mesh> input;
  if (may_retry) input = _m;  // in the frame
  opt_.throw_if_invalid = false;
  const CutReport fresh = report_;  // what a second attempt starts from
  try {
    cut_in_frame(_m, tool);
    if (may_retry && detail::gave_up_features(report_)) {
      CutReport first = report_;
      Nages first_nages = nages_;
      std::vector<NodeConstraint> first_constraint = final_constraint_;
      Mesh first_mesh = std::move(_m);
      _m = std::move(*input);
      report_ = fresh;
      opt_.refinement.force = true;
      try {
        cut_in_frame(_m, tool);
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
      } else {  // (seconds_total is set below, over both attempts)
        _m = std::move(first_mesh);
        report_ = std::move(first);
        nages_ = std::move(first_nages);
        final_constraint_ = std::move(first_constraint);
      }
    }
  } catch (...) {
    opt_.throw_if_invalid = want_throw;
    back();
    throw;
  }
  opt_.throw_if_invalid = want_throw;
  back();
  if (!report_.valid && want_throw) throw InvalidCutError(report_.invalid_reason);
  if (opt_.provenance) end_provenance<Quality>(_m, snapshot, final_constraint_, report_.h);
  report_.seconds_total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_all).count();
  return report_;
}

template <class Mesh, class Traits>
const CutReport& HexCutterT<Mesh, Traits>::cut_in_frame(Mesh& _m, const ToolMesh& _tool) {
  auto t_all = std::chrono::steady_clock::now();

  // ---- setup: tool features, kernels, the input boundary ----
  FeatureGraph fg;
  std::unique_ptr<Kernel> tk, bk;
  BoundaryModelT<Mesh> bm;
  timed("setup", [&](StageReport& st) {
    fg = build_feature_graph(_tool, opt_.feature_angle_deg, opt_.feature_continue_ratio);
    tk = std::make_unique<Kernel>(_tool);
    tk->set_patches(fg.face_patch, fg.n_patches);
    st.counts = {{"tool_feature_curves", double(fg.curves.size())}, {"tool_corners", double(fg.corners.size())}};
  });
  // ---- stage 0: local refinement where the tool curves too tightly for the cells ----
  timed("refine", [&](StageReport& st) {
    const RefineStats r = refine_near_curvature(_m, _tool, fg.face_patch, *tk, opt_.refinement);
    report_.refined_hexes = r.refined_hexes;
    st.counts = {{"marked_nodes", double(r.marked)}, {"closure_nodes", double(r.closure)},
                 {"refined_hexes", double(r.refined_hexes)}, {"new_hexes", double(r.new_hexes)},
                 {"min_radius_h", r.min_radius_h}};
  });
  timed("boundary", [&](StageReport& st) {
    bm = build_boundary_model(_m, opt_.feature_angle_deg);
    bk = std::make_unique<Kernel>(bm.surface);
    bk->set_patches(bm.surface_face_patch, bm.n_patches);
    report_.h = bm.h;
    st.counts = {{"mesh_boundary_patches", double(bm.n_patches)}, {"mesh_sharp_curves", double(bm.sharp_curves.size())}};
  });
  {
    // Mesh and tool at scales a million apart: the tool cannot be resolved by the cells, and the
    // intersections between their triangles lose every digit (CGAL's constructions overflow).
    const double tool_size = (tk->bbox_max() - tk->bbox_min()).norm();
    const double mesh_size = (bk->bbox_max() - bk->bbox_min()).norm();
    if (!(tool_size > 1e-6 * bm.h) || !(mesh_size > 1e-6 * tool_size))
    {
      char msg[200];
      std::snprintf(msg, sizeof msg, "the tool (size %.3g) and the mesh (size %.3g, cells %.3g) are more than a million times apart in scale",
                    tool_size / frame_.scale, mesh_size / frame_.scale, bm.h / frame_.scale);
      throw Error(msg);
    }
  }
  report_.quality_in = mesh_quality(_m);
  if (report_.quality_in.inverted > 0)
    report_.notice = std::to_string(report_.quality_in.inverted) + " input hexes are inverted or degenerate";

  // ---- stage 1: NAGES ----
  timed("nages", [&](StageReport& st) {
    nages_ = compute_nages(_m, bm, _tool, fg, *tk, *bk, opt_.nages_gap_close, opt_.nages_point_merge);
    report_.nages_gp = nages_.count(NagesKind::gp);
    report_.nages_ip = nages_.count(NagesKind::ip);
    report_.nages_ge = nages_.count(NagesKind::ge);
    report_.nages_il = nages_.count(NagesKind::il);
    report_.nages_f = nages_.count(NagesKind::f);
    st.counts = {{"gp", double(report_.nages_gp)}, {"ip", double(report_.nages_ip)}, {"ge", double(report_.nages_ge)},
                 {"il", double(report_.nages_il)}, {"f", double(report_.nages_f)}, {"gaps_closed", double(nages_.gaps_closed)},
                 {"spurs_pruned", double(nages_.spurs_pruned)}, {"points_merged", double(nages_.points_merged)}};
    double dev = 0;
    for (const auto& e : nages_.edges) dev = std::max(dev, e.spline_deviation);
    st.counts.emplace_back("spline_max_deviation_h", bm.h > 0 ? dev / bm.h : 0.0);
  });
  std::vector<CellHandle> region;  // the hexes of the changed region, once known
  auto finish = [&] {
    // validity inside the hexes, beyond the nine points of the scaled Jacobian: the changed
    // region only (every other hex is the input's own)
    {
      std::vector<HexValidity> hv(region.size());
      parallel_for(region.size(), [&](std::size_t i) { hv[i] = hex_validity(_m.cell_points(region[i])); });
      report_.validity.checked = region.size();
      for (const auto& v : hv) {
        report_.validity.twisted += !v.valid;
        report_.validity.undecided += v.undecided;
        report_.validity.min_sampled = std::min(report_.validity.min_sampled, v.min_sampled);
      }
    }
    report_.n_hex_out = _m.n_cells();
    report_.n_nodes_out = _m.n_vertices();
    std::vector<double> vals;
    std::vector<CellHandle> live;
    live.reserve(_m.n_cells());
    for (CellHandle c : _m.cells()) live.push_back(c);
    report_.quality = cells_quality(_m, live, [](VertexHandle, Vec3&) {}, &vals);
    report_.histogram = histogram(vals, 10, -1.0, 1.0);
    std::vector<int> idx(vals.size());
    for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = int(i);
    std::size_t k = std::min<std::size_t>(5, idx.size());
    std::partial_sort(idx.begin(), idx.begin() + k, idx.end(), [&](int a, int b) { return vals[a] < vals[b]; });
    for (std::size_t i = 0; i < k; ++i) {
      report_.worst_cells.push_back(idx[i]);
      report_.worst_values.push_back(vals[idx[i]]);
      report_.worst_centres.push_back(_m.cell_centroid(live[idx[i]]));
    }
    report_.seconds_total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_all).count();
    return std::cref(report_);
  };
  if (opt_.stop_after_nages) return finish();

  // ---- stage 3 (decided first): which hexes lie inside the tool ----
  auto inside = [&](const Vec3& p) { return tk->inside(p); };
  CellDeletionResult del = timed("classify", [&](StageReport& st) {
    // Node depth inside the tool (0, or infinite when deeper than the deletion depth), in
    // blocks of consecutive nodes (usually neighbours). Inside or not: the previous node's
    // answer holds when the segment between them meets no tool face (an exact test, and far
    // cheaper than a ray to infinity); any contact falls back to the exact inside test.
    std::vector<double> depth(_m.n_vertices(), 0.0);
    parallel_blocks(_m.n_vertices(), 256, [&](std::size_t b, std::size_t e) {
      const Vec3* prev = nullptr;
      bool prev_in = false;
      for (std::size_t v = b; v < e; ++v) {
        const Vec3& p = _m.point(VertexHandle(int(v)));
        bool in = false;
        if (!((p.array() < tk->bbox_min().array()).any() || (p.array() > tk->bbox_max().array()).any()))
          in = prev && !tk->do_intersect_segment(*prev, p) ? prev_in : tk->inside(p);
        prev = &p;
        prev_in = in;
        // only "deeper than the deletion depth" matters: a ball test, not a distance
        if (in) depth[v] = tk->within(p, opt_.delete_depth * bm.h) ? 0.0 : std::numeric_limits<double>::infinity();
      }
    });
    // A marked hex whose centre lies in material between two tool faces less than
    // thin_wall x h apart holds a thin wall (measured along the normal at the nearest tool
    // point, from the centre to the tool on the far side): it stays.
    const double wall = opt_.thin_wall * bm.h;
    auto thin = [&](CellHandle c) {
      if (!(wall > 0)) return false;
      const Vec3 g = _m.cell_centroid(c);
      if (tk->inside(g)) return false;
      const auto near = tk->closest(g);
      const Vec3 d = g - near.point;
      const double l = d.norm();
      if (!(l > 1e-9 * bm.h) || l >= wall) return false;
      return tk->do_intersect_segment(g, g + (wall - l) / l * d);
    };
    auto r = classify_cells(_m, depth, opt_.delete_depth * bm.h, thin);
    st.counts = {{"inside", double(r.n_inside)}, {"restored", double(r.n_restored)}, {"thin", double(r.n_thin)}};
    return r;
  });
  std::size_t n_removed = 0;
  for (auto r : del.remove) n_removed += r;
  if (_m.n_cells() > 0 && n_removed == _m.n_cells())
    throw Error("the tool swallows the whole mesh: all " + std::to_string(_m.n_cells()) + " hexes lie inside it");
  // A tool part (shell) inside the mesh that holds no mesh node removes nothing: its
  // material would stay in the hex around it. Such a void is refused, by place.
  if (auto where = void_shell(_m, _tool, *tk, *bk)) {
    ResultCheck chk = check_result(_m, *tk, {});  // names the hexes whose centroid it holds
    set_verdict(_m, chk);
    report_.valid = false;
    char b[200];
    const Vec3 g = frame_.to_world(*where);
    std::snprintf(b, sizeof b, "a part of the tool near (%.6g %.6g %.6g) lies inside the mesh between its nodes: "
                  "the hexes cannot resolve it (refine the mesh there)", g.x(), g.y(), g.z());
    report_.invalid_reason = chk.valid() ? "the cut could not reach a valid mesh: " + std::string(b)
                                         : report_.invalid_reason + " (" + b + ")";
    report_.unchanged = true;
    finish();
    if (opt_.throw_if_invalid) throw InvalidCutError(report_.invalid_reason);
    return report_;
  }
  CutSurface Q = build_cut_surface(_m, bm, del.remove, inside);
  if (Q.empty() && n_removed > 0) {
    // The hexes to go meet no hex that stays: whole components of the mesh lie inside the
    // tool. They go, and nothing else changes.
    const std::size_t n_before = _m.n_cells();
    delete_marked_cells(_m, del.remove);
    report_.notice = "the tool swallows " + std::to_string(n_removed) + " of the " + std::to_string(n_before) +
                     " hexes, whole parts of the mesh not connected to the rest; they are removed";
    ResultCheck chk = check_result(_m, *tk, {});
    set_verdict(_m, chk);
    finish();
    if (!report_.valid && opt_.throw_if_invalid) throw InvalidCutError(report_.invalid_reason);
    return report_;
  }
  if (Q.empty()) {
    // No hex goes. Unchanged is the right answer only if no hex holds tool material either (a
    // tool smaller than a hex, between its nodes, is a void the mesh cannot resolve).
    ResultCheck chk = check_result(_m, *tk, {});
    report_.unchanged = true;
    if (!chk.inside_tool.empty()) {
      set_verdict(_m, chk);
      report_.invalid_reason += " (the tool lies between the nodes of these hexes: refine the mesh there)";
      report_.notice = "the tool lies inside hexes without reaching their nodes";
    } else {
      const std::string before = report_.notice;  // e.g. inverted input hexes
      report_.notice = nages_.empty() ? "the tool misses the mesh; the mesh is unchanged"
                                      : "the tool only touches the mesh; the mesh is unchanged";
      if (!before.empty()) report_.notice += "; " + before;
    }
    finish();
    if (!report_.valid && opt_.throw_if_invalid) throw InvalidCutError(report_.invalid_reason);
    return report_;
  }

  // ---- stage 2: matching (points, edges, faces) ----
  MatchState S;
  const ToolMesh& normals = _tool;  // cut() updated its face normals
  auto patch_normal = [&](const Vec3& p, int patch) {
    auto c = tk->closest_on_patch(p, patch);
    if (c.face < 0) return Vec3(0, 0, 0);
    auto n = normals.normal(ToolMesh::FaceHandle(c.face));
    return Vec3(n[0], n[1], n[2]);
  };
  timed("match_points", [&](StageReport& st) {
    match_points(_m, bm, nages_, Q, del.remove, patch_normal, S, opt_.point_matching);
    st.counts = {{"matched", double(S.points_matched)}, {"points", double(nages_.points.size())}};
  });
  timed("match_edges", [&](StageReport& st) {
    PathFinder finder(weights_);
    match_edges(_m, bm, nages_, Q, finder, patch_normal, S, opt_.edge_matching);
    st.counts = {{"matched", double(S.edges_matched)}, {"failed", double(S.edges_failed)}, {"rounds", double(S.edge_rounds)}};
    // a curve without a path is left unmatched: said where, like the validity steps
    for (int e : S.failed_edges) {
      const Curve& C = nages_.edges[e].curve;
      report_.relaxed.push_back({"no_path", "curve", e, C.at(0.5 * C.length()), "no free path of mesh edges: neighbouring curves took its nodes"});
    }
  });
  if (opt_.on_debug) {
    char b[256];
    for (std::size_t p = 0; p < nages_.points.size(); ++p) {
      int n = S.point_node[p];
      Vec3 o = n >= 0 ? _m.point(Q.nodes[n]) : Vec3(0, 0, 0);
      std::snprintf(b, sizeof b, "point %zu kind %d at (%g %g %g) -> node %d at (%g %g %g)", p, int(nages_.points[p].kind),
                    nages_.points[p].p.x(), nages_.points[p].p.y(), nages_.points[p].p.z(), n, o.x(), o.y(), o.z());
      opt_.on_debug(b);
    }
    for (std::size_t e = 0; e < nages_.edges.size(); ++e) {
      std::snprintf(b, sizeof b, "edge %zu kind %d p0 %d p1 %d closed %d path", e, int(nages_.edges[e].kind), nages_.edges[e].p0,
                    nages_.edges[e].p1, int(nages_.edges[e].curve.closed()));
      std::string line = b;
      for (int n : S.edge_nodes[e]) {
        Vec3 o = _m.point(Q.nodes[n]);
        std::snprintf(b, sizeof b, " (%.4g %.4g %.4g)", o.x(), o.y(), o.z());
        line += b;
      }
      opt_.on_debug(line);
    }
  }
  QualityStats matched;
  timed("match_faces", [&](StageReport& st) {
    FaceMatcher fm(weights_);
    auto face_normal = [&](int f) {
      auto n = normals.normal(ToolMesh::FaceHandle(f));
      return Vec3(n[0], n[1], n[2]);
    };
    fm.match(_m, Q, nages_, *tk, fg.face_patch, face_normal, bm.h, S);
    st.counts = {{"regions", double(S.regions)}, {"quads", double(Q.quads.size())}};
    // what matching alone gives: the kept hexes at the cut with their cut nodes moved to the
    // matched positions, as without pillowing
    std::vector<unsigned char> at_cut(_m.n_vertices(), 0);
    for (VertexHandle v : Q.nodes) at_cut[v.idx()] = 1;
    std::vector<CellHandle> cells;
    for (CellHandle c : cells_at(_m, at_cut)) if (!del.remove[c.idx()]) cells.push_back(c);
    st.has_quality = true;
    st.quality_of = "kept hexes at the cut, nodes at their matched positions, no pillow";
    st.quality = cells_quality(_m, cells, [&](VertexHandle v, Vec3& p) {
      const int n = Q.node_index[v.idx()];
      if (n >= 0) p = S.target[n];
    });
    matched = st.quality;
  });

  // ---- stage 4: pillow, then delete ----
  const std::size_t nv_in = _m.n_vertices();
  const std::size_t nc_in = _m.n_cells_storage();
  PillowResult P = timed("pillow", [&](StageReport& st) {
    // the curves leaving a NAGES point, by their tangents at that end (narrow_junction())
    auto narrow = [&](int p) {
      std::vector<Vec3> dirs;
      for (const auto& e : nages_.edges) {
        if (e.curve.length() <= 0) continue;
        if (e.p0 == p) dirs.push_back(e.curve.tangent(0.0));
        if (e.p1 == p) dirs.push_back(-e.curve.tangent(e.curve.length()));
      }
      return narrow_junction(dirs, opt_.smoothing.target_min);
    };
    // Auto: pillow where matching alone is not good enough (measured on the public cases:
    // block_corner 0.677 min without the layer, 0.576 with it; the curved cuts invert without)
    PillowMode mode = opt_.pillow;
    if (mode == PillowMode::Auto)
      mode = matched.count > 0 && matched.inverted == 0 && matched.min >= opt_.pillow_skip_min ? PillowMode::Never
                                                                                                : PillowMode::Always;
    st.counts.emplace_back("pillowed", mode == PillowMode::Always ? 1.0 : 0.0);
    auto r = pillow(_m, bm, *bk, Q, S, del.remove, mode, opt_.smoothing_rings, narrow);
    mark_new_cells(_m, nc_in);
    mark_new_nodes(_m, nv_in);
    // Locality: input nodes farther than active_distance x h from the tool never move.
    const double far2 = std::pow(opt_.active_distance * bm.h, 2);
    std::size_t frozen = 0;
    std::vector<unsigned char> far(nv_in, 0);
    parallel_blocks(nv_in, 256, [&](std::size_t b, std::size_t e) {
      typename Kernel::Closest hint{Vec3::Zero(), -1, 0.0};
      for (std::size_t v = b; v < e; ++v) {
        if (!r.active[v]) continue;
        hint = tk->closest(_m.point(VertexHandle(int(v))), hint);
        far[v] = hint.sq_dist > far2;
      }
    });
    for (std::size_t v = 0; v < nv_in; ++v)
      if (far[v]) { r.active[v] = 0; ++frozen; }
    st.counts.emplace_back("frozen_far", double(frozen));
    st.counts.emplace_back("new_hexes", double(r.n_new_hexes));
    st.counts.emplace_back("new_nodes", double(r.n_new_nodes));
    std::vector<CellHandle> added;
    for (std::size_t c = nc_in; c < _m.n_cells_storage(); ++c) added.push_back(CellHandle(int(c)));
    st.has_quality = !added.empty();
    st.quality_of = "the new pillow hexes";
    st.quality = cells_quality(_m, added);
    return r;
  });
  timed("delete", [&](StageReport& st) {
    auto vmap = delete_marked_cells(_m, del.remove);
    std::vector<NodeConstraint> c(_m.n_vertices());
    std::vector<unsigned char> a(_m.n_vertices(), 0);
    for (std::size_t v = 0; v < vmap.size(); ++v)
      if (vmap[v] >= 0) { c[vmap[v]] = P.constraint[v]; a[vmap[v]] = P.active[v]; }
    P.constraint.swap(c);
    P.active.swap(a);
    st.counts = {{"deleted", double(n_removed)}};
    region = cells_at(_m, P.active);
    st.has_quality = true;
    st.quality_of = "hexes of the changed region (a node that may move in smoothing)";
    st.quality = cells_quality(_m, region);
  });

  // a hex's nodes with their constraints and positions, for the debug lines below
  auto debug_nodes = [&](CellHandle _c) {
    static const char* kinds[] = {"free", "fixed", "tool_patch", "tool_curve", "mesh_patch", "mesh_curve", "near_boundary",
                                  "near_tool_curve", "near_point"};
    std::string line;
    for (VertexHandle v : _m.cell_vertices(_c)) {
      const auto& k = P.constraint[v.idx()];
      char b[160];
      std::snprintf(b, sizeof b, " [%d %s %d (%.4g %.4g %.4g)]", v.idx(), kinds[k.kind], k.id, _m.point(v).x(), _m.point(v).y(),
                    _m.point(v).z());
      line += b;
    }
    return line;
  };

  // ---- stage 4b: pillow the hexes left with three nodes on one curve ----
  if (opt_.pillow_corners)
    timed("pillow_corners", [&](StageReport& st) {
      auto project = [&](const NodeConstraint& _k, const Vec3& _p) -> Vec3 {
        if (_k.kind == NodeConstraint::ToolPatch) return _k.id >= 0 ? tk->closest_on_patch(_p, _k.id).point : tk->closest(_p).point;
        if (_k.kind == NodeConstraint::MeshPatch) return bk->closest_on_patch(_p, _k.id).point;
        if (_k.kind == NodeConstraint::ToolCurve) return nages_.edges[_k.id].curve.project(_p).point;
        return _p;
      };
      auto patch_at = [&](const Vec3& _p) {
        auto c = tk->closest(_p);
        return c.face >= 0 ? fg.face_patch[c.face] : -1;
      };
      const std::size_t nc0 = _m.n_cells();
      const std::size_t nv0 = _m.n_vertices();
      auto r = pillow_curve_corners(_m, nages_, P.constraint, P.active, project, patch_at);
      if (r.n_shrink) {
        // after the compaction: the kept hexes, the new layer, then the pillowed hexes (each
        // the same input hex, shrunk: changed, not new); the twins are new nodes
        mark_new_cells(_m, nc0 - r.n_shrink, nc0 - r.n_shrink + r.n_new_hexes);
        auto on = _m.template find_vertex_property<int>("hexcut_origin_node");
        if (on.is_valid())
          for (std::size_t v = nv0; v < r.vmap.size(); ++v)
            if (r.vmap[v] >= 0) _m.property(on)[std::size_t(r.vmap[v])] = -1;
      }
      st.counts = {{"shrink_hexes", double(r.n_shrink)}, {"new_hexes", double(r.n_new_hexes)},
                   {"new_nodes", double(r.n_new_nodes)}, {"skipped", double(r.n_skipped)}};
      if (r.n_shrink) {
        region = cells_at(_m, P.active);
        std::vector<CellHandle> added;
        for (std::size_t c = nc0 - r.n_shrink; c < _m.n_cells_storage(); ++c) added.push_back(CellHandle(int(c)));
        st.has_quality = !added.empty();
        st.quality_of = "the pillowed hexes and their new layer";
        st.quality = cells_quality(_m, added);
        if (opt_.on_debug)
          for (CellHandle c : added) {
            double q = Quality::evaluate(_m.cell_points(c));
            if (q < 0.05) {
              std::string line = "corner pillow hex " + std::to_string(c.idx()) + " sj " + std::to_string(q) +
                                 (c.idx() >= int(_m.n_cells_storage() - r.n_shrink) ? " (shrunk S hex)" : " (layer)");
              opt_.on_debug(line + debug_nodes(c));
            }
          }
      }
    });

  // ---- stage 5: constrained smoothing of the changed region ----
  timed("smooth", [&](StageReport& st) {
    // Two strategies from the same start, the better result kept (fewer hexes inverted,
    // twisted or inside the tool, then the higher minimum): max-min moves alone, which keep
    // every valid hex valid but stall where an inverted hex needs a neighbour to give a
    // little; and untangling first (a move may trade one hex for two), then the max-min
    // moves. Neither is better on every cut.
    const std::vector<Vec3> start_points = _m.points();
    const std::vector<NodeConstraint> start_constraint = P.constraint;
    auto smooth_with = [&](bool _untangle_first, std::size_t& _untangled) {
      ConstrainedSmootherT<Mesh, Kernel, Kernel, Quality> sm(_m, bm, nages_, *tk, *bk, P.constraint, P.active, opt_.smoothing);
      _untangled = _untangle_first ? sm.untangle(opt_.smoothing, opt_.smoothing.untangle_target, opt_.smoothing.untangle_sweeps) : 0;
      return sm.run(opt_.smoothing);
    };
    std::size_t untangled = 0;
    auto r = smooth_with(false, untangled);
    if (opt_.smoothing.untangle_sweeps > 0) {
      // judged as the result is: hexes inverted, twisted or inside the tool, then the minimum
      auto score = [&] { return std::make_pair(check_result(_m, *tk, region).bad_cells().size(), cells_quality(_m, region).min); };
      const auto plain = score();
      const std::vector<Vec3> plain_points = _m.points();
      std::vector<NodeConstraint> plain_constraint = P.constraint;
      for (VertexHandle v : _m.vertices()) _m.set_point(v, start_points[v.idx()]);
      P.constraint = start_constraint;
      std::size_t u = 0;
      auto r2 = smooth_with(true, u);
      const auto other = score();
      const bool better = other.first < plain.first || (other.first == plain.first && other.second > plain.second);
      st.counts.emplace_back("untangle_first", better ? 1.0 : 0.0);
      if (better) { r = r2; untangled = u; }
      else {
        for (VertexHandle v : _m.vertices()) _m.set_point(v, plain_points[v.idx()]);
        P.constraint.swap(plain_constraint);
      }
    }
    st.counts.insert(st.counts.end(), {{"active_nodes", double(r.n_active)}, {"sweeps", double(r.sweeps)}, {"moves", double(r.moves)},
                                       {"untangle_moves", double(untangled)}, {"min_before", r.min_before}, {"min_after", r.min_after}});
    st.has_quality = true;
    st.quality_of = "hexes of the changed region";
    st.quality = cells_quality(_m, region);
  });

  // ---- validity first: check, relax where needed, and say what was given up ----
  timed("relax", [&](StageReport& st) {
    ResultCheck chk = check_result(_m, *tk, region, opt_.relax.acceptable_sj);
    st.counts = {{"bad_before", double(chk.bad_cells().size())}, {"poor_before", double(chk.poor.size())}};
    if (opt_.on_debug) {
      for (CellHandle c : chk.bad_cells())
        opt_.on_debug("bad hex " + std::to_string(c.idx()) + " sj " + std::to_string(Quality::evaluate(_m.cell_points(c))) + ":" +
                      debug_nodes(c));
    }
    if (!chk.inverted.empty() || !chk.twisted.empty() || !chk.poor.empty()) {
      RelaxationT<Mesh, Kernel, Kernel, Quality> rx(_m, bm, nages_, *tk, *bk, P.constraint, P.active);
      chk = rx.run(std::move(chk), region, opt_.relax, opt_.smoothing, report_.relaxed);
    }
    st.counts.emplace_back("relaxed", double(report_.relaxed.size()));
    st.counts.emplace_back("bad_after", double(chk.bad_cells().size()));
    st.counts.emplace_back("poor_after", double(chk.poor.size()));
    set_verdict(_m, chk);
  });
  final_constraint_ = P.constraint;
  finish();
  if (!report_.valid && opt_.throw_if_invalid) throw InvalidCutError(report_.invalid_reason);
  return report_;
}

}  // namespace hexcut
