#pragma once
/// \file SetupStages.hh
/// Before the paper's stages: the tool's features and kernel, local refinement where the tool
/// curves too tightly for the cells (stage 0), the input's boundary model and kernel, and the
/// checks that the two can be cut at all.
#include <hexcut/Cut/internal/CutContext.hh>
#include <hexcut/Cut/internal/LocalRefinement.hh>
#include <hexcut/Tool/Defeature.hh>
#include <cstdio>
#include <limits>

namespace hexcut {
namespace internal {

/// Mesh and tool at scales a million apart: the tool cannot be resolved by the cells, and the
/// intersections between their triangles lose every digit (CGAL's constructions overflow, GMP
/// raises SIGFPE). Checked before any stage measures one against the other.
template <class Ctx>
void check_scales(Ctx& _c) {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max()), hi = -lo;
  for (VertexHandle v : _c.mesh.vertices()) { lo = lo.cwiseMin(_c.mesh.point(v)); hi = hi.cwiseMax(_c.mesh.point(v)); }
  const double tool_size = (_c.tk().bbox_max() - _c.tk().bbox_min()).norm();
  const double mesh_size = (hi - lo).norm();
  const double h = mean_edge_length(_c.mesh);
  if (!(tool_size > 1e-6 * h) || !(mesh_size > 1e-6 * tool_size)) {
    char msg[200];
    std::snprintf(msg, sizeof msg, "the tool (size %.3g) and the mesh (size %.3g, cells %.3g) are more than a million times apart in scale",
                  tool_size / _c.frame.scale, mesh_size / _c.frame.scale, h / _c.frame.scale);
    throw Error(msg);
  }
}

/// The tool's feature graph (patches, sharp curves, corners) and its kernel.
template <class Ctx>
void build_tool_features(Ctx& _c) {
  _c.timed("setup", [&](StageReport& st) {
    _c.features = build_feature_graph(_c.tool, _c.options.feature_angle_deg, _c.options.feature_continue_ratio);
    _c.tool_kernel = std::make_unique<typename Ctx::Kernel>(_c.tool);
    _c.tool_kernel->set_patches(_c.features.face_patch, _c.features.n_patches);
    st.counts = {{"tool_feature_curves", double(_c.features.curves.size())}, {"tool_corners", double(_c.features.corners.size())}};
  });
  check_scales(_c);
}

/// Stage 0: 3-refinement of the hexes where the tool curves tightly (LocalRefinement.hh).
template <class Ctx>
void refine_near_tool(Ctx& _c) {
  _c.timed("refine", [&](StageReport& st) {
    const RefineStats r = refine_near_curvature(_c.mesh, _c.tool, _c.features.face_patch, _c.tk(), _c.options.refinement);
    _c.report.refined_hexes = r.refined_hexes;
    st.counts = {{"marked_nodes", double(r.marked)}, {"closure_nodes", double(r.closure)},
                 {"refined_hexes", double(r.refined_hexes)}, {"new_hexes", double(r.new_hexes)},
                 {"min_radius_h", r.min_radius_h}};
  });
}

/// The input's boundary (patches, sharp curves, h) and its kernel; then the checks that mesh
/// and tool are of comparable scale, and the input's quality.
template <class Ctx>
void model_input_boundary(Ctx& _c) {
  _c.timed("boundary", [&](StageReport& st) {
    _c.boundary = build_boundary_model(_c.mesh, _c.options.feature_angle_deg);
    _c.boundary_kernel = std::make_unique<typename Ctx::Kernel>(_c.boundary.surface);
    _c.boundary_kernel->set_patches(_c.boundary.surface_face_patch, _c.boundary.n_patches);
    _c.report.h = _c.boundary.h;
    st.counts = {{"mesh_boundary_patches", double(_c.boundary.n_patches)}, {"mesh_sharp_curves", double(_c.boundary.sharp_curves.size())}};
  });
  _c.report.quality_in = _c.cells_quality(_c.live_cells());
  if (_c.report.quality_in.inverted > 0)
    _c.report.notice = std::to_string(_c.report.quality_in.inverted) + " input hexes are inverted or degenerate";
}

/// Lets go the tool faces narrower than CutOptions::min_feature x h near the mesh (Defeature.hh):
/// each is listed in the report with its width, and a notice says how many.
template <class Ctx>
void defeature_tool(Ctx& _c) {
  const double w = _c.options.min_feature * _c.h();
  if (!(w > 0)) return;
  _c.timed("defeature", [&](StageReport& st) {
    const Vec3 pad = Vec3::Constant(_c.h());
    const auto gone = defeature_narrow_patches(_c.features, _c.tool, w, _c.bk().bbox_min() - pad, _c.bk().bbox_max() + pad);
    st.counts = {{"let_go_faces", double(gone.size())}};
    if (gone.empty()) return;
    _c.tool_kernel->set_patches(_c.features.face_patch, _c.features.n_patches);
    for (const auto& g : gone) {
      char why[160];
      std::snprintf(why, sizeof why, "tool face %.2g h wide, narrower than the cells can follow (min feature %.2g h); merged into face %d",
                    g.width / _c.h(), _c.options.min_feature, g.into);
      _c.report.relaxed.push_back(RelaxedEntity{"let_go", "face", g.patch, g.at, why});
    }
    char note[120];
    std::snprintf(note, sizeof note, "%zu tool faces narrower than %.2g h let go (the report lists them)", gone.size(),
                  _c.options.min_feature);
    _c.report.notice = _c.report.notice.empty() ? note : _c.report.notice + "; " + note;
  });
}

}  // namespace internal
}  // namespace hexcut
