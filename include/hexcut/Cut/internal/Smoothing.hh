#pragma once
/// \file Smoothing.hh
/// Stage 5: constrained smoothing and quality optimisation of the region the cut changed.
/// Each active node moves only along what it is bound to (fixed at NAGES points and mesh
/// corners, sliding along its curve, on its tool patch or input boundary patch, free inside).
/// A move is accepted only if the worst score (the quality metric's value on a common scale,
/// QualityMetric.hh; for the scaled Jacobian the value itself) of the node's hexes does not drop, so the
/// mesh minimum never decreases and an inverted hex can only get better. First a smart
/// Laplacian, then a pattern search that maximises the local minimum (untangling included).
/// Nodes outside the active region are never written, so they keep their exact coordinates.
#include <hexcut/Core/Parallel.hh>
#include <hexcut/Cut/internal/BoundaryModel.hh>
#include <hexcut/Cut/internal/Nages.hh>
#include <hexcut/Quality/JacobianGradient.hh>
#include <hexcut/Quality/QualityMetric.hh>
#include <hexcut/Quality/Validity.hh>
#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <type_traits>

namespace hexcut {

/// Quality thresholds here are scores (QualityMetric.hh): 1 best, negative inverted.
struct SmoothingOptions {
  int max_sweeps = 40;
  /// Nodes whose local minimum (the least score of their hexes) is below this get Newton steps
  /// on the soft minimum of their hexes' frames (every node that can still gain, not only the
  /// poor ones: a hex above the smoother's target may still be lifted, and its neighbours with it).
  double optimize_below = 0.95;
  int newton_steps = 4;       ///< per node and sweep, while each is accepted
  /// Sharpness of the soft minimum, exp(-k q) summed over the frames: at 16 a frame 0.05 above
  /// the worst weighs half as much, so the step serves the worst frames and not only the worst one.
  double softmin_k = 16.0;
  double target_min = 0.6;   ///< the pattern search (the fallback of the Newton steps) runs on nodes whose local minimum is below this
  double max_seconds = 20.0;
  double average_floor = 0.5; ///< hexes above max(this, the region's minimum) may trade minimum for average
  double min_gain = 1e-4;     ///< a sweep that lifts the region's minimum by less than this ...
  double mean_gain = 2e-4;    ///< ... and its mean by less than this ends the smoothing
  /// A node never ends farther than this (x h) from where the smoothing found it: shape repair
  /// needs a cell or two at most, and a node carried farther has run away (a hex that gets
  /// better only by growing without bound, as a sliver next to inverted neighbours can).
  double max_travel = 2.0;
  /// Judge hexes also by det J sampled inside them (slower; the validity fallback uses it on
  /// the few hexes it repairs, where a twisted hex must be seen).
  bool strict_validity = false;
  /// Work bound: the sweeps stop once this many hex evaluations were spent (0: none). The
  /// relaxation sets it in proportion to the hexes it repairs, so a step that cannot succeed
  /// ends in a time that follows the changed region, whatever the machine (evaluations, not
  /// seconds, so the result does not depend on the machine's speed or load).
  std::size_t max_evaluations = 0;
  /// Before the max-min moves: sweeps of untangle() on corner values below untangle_target.
  int untangle_sweeps = 30;
  double untangle_target = 0.2;
  /// How far (x h) a node bound near a feature may leave it: a NearBoundary node its sharp
  /// input curve, a loosened curve node its curve, a loosened point node its point. Within these
  /// the feature still counts as matched: they are the tolerances of an exact cut (0.1 h for
  /// surfaces and curves, 0.05 h for points) less a fifth, the margin for the chord between
  /// two nodes.
  double near_boundary_tol = 0.08;
  double near_curve_tol = 0.08;
  double near_point_tol = 0.04;
};

struct SmoothingResult {
  int sweeps = 0;
  std::size_t n_active = 0, moves = 0;
  double min_before = 0, min_after = 0;
  std::size_t evaluations = 0;  ///< hex evaluations of the accept tests
  bool out_of_budget = false;   ///< stopped by SmoothingOptions::max_evaluations
};

template <class Mesh, class ToolKernel, class BKernel, class Quality = ScaledJacobian>
class ConstrainedSmootherT {
public:
  ConstrainedSmootherT(Mesh& _m, const BoundaryModelT<Mesh>& _bm, const Nages& _N, const ToolKernel& _tk, const BKernel& _bk,
                       std::vector<NodeConstraint>& _c, const std::vector<unsigned char>& _active,
                       const SmoothingOptions& _o = {})
      : m_(_m), bm_(_bm), N_(_N), tk_(_tk), bk_(_bk), c_(_c), active_(_active),
        near_boundary_tol(_o.near_boundary_tol), near_curve_tol(_o.near_curve_tol), near_point_tol(_o.near_point_tol) {}

  /// SmoothingOptions' tolerances, fixed at construction (project() is called without options).
  const double near_boundary_tol, near_curve_tol, near_point_tol;

  /// Puts p on node v's entity (and updates the curve parameter hint in `_c`). On a patch the
  /// search starts from the node's current point (a few times cheaper than a cold query);
  /// `*_face` gets the face of the answer, to be kept with the point if the move is accepted.
  Vec3 project(int _v, const Vec3& _p, NodeConstraint& _c, int* _face = nullptr) const {
    const double win = 3.0 * bm_.h;
    auto on_patch = [&](const auto& _k) {
      typename std::decay_t<decltype(_k)>::Closest hint{m_.point(VertexHandle(_v)), hint_face_[_v], 0.0};
      auto r = _k.closest_on_patch(_p, _c.id, hint);
      if (_face) *_face = r.face;
      return r.point;
    };
    switch (_c.kind) {
      case NodeConstraint::Free: return _p;
      case NodeConstraint::Fixed: return m_.point(VertexHandle(_v));
      case NodeConstraint::ToolPatch: return _c.id >= 0 ? on_patch(tk_) : tk_.closest(_p).point;
      case NodeConstraint::MeshPatch: return on_patch(bk_);
      case NodeConstraint::NearBoundary: {
        // within a tube around its sharp curve, so the faces on both sides stay near their patches
        const double tol = near_boundary_tol * bm_.h;
        auto pr = bm_.sharp_curves[_c.id].project_near(_p, _c.s, win);
        _c.s = pr.s;
        Vec3 q = pr.point;
        Vec3 d = _p - q;
        double l = d.norm();
        return l <= tol ? _p : Vec3(q + (tol / l) * d);
      }
      case NodeConstraint::NearToolCurve: {
        // on the curve's surface, within a tube around the curve
        const NagesEdge& E = N_.edges[_c.id];
        auto onto = [&](const Vec3& x) {
          return E.kind == NagesKind::il && E.mesh_patch >= 0 ? bk_.closest_on_patch(x, E.mesh_patch).point : tk_.closest(x).point;
        };
        const double tol = near_curve_tol * bm_.h;
        Vec3 q = onto(_p);
        auto pr = E.curve.project_near(q, _c.s, win);
        _c.s = pr.s;
        Vec3 d = q - pr.point;
        double l = d.norm();
        return l <= tol ? q : onto(Vec3(pr.point + (tol / l) * d));
      }
      case NodeConstraint::NearPoint: {
        const NagesPoint& P = N_.points[_c.id];
        auto onto = [&](const Vec3& x) { return P.kind == NagesKind::gp ? tk_.closest(x).point : bk_.closest(x).point; };
        const double tol = near_point_tol * bm_.h;
        Vec3 q = onto(_p);
        Vec3 d = q - P.p;
        double l = d.norm();
        return l <= tol ? q : onto(Vec3(P.p + (tol / l) * d));
      }
      case NodeConstraint::ToolCurve: {
        auto pr = N_.edges[_c.id].curve.project_near(_p, _c.s, win);
        _c.s = pr.s;
        return pr.point;
      }
      case NodeConstraint::MeshCurve: {
        auto pr = bm_.sharp_curves[_c.id].project_near(_p, _c.s, win);
        _c.s = pr.s;
        return pr.point;
      }
    }
    return _p;
  }

  /// The hex's score (QualityMetric.hh): higher is better whatever the metric, and a collapsed
  /// edge is worse than any valid hex.
  double cell_quality(CellHandle _c) const {
    const auto p = m_.cell_points(_c);
    double q = hex_score<Quality>(p);
    // strict: also the least normalised det J at the 27 points of Validity.hh (not the
    // subdivisions: the least sampled value is the score, the proof is the result check's), so
    // a hex folded between the nine points reads as inverted and gets fixed
    if (strict_ && q > 0 && q < strict_below) q = std::min(q, hex_min_sampled(p));
    return q;
  }
  std::pair<double, double> local(VertexHandle _v) const {
    double mn = 1e300, sum = 0;
    if (std::size_t(_v.idx()) < evals_.size()) evals_[_v.idx()] += m_.vertex_cells(_v).size();
    for (CellHandle c : m_.vertex_cells(_v)) {
      double q = cell_quality(c);
      mn = std::min(mn, q);
      sum += q;
    }
    return {mn, sum};
  }

  SmoothingResult run(const SmoothingOptions& _o = {}) {
    auto t0 = std::chrono::steady_clock::now();
    SmoothingResult R;
    const std::vector<int> nodes = movable_nodes();
    R.n_active = nodes.size();
    begin(_o);
    strict_ = _o.strict_validity;
    // the hexes the active nodes touch, and a cache of their quality kept current on every
    // accepted move, so the per-sweep statistics cost no quality evaluations
    cell_q_.assign(m_.n_cells_storage(), 2.0);  // above every score: not yet measured
    region_.clear();
    for (int v : nodes)
      for (CellHandle c : m_.vertex_cells(VertexHandle(v)))
        if (cell_q_[c.idx()] > 1.5) { cell_q_[c.idx()] = cell_quality(c); region_.push_back(c); }
    R.min_before = region_stats().min;
    // Colour the nodes so that no two of one colour share a hex: a colour's nodes then move
    // independently, in parallel, with the same result for any thread count (greedy colouring
    // in index order, colours swept in order).
    std::vector<int> colour(m_.n_vertices(), -1);
    int n_colours = 0;
    for (int v : nodes) {
      std::vector<unsigned char> used(std::size_t(n_colours) + 1, 0);
      for (CellHandle c : m_.vertex_cells(VertexHandle(v)))
        for (VertexHandle u : m_.cell_vertices(c))
          if (colour[u.idx()] >= 0) used[colour[u.idx()]] = 1;
      int k = 0;
      while (used[k]) ++k;
      colour[v] = k;
      n_colours = std::max(n_colours, k + 1);
    }
    std::vector<std::vector<int>> by_colour(n_colours);
    for (int v : nodes) by_colour[colour[v]].push_back(v);
    // Only nodes next to a move of the previous sweep are visited again: the work shrinks to
    // the few places still improving.
    std::vector<unsigned char> dirty(m_.n_vertices(), 0), next(m_.n_vertices(), 0);
    std::vector<std::size_t> moved(m_.n_vertices(), 0);
    for (int v : nodes) dirty[v] = 1;
    // hex evaluations per node, summed between sweeps (each node's own count: no race, and the
    // same total for any thread count)
    evals_.assign(m_.n_vertices(), 0);
    RegionStats prev = region_stats();
    for (int sweep = 0; sweep < _o.max_sweeps; ++sweep) {
      floor_ = std::max(_o.average_floor, prev.min);
      for (const auto& group : by_colour)
        parallel_for(group.size(), [&](std::size_t i) {
          int v = group[i];
          moved[v] = dirty[v] ? relax(v, sweep, _o) : 0;
        });
      std::size_t moves = 0;
      for (int v : nodes) {
        if (!moved[v]) continue;
        moves += moved[v];
        next[v] = 1;
        for (EdgeHandle e : m_.vertex_edges(VertexHandle(v))) next[m_.edge_other(e, VertexHandle(v)).idx()] = 1;
      }
      dirty.swap(next);
      std::fill(next.begin(), next.end(), 0);
      R.sweeps = sweep + 1;
      R.moves += moves;
      if (moves == 0) break;
      // converged: neither the worst hex nor the region's mean moved noticeably this sweep
      const RegionStats now = region_stats();
      const bool stalled = now.min < prev.min + _o.min_gain && now.mean < prev.mean + _o.mean_gain;
      prev = now;
      if (stalled) break;
      if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > _o.max_seconds) break;
      if (_o.max_evaluations && evaluations() > _o.max_evaluations) { R.out_of_budget = true; break; }
    }
    R.min_after = region_stats().min;
    R.evaluations = evaluations();
    evals_.clear();
    return R;
  }

  /// Untangling: Gauss-Seidel descent on the sum, over the active nodes' hexes and their eight
  /// corners, of max(0, _tau - det J / l^3)^2 (l: the hex's mean edge length). A move is kept
  /// when that sum drops, even if one hex gets worse for it: the max-min moves of run() cannot trade one hex for two, and stall
  /// where an inverted hex can only be repaired by a neighbour giving a little (a pillow layer
  /// inserted flat between two constrained rows). Returns the number of moves.
  std::size_t untangle(const SmoothingOptions& _o, double _tau, int _sweeps) {
    const std::vector<int> nodes = movable_nodes();
    begin(_o);
    // Only nodes next to a move of the previous sweep are visited again (as in run()).
    std::vector<unsigned char> dirty(m_.n_vertices(), 0), next(m_.n_vertices(), 0);
    for (int v : nodes) dirty[v] = 1;
    std::size_t moves = 0, evaluations = 0;
    for (int sweep = 0; sweep < _sweeps; ++sweep) {
      std::size_t moved = 0;
      for (int v : nodes) {
        if (!dirty[v]) continue;
        VertexHandle vh(v);
        Vec3 g;
        const double e0 = untangle_penalty(vh, _tau, &g);
        evaluations += m_.vertex_cells(vh).size();
        if (!(e0 > 0) || m_.vertex_edges(vh).empty()) continue;
        const bool ok = step_along(v, mean_edge_length(vh), g, [&] {
          evaluations += m_.vertex_cells(vh).size();
          return untangle_penalty(vh, _tau) < e0 - 1e-12;
        });
        if (!ok) continue;
        ++moved;
        next[v] = 1;
        for (EdgeHandle e : m_.vertex_edges(vh)) next[m_.edge_other(e, vh).idx()] = 1;
      }
      dirty.swap(next);
      std::fill(next.begin(), next.end(), 0);
      moves += moved;
      if (moved == 0 || (_o.max_evaluations && evaluations > _o.max_evaluations)) break;
    }
    return moves;
  }

private:
  struct RegionStats { double min = 1.0, mean = 1.0; };
  /// Worst and mean quality of the hexes the active nodes touch (from the cache).
  RegionStats region_stats() const {
    RegionStats r;
    double sum = 0;
    for (CellHandle c : region_) { r.min = std::min(r.min, cell_q_[c.idx()]); sum += cell_q_[c.idx()]; }
    if (!region_.empty()) r.mean = sum / double(region_.size());
    return r;
  }
  /// Whether moving curve node v to p (parameter _c.s) makes its edges to neighbours on the
  /// same curve leave the curve by more than near_curve_tol x h, and by more than they do now
  /// (the worse of them, so a move that evens out two long chords stays allowed). A node
  /// slides along its curve to better its hexes; spread too far from its neighbour, the edge
  /// between them cuts the bend (a chord's middle is where it leaves a curve most).
  bool chord_worse(int _v, const NodeConstraint& _c, const Vec3& _p) const {
    const Curve& C = N_.edges[_c.id].curve;
    const double tol = near_curve_tol * bm_.h;
    auto off = [&](const Vec3& a, double sa, const Vec3& b, double sb) {
      const Vec3 m = C.at(C.normalize(sa + 0.5 * C.delta(sa, sb)));
      const Vec3 ab = b - a;
      const double l2 = ab.squaredNorm();
      const double t = l2 > 0 ? std::clamp((m - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
      return (m - (a + t * ab)).norm();
    };
    const VertexHandle vh(_v);
    double now = 0, after = 0;
    for (EdgeHandle e : m_.vertex_edges(vh)) {
      const VertexHandle w = m_.edge_other(e, vh);
      const NodeConstraint& cw = c_[w.idx()];
      if (cw.kind != NodeConstraint::ToolCurve || cw.id != _c.id) continue;
      now = std::max(now, off(m_.point(vh), c_[_v].s, m_.point(w), cw.s));
      after = std::max(after, off(_p, _c.s, m_.point(w), cw.s));
    }
    return after > tol && after > now;
  }
  /// Node v moved for good: refresh the cached quality of its hexes.
  void accept(VertexHandle _v) {
    for (CellHandle c : m_.vertex_cells(_v)) cell_q_[c.idx()] = cell_quality(c);
  }
  /// Tries a candidate position; keeps it if the local minimum does not drop and it improves.
  bool try_move(int _v, const Vec3& _raw, std::pair<double, double>& _cur) {
    VertexHandle vh(_v);
    NodeConstraint c = c_[_v];
    int face = -1;
    Vec3 p = project(_v, _raw, c, &face);
    if (!p.allFinite() || (p - start_[_v]).squaredNorm() > max_travel_sq_) return false;
    Vec3 old = m_.point(vh);
    if ((p - old).squaredNorm() < 1e-24 * bm_.h * bm_.h) return false;
    if (c.kind == NodeConstraint::ToolCurve && chord_worse(_v, c, p)) return false;
    m_.set_point(vh, p);
    auto nw = local(vh);
    // better: a higher minimum, or the same minimum and a clearly higher sum (tiny gains on
    // the sum would keep every node creeping for all sweeps)
    bool better = (nw.first >= _cur.first - 1e-12 && (nw.first > _cur.first + 1e-6 || nw.second > _cur.second + 1e-3)) ||
                  // far above the worst hex of the region, trading a little local minimum for a
                  // better average cannot lower the mesh minimum
                  (nw.first >= floor_ && nw.second > _cur.second + 1e-3);
    if (better) { _cur = nw; c_[_v] = c; hint_face_[_v] = face; accept(vh); return true; }
    m_.set_point(vh, old);
    return false;
  }
  /// Soft-min energy of the node's hexes: sum over their corner and centre values of
  /// exp(-k q). Smooth where the plain minimum has kinks, and dominated by the worst values.
  double energy(VertexHandle _v) const {
    double e = 0;
    std::array<double, 9> q;
    for (CellHandle c : m_.vertex_cells(_v)) {
      auto p = m_.cell_points(c);
      Quality::corner_values(p, q);
      for (double x : q) e += std::exp(-8.0 * quality_score<Quality>(x));
    }
    return e;
  }
  /// Gradient descent on the soft-min energy; a step is kept only if the energy drops and
  /// the local minimum does not.
  bool descend(int _v, double _len, std::pair<double, double>& _cur) {
    VertexHandle vh(_v);
    auto soft_min = [&](VertexHandle _u) { return energy(_u); };
    const double e0 = energy(vh);
    return descend_step(_v, _len, e0, soft_min, [&] {
      auto nw = local(vh);
      if (!(nw.first >= _cur.first - 1e-12 && energy(vh) < e0 - 1e-12)) return false;
      _cur = nw;
      accept(vh);
      return true;
    });
  }
  /// One damped Newton step of node _v on the soft minimum of its hexes' frames, E(x) = sum
  /// exp(-k (q_f(x) - m)) (m: the node's local minimum, for scale), with the exact frame
  /// gradients (JacobianGradient.hh) and the Gauss-Newton Hessian sum k^2 w g g^T, which is
  /// positive semi-definite (so the step descends) and ignores only the frames' own curvature.
  /// The step, at most half the node's mean edge length, is tried whole, halved and quartered,
  /// each put back on the node's constraint; try_move() keeps the first that does not lower the
  /// local minimum and betters it or the sum.
  bool newton(int _v, double _len, std::pair<double, double>& _cur, double _k) {
    VertexHandle vh(_v);
    const auto& cells = m_.vertex_cells(vh);
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    Vec3 G = Vec3::Zero();
    const double m0 = _cur.first;
    for (CellHandle c : cells) {
      const auto& cv = m_.cell_vertices(c);
      int l = 0;
      while (l < 8 && cv[l] != vh) ++l;
      if (l == 8) continue;
      const FrameGradients fg = frame_gradients(m_.cell_points(c), l);
      for (int f = 0; f < 9; ++f) {
        const double w = std::exp(std::min(-_k * (fg.q[f] - m0), 60.0));
        G -= (_k * w) * fg.g[f];
        H += (_k * _k * w) * (fg.g[f] * fg.g[f].transpose());
      }
    }
    if (!G.allFinite() || !(G.norm() > 0)) return false;
    // Levenberg damping of a twentieth of the mean curvature: where the frames leave a direction
    // nearly flat (their gradients all in a plane) the undamped step would follow rounding noise
    // the full length of its cap; damped, it follows the gradient there, continuously.
    const double mu = 0.05 * H.trace() / 3.0 + 1e-300;
    Vec3 d = -(H + mu * Eigen::Matrix3d::Identity()).ldlt().solve(G);
    if (!d.allFinite() || d.dot(G) >= 0) d = -G;  // never uphill
    const double dl = d.norm(), cap = 0.5 * _len;
    if (!(dl > 0)) return false;
    if (dl > cap) d *= cap / dl;
    const Vec3 x = m_.point(vh);
    for (double a : {1.0, 0.5, 0.25})
      if (try_move(_v, x + a * d, _cur)) return true;
    return false;
  }
  /// The untangling penalty of node _v's hexes: the sum over their corners of
  /// max(0, _tau - det J / l^3)^2 (l: the hex's mean edge length). Per corner det J over the
  /// cube of the edge length, unlike the scaled Jacobian, does not saturate at -1 deep in a
  /// tangle, so the descent has a slope there. `_grad`: its gradient with respect to the node,
  /// exact but for l, held fixed (it only scales the slope).
  double untangle_penalty(VertexHandle _v, double _tau, Vec3* _grad = nullptr) const {
    double e = 0;
    if (_grad) _grad->setZero();
    for (CellHandle c : m_.vertex_cells(_v)) {
      const auto p = m_.cell_points(c);
      const auto& cv = m_.cell_vertices(c);
      int l = 0;
      while (l < 8 && cv[l] != _v) ++l;
      Vec3 fr[8][3];
      double det[8], len = 0;
      for (int i = 0; i < 8; ++i) {
        const int* k = detail::sj_corner[i];
        for (int x = 0; x < 3; ++x) fr[i][x] = p[k[1 + x]] - p[k[0]];
        det[i] = fr[i][0].dot(fr[i][1].cross(fr[i][2]));
        len += fr[i][0].norm() + fr[i][1].norm() + fr[i][2].norm();
      }
      len /= 24.0;
      const double l3 = len * len * len;
      if (!(l3 > 0)) { e += 1.0 + _tau * _tau; continue; }
      for (int i = 0; i < 8; ++i) {
        const double g = _tau - det[i] / l3;
        if (!(g > 0)) continue;
        e += g * g;
        if (!_grad || l == 8) continue;
        const Vec3 dd[3] = {fr[i][1].cross(fr[i][2]), fr[i][2].cross(fr[i][0]), fr[i][0].cross(fr[i][1])};
        for (int x = 0; x < 3; ++x) *_grad -= (2.0 * g / l3) * detail::frame_coefficient(i, x, l) * dd[x];
      }
    }
    return e;
  }
  /// A projected step of node _v down the gradient `_g`, tried at 0.3, 0.1, 0.03 and 0.01 `_len`,
  /// each put back on the node's constraint and within its travel bound; the first position
  /// `_keep()` accepts (asked with the node moved there) stays.
  template <class Keep>
  bool step_along(int _v, double _len, const Vec3& _g, Keep&& _keep) {
    VertexHandle vh(_v);
    const Vec3 x = m_.point(vh);
    const double gn = _g.norm();
    if (!(gn > 0) || !std::isfinite(gn)) return false;
    for (double a : {0.3, 0.1, 0.03, 0.01}) {
      NodeConstraint c = c_[_v];
      int face = -1;
      Vec3 p = project(_v, x - (a * _len / gn) * _g, c, &face);
      if (!p.allFinite() || (p - start_[_v]).squaredNorm() > max_travel_sq_) continue;
      m_.set_point(vh, p);
      if (_keep()) { c_[_v] = c; hint_face_[_v] = face; return true; }
      m_.set_point(vh, x);
    }
    return false;
  }
  /// One projected gradient step of node _v on `_energy` (central differences, step 1e-3
  /// `_len`), tried at 0.3, 0.1, 0.03 and 0.01 `_len` along the descent direction, each put
  /// back on the node's constraint and within its travel bound; the first position
  /// `_keep()` accepts (asked with the node moved there) stays. `_e0`: the energy at the
  /// node's current position.
  template <class Energy, class Keep>
  bool descend_step(int _v, double _len, double _e0, Energy&& _energy, Keep&& _keep) {
    VertexHandle vh(_v);
    const Vec3 x = m_.point(vh);
    const double eps = 1e-3 * _len;
    Vec3 g;
    for (int k = 0; k < 3; ++k) {
      Vec3 d = Vec3::Zero();
      d[k] = eps;
      m_.set_point(vh, x + d);
      const double ep = _energy(vh);
      m_.set_point(vh, x - d);
      const double em = _energy(vh);
      g[k] = (ep - em) / (2 * eps);
    }
    m_.set_point(vh, x);
    return step_along(_v, _len, g, _keep);
  }
  /// The active nodes that may move: not fixed, in at least one hex.
  std::vector<int> movable_nodes() const {
    std::vector<int> nodes;
    for (VertexHandle v : m_.vertices())
      if (active_[v.idx()] && c_[v.idx()].kind != NodeConstraint::Fixed && !m_.vertex_cells(v).empty()) nodes.push_back(v.idx());
    return nodes;
  }
  /// Per-run state: no patch hints yet, travel measured from here.
  void begin(const SmoothingOptions& _o) {
    hint_face_.assign(m_.n_vertices(), -1);
    start_ = m_.points();
    max_travel_sq_ = std::pow(_o.max_travel * bm_.h, 2);
  }
  double mean_edge_length(VertexHandle _v) const {
    double len = 0;
    int k = 0;
    for (EdgeHandle e : m_.vertex_edges(_v)) { len += (m_.point(m_.edge_other(e, _v)) - m_.point(_v)).norm(); ++k; }
    return k ? len / k : 0.0;
  }
  std::size_t relax(int _v, int _sweep, const SmoothingOptions& _o) {
    VertexHandle vh(_v);
    auto cur = local(vh);
    std::size_t moved = 0;
    // smart Laplacian: towards the average of the edge neighbours, full and half step
    Vec3 avg(0, 0, 0);
    double len = 0;
    int k = 0;
    for (EdgeHandle e : m_.vertex_edges(vh)) {
      Vec3 q = m_.point(m_.edge_other(e, vh));
      avg += q;
      len += (q - m_.point(vh)).norm();
      ++k;
    }
    if (k == 0) return 0;
    avg /= k;
    len /= k;
    Vec3 x = m_.point(vh);
    if (try_move(_v, avg, cur)) ++moved;
    else if (try_move(_v, 0.5 * (x + avg), cur)) ++moved;
    constexpr bool exact_gradients = std::is_same_v<Quality, ScaledJacobian>;
    if (cur.first >= (exact_gradients ? std::max(_o.optimize_below, _o.target_min) : _o.target_min)) return moved;
    int stepped = 0;
    for (int it = 0; it < (exact_gradients ? _o.newton_steps : 3); ++it, ++stepped)
      if (exact_gradients ? newton(_v, len, cur, _o.softmin_k) : descend(_v, len, cur)) ++moved;
      else break;
    // the pattern search, for the poor nodes the smooth model could not move (a kink of the
    // minimum where two frames pull opposite ways)
    if (cur.first >= _o.target_min || (exact_gradients && stepped > 0)) return moved;
    // pattern search on the local minimum
    double step = 0.25 * len;
    static const Vec3 dirs[6] = {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(0, 0, 1), Vec3(0, 0, -1)};
    for (int level = 0; level < 5; ++level) {
      bool any = false;
      for (const Vec3& d : dirs) {
        if (try_move(_v, m_.point(vh) + step * d, cur)) { ++moved; any = true; }
      }
      if (!any) step *= 0.5;
    }
    return moved;
  }

  double floor_ = 1e300;  ///< local minimum above which moves may favour the average
  std::vector<Vec3> start_;     ///< where each node was when the smoothing started
  bool strict_ = false;
  /// Strict validity samples inside only the hexes scoring below this at the nine points: a
  /// hex that far from flat at all its corners and its centre is not seen to fold between them
  /// (the final check certifies every hex of the region anyway).
  static constexpr double strict_below = 0.5;
  mutable std::vector<std::size_t> evals_;  ///< per node: hex evaluations spent on it in run()
  std::size_t evaluations() const {
    std::size_t n = 0;
    for (std::size_t e : evals_) n += e;
    return n;
  }
  double max_travel_sq_ = 1e300;
  std::vector<int> hint_face_;  ///< per node: the face of its current point on its patch, or -1
  std::vector<double> cell_q_;  ///< per cell: its current quality (region hexes only)
  std::vector<CellHandle> region_;
  Mesh& m_;
  const BoundaryModelT<Mesh>& bm_;
  const Nages& N_;
  const ToolKernel& tk_;
  const BKernel& bk_;
  std::vector<NodeConstraint>& c_;
  const std::vector<unsigned char>& active_;
};

}  // namespace hexcut
