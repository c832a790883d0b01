#pragma once
/// \file FaceMatching.hh
/// Stage 2c: the quads of the cut surface Q, in regions bounded by the matched curves, get their
/// tool patch by the paper's face score (fe = |1 - 2 theta / pi| a^(-dis), a = Weights::a()),
/// summed over each region among the patches of its bounding curves; their free nodes are projected onto it and then smoothed on it (Laplacian,
/// re-projected), as the paper does after its advancing front.
///
/// FaceMatcher concept: `void match(const Mesh&, const CutSurface&, const Nages&, const Kernel&,
/// const std::vector<int>& tool_face_patch, FaceNormal tool_face_normal, double h, MatchState&) const`.
#include <hexcut/Cut/internal/Matching.hh>
#include <hexcut/Weights/Weights.hh>
#include <map>
#include <queue>

namespace hexcut {

template <class Weights = DefaultWeights>
class RegionFaceMatcherT {
public:
  RegionFaceMatcherT() = default;
  explicit RegionFaceMatcherT(const Weights& _w) : w_(_w) {}
  int smoothing_iterations = 60;  // enough for a harmonic-like spread from the matched curves

  /// `_tool_face_normal(face)`: the tool's outward unit normal of a face.
  template <class Mesh, class Kernel, class FaceNormal>
  void match(const Mesh& _m, const CutSurface& _Q, const Nages& _N, const Kernel& _K,
             const std::vector<int>& _tool_face_patch, FaceNormal&& _tool_face_normal, double _h, MatchState& _S) const {
    // edges on a matched curve separate regions
    std::vector<unsigned char> cut(_Q.edges.size(), 0);
    for (std::size_t e = 0; e < _Q.edges.size(); ++e) {
      if (_Q.is_rim_edge(int(e))) { cut[e] = 1; continue; }
      if (_S.curve_edge[e]) cut[e] = 1;
    }
    std::vector<int> region(_Q.quads.size(), -1);
    int nr = 0;
    for (std::size_t q0 = 0; q0 < _Q.quads.size(); ++q0) {
      if (region[q0] >= 0) continue;
      std::vector<int> stack{int(q0)};
      region[q0] = nr;
      while (!stack.empty()) {
        int q = stack.back();
        stack.pop_back();
        for (int e : _Q.quad_edges[q]) {
          if (cut[e]) continue;
          for (int o : _Q.edge_quads[e]) if (region[o] < 0) { region[o] = nr; stack.push_back(o); }
        }
      }
      ++nr;
    }
    // The paper's face score fe = |1 - 2 theta / pi| * a^(-dis): theta the angle between the
    // quad and the patch, dis the quad's distance to the patch in h.
    const auto& qn = _Q.quad_normal;
    std::vector<Vec3> qc(_Q.quads.size());
    for (std::size_t q = 0; q < _Q.quads.size(); ++q) {
      const auto& v = _Q.quads[q];
      qc[q] = 0.25 * (_m.point(v[0]) + _m.point(v[1]) + _m.point(v[2]) + _m.point(v[3]));
    }
    auto fe = [&](int q, int patch) {
      auto c = _K.closest_on_patch(qc[q], patch);
      if (c.face < 0) return -1.0;
      auto n = _tool_face_normal(c.face);
      double cos_t = std::clamp(-qn[q].dot(n), -1.0, 1.0);
      double theta = std::acos(cos_t);
      return std::abs(1.0 - 2.0 * theta / M_PI) * (cos_t > 0 ? 1.0 : 0.0) * std::pow(w_.a(), -std::sqrt(c.sq_dist) / _h);
    };
    // Each region (quads between the matched curves) maps onto one tool face: among the patches
    // of the curves bounding it, the one with the largest total score sum fe(q, p) * area(q).
    // Deciding per region, not per quad, keeps a slightly tilted quad near a crease (a jittered
    // input grid) from taking the neighbouring face and folding onto the edge.
    std::vector<double> qarea(_Q.quads.size());
    for (std::size_t q = 0; q < _Q.quads.size(); ++q) {
      const auto& qv = _Q.quads[q];
      qarea[q] = 0.5 * (_m.point(qv[2]) - _m.point(qv[0])).cross(_m.point(qv[3]) - _m.point(qv[1])).norm() + 1e-30;
    }
    std::vector<std::vector<int>> rcand(nr);
    auto add_cand = [&](int r, int p) {
      if (p >= 0 && std::find(rcand[r].begin(), rcand[r].end(), p) == rcand[r].end()) rcand[r].push_back(p);
    };
    for (std::size_t ei = 0; ei < _N.edges.size() && ei < _S.edge_nodes.size(); ++ei) {
      const auto& E = _N.edges[ei];
      const auto& path = _S.edge_nodes[ei];
      for (std::size_t k = 1; k < path.size(); ++k)
        for (int e : _Q.node_edges[path[k - 1]]) {
          if (_Q.other(e, path[k - 1]) != path[k]) continue;
          for (int q : _Q.edge_quads[e]) {
            if (E.kind == NagesKind::il) add_cand(region[q], E.tool_patch);
            for (int t : E.side_patches) add_cand(region[q], t);
          }
        }
    }
    std::vector<int> qpatch(_Q.quads.size(), -1);
    {
      std::vector<std::vector<int>> rquads(nr);
      for (std::size_t q = 0; q < _Q.quads.size(); ++q) rquads[region[q]].push_back(int(q));
      for (int r = 0; r < nr; ++r) {
        double best = 0;
        int bp = -1;
        for (int p : rcand[r]) {
          double sc = 0;
          for (int q : rquads[r]) sc += std::max(0.0, fe(q, p)) * qarea[q];
          if (sc > best) { best = sc; bp = p; }
        }
        if (bp >= 0) for (int q : rquads[r]) qpatch[q] = bp;
      }
    }
    // Regions no matched curve bounds (a tool face wholly inside): the tool patch nearest to
    // most of their area.
    std::vector<std::map<int, double>> votes(nr);
    for (std::size_t q = 0; q < _Q.quads.size(); ++q) {
      if (qpatch[q] >= 0) continue;
      auto cl = _K.closest(qc[q]);
      votes[region[q]][cl.face >= 0 ? _tool_face_patch[cl.face] : -1] += qarea[q];
    }
    std::vector<int> rpatch(nr, -1);
    for (int r = 0; r < nr; ++r) {
      double best = -1;
      for (auto& [p, w] : votes[r]) if (w > best) { best = w; rpatch[r] = p; }
    }
    _S.quad_patch.assign(_Q.quads.size(), -1);
    for (std::size_t q = 0; q < _Q.quads.size(); ++q) _S.quad_patch[q] = qpatch[q] >= 0 ? qpatch[q] : rpatch[region[q]];
    _S.regions = std::size_t(nr);
    // free nodes: project onto their region's patch, then smooth on it
    std::vector<int> npatch(_Q.nodes.size(), -1);
    for (std::size_t q = 0; q < _Q.quads.size(); ++q)
      for (auto v : _Q.quads[q]) {
        int n = _Q.node_index[v.idx()];
        if (npatch[n] < 0) npatch[n] = _S.quad_patch[q];
      }
    std::vector<int> free_nodes;
    using Closest = typename Kernel::Closest;
    std::vector<Closest> on_patch(_Q.nodes.size(), Closest{Vec3::Zero(), -1, 0.0});
    for (std::size_t n = 0; n < _Q.nodes.size(); ++n) {
      if (_S.constraint[n].kind != NodeConstraint::ToolPatch) continue;
      _S.constraint[n].id = npatch[n];
      if (npatch[n] < 0) continue;
      on_patch[n] = _K.closest_on_patch(_m.point(_Q.nodes[n]), npatch[n]);
      _S.target[n] = on_patch[n].point;
      free_nodes.push_back(int(n));
    }
    for (int it = 0; it < smoothing_iterations; ++it) {
      double max_move = 0;
      for (int n : free_nodes) {
        Vec3 avg(0, 0, 0);
        int k = 0;
        for (int e : _Q.node_edges[n]) { avg += _S.target[_Q.other(e, n)]; ++k; }
        if (k == 0) continue;
        // the node's last point on the patch bounds the search (it moves a little per sweep)
        on_patch[n] = _K.closest_on_patch(avg / double(k), npatch[n], on_patch[n]);
        const Vec3& p = on_patch[n].point;
        max_move = std::max(max_move, (p - _S.target[n]).norm());
        _S.target[n] = p;
      }
      if (max_move < 1e-3 * _h) break;  // settled
    }
  }

private:
  Weights w_{};
};

using RegionFaceMatcher = RegionFaceMatcherT<DefaultWeights>;

} // namespace hexcut
