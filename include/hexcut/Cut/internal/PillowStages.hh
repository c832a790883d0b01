#pragma once
/// \file PillowStages.hh
/// Stage 4 of the paper: pillow the new boundary (Pillowing.hh) where matching alone is not
/// good enough, delete the hexes inside the tool, then pillow the hexes left with three nodes
/// on one curve (CornerPillowing.hh). From here on the per-node state (constraint, active)
/// lives in scoped properties of the mesh, which follow both.
#include <hexcut/Cut/internal/CornerPillowing.hh>
#include <hexcut/Cut/internal/CutContext.hh>
#include <hexcut/Cut/internal/Pillowing.hh>
#include <hexcut/Cut/internal/Provenance.hh>
#include <hexcut/Quality/QualityMetric.hh>
#include <cmath>
#include <cstdio>

namespace hexcut {
namespace internal {

/// A hex's nodes with their constraints and positions, for debug lines.
template <class Ctx>
std::string debug_nodes(const Ctx& _c, CellHandle _h) {
  static const char* kinds[] = {"free", "fixed", "tool_patch", "tool_curve", "mesh_patch", "mesh_curve", "near_boundary",
                                "near_tool_curve", "near_point"};
  std::string line;
  for (VertexHandle v : _c.mesh.cell_vertices(_h)) {
    const auto& k = (*_c.constraint)[v];
    const Vec3& p = _c.mesh.point(v);
    char b[160];
    std::snprintf(b, sizeof b, " [%d %s %d (%.4g %.4g %.4g)]", v.idx(), kinds[k.kind], k.id, p.x(), p.y(), p.z());
    line += b;
  }
  return line;
}

/// Pillows Q (or not, in Auto mode, when every kept hex at the cut already scores at least
/// pillow_skip_min), then freezes the input nodes far from the tool (locality).
template <class Ctx>
void pillow_cut_surface(Ctx& _c) {
  auto& m = _c.mesh;
  const CutOptions& o = _c.options;
  _c.nv_before_pillow = m.n_vertices();
  _c.nc_before_pillow = m.n_cells_storage();
  const std::size_t nv_in = _c.nv_before_pillow, nc_in = _c.nc_before_pillow;
  _c.timed("pillow", [&](StageReport& st) {
    // the curves leaving a NAGES point, by their tangents at that end (narrow_junction())
    auto narrow = [&](int p) {
      std::vector<Vec3> dirs;
      for (const auto& e : _c.nages.edges) {
        if (e.curve.length() <= 0) continue;
        if (e.p0 == p) dirs.push_back(e.curve.tangent(0.0));
        if (e.p1 == p) dirs.push_back(-e.curve.tangent(e.curve.length()));
      }
      return narrow_junction(dirs, o.smoothing.target_min);
    };
    // Auto: pillow where matching alone is not good enough (measured on the public cases:
    // block_corner 0.677 min without the layer, 0.576 with it; the curved cuts invert without)
    PillowMode mode = o.pillow;
    if (mode == PillowMode::Auto)
      mode = _c.matched.count > 0 && _c.matched.inverted == 0 && _c.matched_min_score >= o.pillow_skip_min ? PillowMode::Never
                                                                                                          : PillowMode::Always;
    st.counts.emplace_back("pillowed", mode == PillowMode::Always ? 1.0 : 0.0);
    PillowResult r = pillow(m, _c.boundary, _c.bk(), _c.surface, _c.match, _c.removed(), mode, o.smoothing_rings, narrow);
    mark_new_cells(m, nc_in);
    mark_new_nodes(m, nv_in);
    _c.constraint.emplace(m, "constraint");
    _c.active.emplace(m, "active", 0);
    _c.constraint->values() = std::move(r.constraint);
    _c.active->values() = std::move(r.active);
    std::vector<unsigned char>& active = _c.active->values();
    // Locality: input nodes farther than active_distance x h from the tool never move.
    const double far2 = std::pow(o.active_distance * _c.h(), 2);
    std::size_t frozen = 0;
    std::vector<unsigned char> far(nv_in, 0);
    parallel_blocks(nv_in, 256, [&](std::size_t b, std::size_t e) {
      typename Ctx::Kernel::Closest hint{Vec3::Zero(), -1, 0.0};
      for (std::size_t v = b; v < e; ++v) {
        if (!active[v]) continue;
        hint = _c.tk().closest(m.point(VertexHandle(int(v))), hint);
        far[v] = hint.sq_dist > far2;
      }
    });
    for (std::size_t v = 0; v < nv_in; ++v)
      if (far[v]) { active[v] = 0; ++frozen; }
    st.counts.emplace_back("frozen_far", double(frozen));
    st.counts.emplace_back("new_hexes", double(r.n_new_hexes));
    st.counts.emplace_back("new_nodes", double(r.n_new_nodes));
    std::vector<CellHandle> added;
    for (std::size_t c = nc_in; c < m.n_cells_storage(); ++c) added.push_back(CellHandle(int(c)));
    st.has_quality = !added.empty();
    st.quality_of = "the new pillow hexes";
    st.quality = _c.cells_quality(added);
  });
}

/// Stage 3 of the paper, carried out: the hexes inside the tool go; the changed region is the
/// hexes with a node that may move.
template <class Ctx>
void delete_tool_hexes(Ctx& _c) {
  _c.timed("delete", [&](StageReport& st) {
    delete_marked_cells(_c.mesh, _c.removed());  // the scoped properties follow
    st.counts = {{"deleted", double(_c.n_removed)}};
    _c.region = _c.cells_at(_c.active->values());
    st.has_quality = true;
    st.quality_of = "hexes of the changed region (a node that may move in smoothing)";
    st.quality = _c.cells_quality(_c.region);
  });
}

/// Pillows the hexes whose boundary quad has three nodes on one curve (CornerPillowing.hh).
template <class Ctx>
void pillow_curve_corner_hexes(Ctx& _c) {
  if (!_c.options.pillow_corners) return;
  auto& m = _c.mesh;
  _c.timed("pillow_corners", [&](StageReport& st) {
    const auto& tk = _c.tk();
    const auto& bk = _c.bk();
    auto project = [&](const NodeConstraint& _k, const Vec3& _p) -> Vec3 {
      if (_k.kind == NodeConstraint::ToolPatch) return _k.id >= 0 ? tk.closest_on_patch(_p, _k.id).point : tk.closest(_p).point;
      if (_k.kind == NodeConstraint::MeshPatch) return bk.closest_on_patch(_p, _k.id).point;
      if (_k.kind == NodeConstraint::ToolCurve) return _c.nages.edges[_k.id].curve.project(_p).point;
      return _p;
    };
    auto patch_at = [&](const Vec3& _p) {
      auto c = tk.closest(_p);
      return c.face >= 0 ? _c.features.face_patch[c.face] : -1;
    };
    const std::size_t nc0 = m.n_cells();
    const std::size_t nv0 = m.n_vertices();
    auto r = pillow_curve_corners(m, _c.nages, _c.constraint->handle(), _c.active->handle(), project, patch_at);
    if (r.n_shrink) {
      // after the compaction: the kept hexes, the new layer, then the pillowed hexes (each
      // the same input hex, shrunk: changed, not new); the twins are new nodes
      mark_new_cells(m, nc0 - r.n_shrink, nc0 - r.n_shrink + r.n_new_hexes);
      auto on = m.template find_vertex_property<int>("hexcut_origin_node");
      if (on.is_valid())
        for (std::size_t v = nv0; v < r.vmap.size(); ++v)
          if (r.vmap[v] >= 0) m.property(on)[std::size_t(r.vmap[v])] = -1;
    }
    st.counts = {{"shrink_hexes", double(r.n_shrink)}, {"new_hexes", double(r.n_new_hexes)},
                 {"new_nodes", double(r.n_new_nodes)}, {"skipped", double(r.n_skipped)}};
    if (!r.n_shrink) return;
    _c.region = _c.cells_at(_c.active->values());
    std::vector<CellHandle> added;
    for (std::size_t c = nc0 - r.n_shrink; c < m.n_cells_storage(); ++c) added.push_back(CellHandle(int(c)));
    st.has_quality = !added.empty();
    st.quality_of = "the pillowed hexes and their new layer";
    st.quality = _c.cells_quality(added);
    if (_c.debugging())
      for (CellHandle c : added) {
        const double q = ScaledJacobian::evaluate(m.cell_points(c));
        if (q < 0.05)
          _c.debug("corner pillow hex " + std::to_string(c.idx()) + " sj " + std::to_string(q) +
                   (c.idx() >= int(m.n_cells_storage() - r.n_shrink) ? " (shrunk S hex)" : " (layer)") + debug_nodes(_c, c));
      }
  });
}

}  // namespace internal
}  // namespace hexcut
