#pragma once
/// \file CutContext.hh
/// The state of one cut, shared by its stages: the mesh and the tool (in the cut's frame), the
/// options and policies, the boundary model and the two kernels, h, the NAGES, the cut surface,
/// what matching decided, and the per-node state the later stages read (scoped properties of
/// the mesh, so they follow pillowing and deletion). Every stage (Cut/internal/*Stage.hh) takes
/// the context by reference and writes its counts and times into the report through timed().
#include <hexcut/Core/Memory.hh>
#include <hexcut/Core/Parallel.hh>
#include <hexcut/Core/ScopedProperty.hh>
#include <hexcut/Cut/internal/BoundaryModel.hh>
#include <hexcut/Cut/internal/CellDeletion.hh>
#include <hexcut/Cut/CutOptions.hh>
#include <hexcut/Cut/CutReport.hh>
#include <hexcut/Cut/internal/CutSurface.hh>
#include <hexcut/Cut/internal/Matching.hh>
#include <hexcut/Cut/internal/Nages.hh>
#include <hexcut/Cut/internal/WorkAccount.hh>
#include <hexcut/Quality/QualityStats.hh>
#include <hexcut/Tool/FeatureGraph.hh>
#include <hexcut/Tool/ToolMesh.hh>
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

namespace hexcut {

/// The frame the cut computes in: p -> (p - centre) * scale, with scale the power of two that
/// brings the largest side of the box around mesh and tool into [0.5, 1), and centre (for a
/// model far from the origin) that box's middle on a coarse binary grid. Both steps are exact,
/// so the frame holds the input's own geometry; results do not depend on the model's units or
/// place, and no construction meets a huge or tiny coordinate.
struct CutFrame {
  Vec3 centre = Vec3::Zero();
  double scale = 1.0;
  Vec3 to_frame(const Vec3& _p) const { return (_p - centre) * scale; }
  Vec3 to_world(const Vec3& _p) const { return _p / scale + centre; }
};

template <class Mesh, class Traits>
struct CutContextT {
  using Kernel = typename Traits::template Kernel<ToolMesh>;
  using Weights = typename Traits::Weights;
  using PathFinder = typename Traits::template PathFinder<Weights>;
  using FaceMatcher = typename Traits::template FaceMatcher<Weights>;
  using Quality = typename Traits::Quality;

  CutContextT(Mesh& _m, const ToolMesh& _tool, const CutOptions& _o, const Weights& _w, CutReport& _r, Nages& _n,
              const CutFrame& _f)
      : mesh(_m), tool(_tool), options(_o), weights(_w), report(_r), nages(_n), frame(_f) {}

  // ---- inputs ----
  Mesh& mesh;
  const ToolMesh& tool;  ///< in the frame, face normals current
  const CutOptions& options;
  const Weights& weights;
  CutReport& report;
  Nages& nages;
  const CutFrame& frame;
  const std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
  /// CutOptions::work_per_node times the nodes the smoothing may move, less what the
  /// smoothing and the relaxation spent; SIZE_MAX when unbounded
  WorkAccount work;

  // ---- setup ----
  FeatureGraph features;                   ///< the tool's patches, sharp curves and corners
  std::unique_ptr<Kernel> tool_kernel;     ///< queries on the tool (patches set)
  std::unique_ptr<Kernel> boundary_kernel; ///< queries on the input's boundary (its patches set)
  BoundaryModelT<Mesh> boundary;           ///< the input's boundary: patches, sharp curves, h
  const std::vector<unsigned char>& removed() const { return remove->values(); }
  const Kernel& tk() const { return *tool_kernel; }
  const Kernel& bk() const { return *boundary_kernel; }
  double h() const { return boundary.h; }

  // ---- classification and matching ----
  CellDeletionResult deletion;  ///< the classification's counts (its flags move to `remove`)
  /// per hex: 1 = inside the tool, deleted after pillowing (0 for the hexes pillowing adds)
  std::optional<ScopedCellPropertyT<unsigned char, Mesh>> remove;
  std::size_t n_removed = 0;
  /// every hex goes, yet material outside the tool remains, thinner than the cells: the
  /// node farthest outside and its distance to the tool (x h)
  std::optional<std::pair<Vec3, double>> unresolved_leftover;
  CutSurface surface;           ///< Q: the quads between kept and deleted hexes
  MatchState match;             ///< where each Q node goes, and what it is bound to
  QualityStats matched;         ///< scaled Jacobian of the kept hexes at the cut, nodes matched, no pillow
  double matched_min_score = 2.0;  ///< their least score (the pillow decision)

  // ---- from pillowing on ----
  std::size_t nv_before_pillow = 0, nc_before_pillow = 0;
  /// per node: what it is bound to, and whether smoothing may move it
  std::optional<ScopedVertexPropertyT<NodeConstraint, Mesh>> constraint;
  std::optional<ScopedVertexPropertyT<unsigned char, Mesh>> active;
  std::vector<CellHandle> region;  ///< the hexes of the changed region, once known

  /// The tool's outward unit normal of face `_f` (in the frame).
  Vec3 tool_normal(int _f) const {
    const auto n = tool.normal(ToolMesh::FaceHandle(_f));
    return Vec3(n[0], n[1], n[2]);
  }
  /// The tool's outward unit normal on `_patch` nearest to p.
  Vec3 patch_normal(const Vec3& _p, int _patch) const {
    const auto c = tk().closest_on_patch(_p, _patch);
    return c.face < 0 ? Vec3(0, 0, 0) : tool_normal(c.face);
  }

  /// Runs one stage: announces it, times it and records its peak memory in the report.
  template <class F>
  auto timed(const std::string& _name, F&& _f) {
    if (options.on_stage) options.on_stage(_name);
    const auto t0 = std::chrono::steady_clock::now();
    StageReport& st = report.stage(_name);
    auto done = [&] {
      st.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      st.peak_rss_mb = double(peak_rss_bytes()) / 1e6;
    };
    if constexpr (std::is_void_v<decltype(_f(st))>) {
      _f(st);
      done();
    } else {
      auto r = _f(st);
      done();
      return r;
    }
  }
  bool debugging() const { return bool(options.on_debug); }
  void debug(const std::string& _line) const { if (options.on_debug) options.on_debug(_line); }

  // ---- quality, as the report states it (scaled Jacobian) and as the cut optimises it (scores) ----
  /// The values of a metric (the scaled Jacobian unless told) on some hexes, in parallel, with
  /// an optional override of node positions (`_at(v, p)` may replace p).
  template <class Metric = ScaledJacobian, class At>
  std::vector<double> cell_values(const std::vector<CellHandle>& _cells, At&& _at) const {
    std::vector<double> v(_cells.size());
    parallel_for(_cells.size(), [&](std::size_t i) {
      auto p = mesh.cell_points(_cells[i]);
      const auto& cv = mesh.cell_vertices(_cells[i]);
      for (int k = 0; k < 8; ++k) _at(cv[k], p[k]);
      v[i] = Metric::evaluate(p);
    });
    return v;
  }
  std::vector<double> cell_values(const std::vector<CellHandle>& _cells) const {
    return cell_values(_cells, [](VertexHandle, Vec3&) {});
  }
  /// Scaled Jacobian statistics of some hexes (what the report states).
  QualityStats cells_quality(const std::vector<CellHandle>& _cells) const { return quality_stats_from_values(cell_values(_cells)); }
  /// The live hexes with a node among the flagged ones (the region a stage changed), each once.
  std::vector<CellHandle> cells_at(const std::vector<unsigned char>& _flag) const {
    std::vector<unsigned char> seen(mesh.n_cells_storage(), 0);
    std::vector<CellHandle> out;
    for (std::size_t v = 0; v < _flag.size() && v < mesh.n_vertices(); ++v)
      if (_flag[v])
        for (CellHandle c : mesh.vertex_cells(VertexHandle(int(v))))
          if (!seen[c.idx()]) { seen[c.idx()] = 1; out.push_back(c); }
    return out;
  }
  std::vector<CellHandle> live_cells() const {
    std::vector<CellHandle> cells;
    cells.reserve(mesh.n_cells());
    for (CellHandle c : mesh.cells()) cells.push_back(c);
    return cells;
  }
};

}  // namespace hexcut
