#pragma once
/// \file ReportStage.hh
/// The end of every cut, whichever way it ends: the verdict of the result check, and the
/// report's totals (validity inside the changed hexes, counts, quality, histogram, the worst
/// hexes).
#include <hexcut/Cut/internal/CutContext.hh>
#include <hexcut/Cut/internal/ResultCheck.hh>
#include <hexcut/Quality/Validity.hh>
#include <hexcut/Tool/Defeature.hh>
#include <cmath>
#include <cstdio>
#include <algorithm>
#include <numeric>

namespace hexcut {
namespace internal {

/// The tool's feature next to a bad hex, for the message: its face and how wide it is in h
/// (a face narrower than a cell is one the cut could let go, with a larger --min-feature).
template <class Ctx>
std::string feature_at(const Ctx& _c, CellHandle _bad) {
  const auto near = _c.tk().closest(_c.mesh.cell_centroid(_bad));
  if (near.face < 0 || std::size_t(near.face) >= _c.features.face_patch.size()) return {};
  const int patch = _c.features.face_patch[std::size_t(near.face)];
  const double w = patch_width(_c.features, _c.tool, patch) / _c.h();
  char b[160];
  if (std::isfinite(w)) std::snprintf(b, sizeof b, "; the tool there: face %d, %.2g h wide", patch, w);
  else std::snprintf(b, sizeof b, "; the tool there: face %d", patch);
  std::string s(b);
  if (w < 1.0) s += " (narrower than a cell: --min-feature above that lets it go)";
  return s;
}

/// The report's verdict from a result check (valid, counts, the bad hexes, the message).
template <class Ctx>
void set_verdict(Ctx& _c, const ResultCheck& _chk) {
  CutReport& r = _c.report;
  r.valid = _chk.valid();
  r.check = {_chk.inverted.size(), _chk.twisted.size(), _chk.inside_tool.size(), _chk.nonmanifold_edges, _chk.overfull_faces};
  r.invalid_cells.clear();
  for (CellHandle c : _chk.bad_cells()) r.invalid_cells.push_back(c.idx());
  r.invalid_reason = r.valid ? std::string()
                             : "the cut could not reach a valid mesh: " +
                                   describe(_chk, _c.mesh, [&](const Vec3& _p) { return _c.frame.to_world(_p); });
  if (!r.valid && !r.invalid_cells.empty() && _c.tool_kernel && _c.h() > 0) r.invalid_reason += feature_at(_c, CellHandle(r.invalid_cells[0]));
}

/// The report's totals. Validity inside the hexes, beyond the nine points of the scaled
/// Jacobian, is checked on the changed region only (every other hex is the input's own).
template <class Ctx>
const CutReport& finish_report(Ctx& _c) {
  CutReport& r = _c.report;
  const auto& region = _c.region;
  std::vector<HexValidity> hv(region.size());
  parallel_for(region.size(), [&](std::size_t i) { hv[i] = hex_validity(_c.mesh.cell_points(region[i])); });
  r.validity.checked = region.size();
  for (const auto& v : hv) {
    r.validity.twisted += !v.valid;
    r.validity.undecided += v.undecided;
    r.validity.min_sampled = std::min(r.validity.min_sampled, v.min_sampled);
  }
  r.n_hex_out = _c.mesh.n_cells();
  r.n_nodes_out = _c.mesh.n_vertices();
  const std::vector<CellHandle> live = _c.live_cells();
  const std::vector<double> vals = _c.cell_values(live);
  r.quality = quality_stats_from_values(vals);
  r.histogram = histogram(vals, 10, -1.0, 1.0);
  std::vector<int> idx(vals.size());
  std::iota(idx.begin(), idx.end(), 0);
  const std::size_t k = std::min<std::size_t>(5, idx.size());
  std::partial_sort(idx.begin(), idx.begin() + k, idx.end(), [&](int a, int b) { return vals[a] < vals[b]; });
  for (std::size_t i = 0; i < k; ++i) {
    r.worst_cells.push_back(idx[i]);
    r.worst_values.push_back(vals[idx[i]]);
    r.worst_centres.push_back(_c.mesh.cell_centroid(live[idx[i]]));
  }
  r.seconds_total = std::chrono::duration<double>(std::chrono::steady_clock::now() - _c.started).count();
  if (!r.valid && _c.options.throw_if_invalid) throw InvalidCutError(r.invalid_reason);
  return r;
}

}  // namespace internal
}  // namespace hexcut
