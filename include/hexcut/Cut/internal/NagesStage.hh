#pragma once
/// \file NagesStage.hh
/// Stage 1: the newly added geometry entities of "mesh minus tool" (Nages.hh), counted.
#include <hexcut/Cut/internal/CutContext.hh>

namespace hexcut {
namespace internal {

template <class Ctx>
void generate_nages(Ctx& _c) {
  _c.timed("nages", [&](StageReport& st) {
    const CutOptions& o = _c.options;
    _c.nages = compute_nages(_c.mesh, _c.boundary, _c.tool, _c.features, _c.tk(), _c.bk(), o.nages_gap_close, o.nages_point_merge,
                             o.delete_depth);
    CutReport& r = _c.report;
    const Nages& N = _c.nages;
    r.nages_gp = N.count(NagesKind::gp);
    r.nages_ip = N.count(NagesKind::ip);
    r.nages_ge = N.count(NagesKind::ge);
    r.nages_il = N.count(NagesKind::il);
    r.nages_f = N.count(NagesKind::f);
    st.counts = {{"gp", double(r.nages_gp)}, {"ip", double(r.nages_ip)}, {"ge", double(r.nages_ge)},
                 {"il", double(r.nages_il)}, {"f", double(r.nages_f)}, {"gaps_closed", double(N.gaps_closed)},
                 {"spurs_pruned", double(N.spurs_pruned)}, {"points_merged", double(N.points_merged)}};
    double dev = 0;
    for (const auto& e : N.edges) dev = std::max(dev, e.spline_deviation);
    st.counts.emplace_back("spline_max_deviation_h", _c.h() > 0 ? dev / _c.h() : 0.0);
  });
}

}  // namespace internal
}  // namespace hexcut
