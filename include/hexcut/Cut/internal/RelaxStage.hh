#pragma once
/// \file RelaxStage.hh
/// Validity first: check the result, relax where it is invalid or poor (Relaxation.hh), say
/// what was given up, and set the verdict.
#include <hexcut/Cut/internal/CutContext.hh>
#include <hexcut/Cut/internal/Relaxation.hh>
#include <hexcut/Cut/internal/PillowStages.hh>
#include <hexcut/Cut/internal/ReportStage.hh>

namespace hexcut {
namespace internal {

template <class Ctx>
void relax_until_valid(Ctx& _c) {
  using Mesh = std::remove_reference_t<decltype(_c.mesh)>;
  using Kernel = typename Ctx::Kernel;
  using Quality = typename Ctx::Quality;
  auto& m = _c.mesh;
  const CutOptions& o = _c.options;
  _c.timed("relax", [&](StageReport& st) {
    ResultCheck chk = check_result<Quality>(m, _c.tk(), _c.region, o.relax.template acceptable_score_for<Quality>());
    st.counts = {{"bad_before", double(chk.bad_cells().size())}, {"poor_before", double(chk.poor.size())}};
    if (_c.debugging())
      for (CellHandle c : chk.bad_cells())
        _c.debug("bad hex " + std::to_string(c.idx()) + " sj " + std::to_string(ScaledJacobian::evaluate(m.cell_points(c))) + ":" +
                 debug_nodes(_c, c));
    if (!chk.inverted.empty() || !chk.twisted.empty() || !chk.poor.empty()) {
      RelaxationT<Mesh, Kernel, Kernel, Quality> rx(m, _c.boundary, _c.nages, _c.tk(), _c.bk(), _c.constraint->values(), _c.active->values());
      chk = rx.run(std::move(chk), _c.region, o.relax, o.smoothing, _c.report.relaxed, &_c.work);
      st.counts.emplace_back("evaluations", double(rx.evaluations()));
    }
    st.counts.emplace_back("relaxed", double(_c.report.relaxed.size()));
    st.counts.emplace_back("bad_after", double(chk.bad_cells().size()));
    st.counts.emplace_back("poor_after", double(chk.poor.size()));
    st.counts.emplace_back("out_of_work", _c.work.exhausted() ? 1.0 : 0.0);
    set_verdict(_c, chk);
    if (!chk.valid() && _c.work.exhausted()) {
      _c.report.out_of_work = true;
      _c.report.invalid_reason += "; the cut's work bound ran out (CutOptions::work_per_node)";
    }
  });
}

}  // namespace internal
}  // namespace hexcut
