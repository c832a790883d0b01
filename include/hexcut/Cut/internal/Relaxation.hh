#pragma once
/// \file Relaxation.hh
/// Validity first: when the full method leaves an inverted or twisted hex, the cut degrades
/// around it, one readable step at a time, until the mesh is valid:
///  1. `widen`: the nodes within `widen_rings` edges of a bad hex may move (also those frozen
///     for locality) and the region is smoothed again;
///  2. `loosen`: the nodes of the bad hexes (and their neighbours) bound to a NAGES point or
///     curve may leave it by a fraction of h, on the surface that carries it (within that the
///     feature still counts as matched; SmoothingOptions' near_curve_tol, near_point_tol);
///  3. `unmatch_curve`: the bad hexes' nodes bound to a NAGES point or curve slide on the tool
///     surface instead (the feature is left locally unmatched; the surface still is);
///  4. `unmatch_face`: those nodes and their neighbours are freed from the tool and from the
///     input boundary (the surface is left locally unmatched);
/// each step followed by smoothing, which untangles first (an inverted hex scores below any
/// valid one). Every relaxed entity is listed with its kind, id, position and reason, so a user
/// sees exactly where the result is not exact. Mesh corners never move.
#include <hexcut/Cut/CutReport.hh>
#include <hexcut/Cut/internal/EdgeRings.hh>
#include <hexcut/Cut/internal/ResultCheck.hh>
#include <hexcut/Cut/internal/Smoothing.hh>
#include <hexcut/Cut/internal/WorkAccount.hh>
#include <optional>
#include <string>

namespace hexcut {

struct RelaxOptions {
  /// Rings of edges around a bad hex that a relaxation step may move: one ring lets the hex's
  /// own nodes move against fixed neighbours; two give the neighbours room to follow.
  int widen_rings = 2;
  /// Hexes scoring below this (valid but poor; a score, QualityMetric.hh) get the `widen` and
  /// `loosen` steps too, never an unmatching one. Unset: the metric's acceptable() (0.2 for the
  /// scaled Jacobian, the paper's line between bad and acceptable elements).
  std::optional<double> acceptable;
  bool enabled = true;
  /// Sweeps of the untangling descent (ConstrainedSmootherT::untangle) before each step's
  /// smoothing, on the corner values below the acceptable score (0: none).
  int untangle_sweeps = 30;
  /// Work bound of each step's smoothing: this many hex evaluations per (free node, hex of it)
  /// pair (the smoothing of a whole cut spends some tens), so a step that cannot succeed ends in
  /// a time that follows the region it repairs, not the whole mesh or the clock.
  std::size_t evaluations_per_hex = 200;
  template <class Quality>
  double acceptable_score_for() const { return acceptable ? *acceptable : acceptable_score<Quality>(); }
};

template <class Mesh, class ToolKernel, class BKernel, class Quality = ScaledJacobian>
class RelaxationT {
public:
  RelaxationT(Mesh& _m, const BoundaryModelT<Mesh>& _bm, const Nages& _N, const ToolKernel& _tk, const BKernel& _bk,
              std::vector<NodeConstraint>& _c, std::vector<unsigned char>& _active)
      : m_(_m), bm_(_bm), N_(_N), tk_(_tk), bk_(_bk), c_(_c), active_(_active) {}

  /// Runs the steps while `_check` finds inverted or twisted hexes. `_region` (the hexes whose
  /// twist is checked) grows by the hexes the steps touch. Returns the final check.
  /// `_work`: the cut's work account (CutContext::work), spent by each step's
  /// smoothing; the steps end when it is gone.
  ResultCheck run(ResultCheck _check, std::vector<CellHandle>& _region, const RelaxOptions& _o,
                  const SmoothingOptions& _so, std::vector<RelaxedEntity>& _log, WorkAccount* _work = nullptr) {
    static const char* steps[] = {"widen", "loosen", "unmatch_curve", "unmatch_face"};
    for (const char* step : steps) {
      const std::string st(step);
      std::vector<CellHandle> bad(_check.inverted);
      bad.insert(bad.end(), _check.twisted.begin(), _check.twisted.end());
      const bool widen = st == "widen";
      // poor hexes get the steps that keep every feature within its tolerance (widen, loosen)
      const bool for_poor = widen || st == "loosen";
      const bool poor_only = bad.empty();
      if (for_poor) bad.insert(bad.end(), _check.poor.begin(), _check.poor.end());
      if (bad.empty() || !_o.enabled || (_work && _work->exhausted())) break;
      // per cell: 0 fine, 1 inverted, 2 twisted, 3 poor (the reason logged for its nodes)
      std::vector<unsigned char> is_bad(m_.n_cells_storage(), 0);
      for (CellHandle c : _check.inverted) is_bad[c.idx()] = 1;
      for (CellHandle c : _check.twisted) is_bad[c.idx()] = 2;
      if (for_poor) for (CellHandle c : _check.poor) is_bad[c.idx()] = 3;
      auto reason = [&](VertexHandle v) {
        static const char* why[] = {"", "inverted hex", "twisted hex", "poor hex"};
        int r = 0;
        for (CellHandle c : m_.vertex_cells(v))
          if (is_bad[c.idx()] && (r == 0 || is_bad[c.idx()] < r)) r = is_bad[c.idx()];
        return std::string(why[r]);
      };
      // the nodes of the bad hexes, then rings around them
      std::vector<VertexHandle> seeds;
      for (CellHandle c : bad) seeds.insert(seeds.end(), m_.cell_vertices(c).begin(), m_.cell_vertices(c).end());
      const std::vector<int> ring = edge_rings(m_, seeds, _o.widen_rings);
      std::vector<unsigned char> local(m_.n_vertices(), 0);
      for (std::size_t v = 0; v < ring.size(); ++v) {
        if (ring[v] < 0) continue;
        local[v] = 1;
        active_[v] = 1;
        NodeConstraint& c = c_[v];
        const bool corner = c.kind == NodeConstraint::Fixed && c.id < 0;
        if (corner) continue;
        if (st == "loosen" && ring[v] <= 1) {
          if ((c.kind == NodeConstraint::Fixed && c.id >= 0) || c.kind == NodeConstraint::ToolCurve) {
            if (ring[v] == 0)
              _log.push_back({st, c.kind == NodeConstraint::Fixed ? "point" : "curve", c.id, m_.point(VertexHandle(int(v))),
                              reason(VertexHandle(int(v)))});
            c.kind = c.kind == NodeConstraint::Fixed ? NodeConstraint::NearPoint : NodeConstraint::NearToolCurve;
          }
        } else if (st == "unmatch_curve" && ring[v] == 0) {
          if (c.kind == NodeConstraint::Fixed || c.kind == NodeConstraint::ToolCurve ||
              c.kind == NodeConstraint::NearPoint || c.kind == NodeConstraint::NearToolCurve) {
            const bool pt = c.kind == NodeConstraint::Fixed || c.kind == NodeConstraint::NearPoint;
            _log.push_back({st, pt ? "point" : "curve", c.id, m_.point(VertexHandle(int(v))),
                            reason(VertexHandle(int(v)))});
            c = NodeConstraint{NodeConstraint::ToolPatch, -1, 0};
          }
        } else if (st == "unmatch_face" && ring[v] <= 1) {
          if (c.kind != NodeConstraint::Free) {
            const bool tool = c.kind == NodeConstraint::ToolPatch || c.kind == NodeConstraint::ToolCurve ||
                              c.kind == NodeConstraint::Fixed || c.kind == NodeConstraint::NearToolCurve ||
                              c.kind == NodeConstraint::NearPoint;
            if (ring[v] == 0)
              _log.push_back({st, tool ? "face" : "boundary", c.id, m_.point(VertexHandle(int(v))), reason(VertexHandle(int(v)))});
            c = NodeConstraint{};
          }
        }
      }
      if (widen)
        _log.push_back({st, "region", -1, m_.cell_centroid(bad[0]), std::to_string(bad.size()) + " bad hexes"});
      // smooth the local nodes only; add their hexes to the region whose twist is checked
      std::vector<unsigned char> seen(m_.n_cells_storage(), 0);
      for (CellHandle c : _region) if (c.idx() < int(seen.size())) seen[c.idx()] = 1;
      for (std::size_t v = 0; v < local.size(); ++v)
        if (local[v])
          for (CellHandle c : m_.vertex_cells(VertexHandle(int(v))))
            if (!seen[c.idx()]) { seen[c.idx()] = 1; _region.push_back(c); }
      SmoothingOptions so = _so;
      so.target_min = 1.0;  // optimise every local node, not only those below the usual target
      so.optimize_below = 1.0;
      so.strict_validity = true;  // see twisted hexes too
      std::size_t n_local_hexes = 0;
      for (std::size_t v = 0; v < local.size(); ++v) if (local[v]) n_local_hexes += m_.vertex_cells(VertexHandle(int(v))).size();
      so.max_evaluations = _o.evaluations_per_hex * std::max<std::size_t>(n_local_hexes, 8);
      if (_work && so.max_evaluations) so.max_evaluations = _work->bound(so.max_evaluations);
      // untangle first (it may trade one hex for two), and if that leaves more hexes unusable
      // than the step found, the step again from the same start with max-min moves only,
      // which never make a valid hex invalid
      const std::size_t bad_before = _check.bad_cells().size();
      const double acceptable = _o.template acceptable_score_for<Quality>();
      const std::vector<Vec3> start_points = m_.points();
      const std::vector<NodeConstraint> start_constraint = c_;
      const ResultCheck start_check = _check;
      const std::size_t log_before = _log.size();
      auto region_min = [&] {
        double q = 2.0;  // above every score
        for (CellHandle c : _region) if (!m_.is_deleted(c)) q = std::min(q, hex_score<Quality>(m_.cell_points(c)));
        return q;
      };
      const double min_before = poor_only ? region_min() : 0.0;
      auto restore = [&] {
        for (VertexHandle v : m_.vertices()) m_.set_point(v, start_points[v.idx()]);
        c_ = start_constraint;
      };
      // Only the hexes of the local nodes can have changed: their twist is proven again, the
      // rest of the region keeps the verdict it had (a twisted hex elsewhere stays twisted).
      std::vector<CellHandle> local_cells;
      std::vector<unsigned char> in_local(m_.n_cells_storage(), 0);
      for (std::size_t v = 0; v < local.size(); ++v)
        if (local[v])
          for (CellHandle c : m_.vertex_cells(VertexHandle(int(v))))
            if (!in_local[c.idx()]) { in_local[c.idx()] = 1; local_cells.push_back(c); }
      std::vector<CellHandle> twisted_elsewhere;
      for (CellHandle c : _check.twisted) if (!in_local[c.idx()]) twisted_elsewhere.push_back(c);
      auto smooth = [&](bool _untangle) {
        ConstrainedSmootherT<Mesh, ToolKernel, BKernel, Quality> sm(m_, bm_, N_, tk_, bk_, c_, local, so);
        if (_untangle) sm.untangle(so, acceptable, _o.untangle_sweeps);
        const SmoothingResult res = sm.run(so);
        evaluations_ += res.evaluations;
        if (_work) _work->spend(res.evaluations);
        ResultCheck r = check_result<Quality>(m_, tk_, local_cells, acceptable);
        r.twisted.insert(r.twisted.end(), twisted_elsewhere.begin(), twisted_elsewhere.end());
        return r;
      };
      _check = smooth(_o.untangle_sweeps > 0);
      if (_o.untangle_sweeps > 0 && _check.bad_cells().size() > bad_before) {
        restore();
        _check = smooth(false);
      }
      // a step taken for poor hexes alone is kept only if it raised the worst of them
      if (poor_only && !(_check.bad_cells().empty() && region_min() > min_before)) {
        restore();
        _check = start_check;
        _log.resize(log_before);
      }
    }
    return _check;
  }

  /// hex evaluations the steps' smoothings spent
  std::size_t evaluations() const { return evaluations_; }

private:
  std::size_t evaluations_ = 0;
  Mesh& m_;
  const BoundaryModelT<Mesh>& bm_;
  const Nages& N_;
  const ToolKernel& tk_;
  const BKernel& bk_;
  std::vector<NodeConstraint>& c_;
  std::vector<unsigned char>& active_;
};

}  // namespace hexcut
