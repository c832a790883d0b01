#pragma once
/// \file SmoothStage.hh
/// Stage 5: constrained smoothing of the changed region (Smoothing.hh), two strategies from
/// the same start, the better kept.
#include <hexcut/Cut/internal/CutContext.hh>
#include <hexcut/Cut/internal/ResultCheck.hh>
#include <hexcut/Cut/internal/Smoothing.hh>

namespace hexcut {
namespace internal {

/// Max-min moves alone keep every valid hex valid but stall where an inverted hex needs a
/// neighbour to give a little; untangling first (a move may trade one hex for two), then the
/// max-min moves, frees those. When the max-min moves leave a hex inverted, twisted or inside
/// the tool, the untangling start runs too, and the result with fewer such hexes, then the
/// higher minimum, stays.
template <class Ctx>
void smooth_changed_region(Ctx& _c) {
  using Mesh = std::remove_reference_t<decltype(_c.mesh)>;
  using Kernel = typename Ctx::Kernel;
  auto& m = _c.mesh;
  const CutOptions& o = _c.options;
  _c.timed("smooth", [&](StageReport& st) {
    std::vector<NodeConstraint>& constraint = _c.constraint->values();
    const std::vector<Vec3> start_points = m.points();
    const std::vector<NodeConstraint> start_constraint = constraint;
    // the cut's work bound, by the nodes that may move (CutOptions::work_per_node)
    if (o.work_per_node > 0) {
      std::size_t n_active = 0;
      for (unsigned char a : _c.active->values()) n_active += a != 0;
      _c.work.left = std::size_t(o.work_per_node * double(std::max<std::size_t>(n_active, 512)));
    }
    std::size_t spent = 0;
    auto smooth_with = [&](bool _untangle_first, std::size_t& _untangled) {
      SmoothingOptions so = o.smoothing;
      so.max_evaluations = _c.work.bound(so.max_evaluations);
      ConstrainedSmootherT<Mesh, Kernel, Kernel, typename Ctx::Quality> sm(m, _c.boundary, _c.nages, _c.tk(), _c.bk(), constraint,
                                                                           _c.active->values(), so);
      _untangled = _untangle_first ? sm.untangle(so, so.untangle_target, so.untangle_sweeps) : 0;
      SmoothingResult res = sm.run(so);
      _c.work.spend(res.evaluations);
      spent += res.evaluations;
      return res;
    };
    std::size_t untangled = 0;
    auto r = smooth_with(false, untangled);
    // judged as the result is: hexes inverted, twisted or inside the tool, then the minimum
    auto score = [&] { return std::make_pair(check_result(m, _c.tk(), _c.region).bad_cells().size(), _c.cells_quality(_c.region).min); };
    const auto plain = score();
    // the other strategy only where the max-min moves left an unusable hex: they never make a
    // valid hex invalid, so a valid result cannot be bettered in kind, and the second run
    // would double the stage's time for a little on the minimum
    if (o.smoothing.untangle_sweeps > 0 && plain.first > 0) {
      const std::vector<Vec3> plain_points = m.points();
      std::vector<NodeConstraint> plain_constraint = constraint;
      for (VertexHandle v : m.vertices()) m.set_point(v, start_points[v.idx()]);
      constraint = start_constraint;
      std::size_t u = 0;
      auto r2 = smooth_with(true, u);
      const auto other = score();
      const bool better = other.first < plain.first || (other.first == plain.first && other.second > plain.second);
      st.counts.emplace_back("untangle_first", better ? 1.0 : 0.0);
      if (better) { r = r2; untangled = u; }
      else {
        for (VertexHandle v : m.vertices()) m.set_point(v, plain_points[v.idx()]);
        constraint.swap(plain_constraint);
      }
    }
    st.counts.insert(st.counts.end(), {{"active_nodes", double(r.n_active)}, {"sweeps", double(r.sweeps)}, {"moves", double(r.moves)},
                                       {"untangle_moves", double(untangled)}, {"evaluations", double(spent)},
                                       {"min_before", r.min_before}, {"min_after", r.min_after}});
    st.has_quality = true;
    st.quality_of = "hexes of the changed region";
    st.quality = _c.cells_quality(_c.region);
  });
}

}  // namespace internal
}  // namespace hexcut
