#pragma once
/// \file ResultCheck.hh
/// Is a cut result a mesh a solver can take? The four conditions of "valid first":
///  - no hex inverted or degenerate (scaled Jacobian <= 0 at one of Verdict's nine points, or a
///    collapsed edge);
///  - no hex of the changed region twisted (det J proven to change sign inside, Validity.hh);
///  - no hex centroid inside the tool;
///  - the boundary a closed 2-manifold: every boundary edge in exactly two boundary quads, no
///    quad shared by more than two hexes.
/// The check is independent of how the cut got there, so the cutter, the command line and the
/// tests all ask the same question.
#include <hexcut/Core/Parallel.hh>
#include <hexcut/Quality/QualityMetric.hh>
#include <hexcut/Quality/Validity.hh>
#include <algorithm>
#include <string>
#include <vector>

namespace hexcut {

struct ResultCheck {
  std::vector<CellHandle> inverted;     ///< SJ <= flat_sj at one of the nine points, or degenerate
  std::vector<CellHandle> poor;         ///< valid, but scoring below the acceptable (RelaxOptions)
  std::vector<CellHandle> twisted;      ///< valid at the nine points, folded inside
  std::vector<CellHandle> inside_tool;  ///< centroid inside the tool
  std::size_t nonmanifold_edges = 0;    ///< boundary edges not in exactly two boundary quads
  std::size_t overfull_faces = 0;       ///< quads shared by more than two hexes
  Vec3 nonmanifold_at = Vec3::Zero();   ///< one such place, for the message

  bool valid() const {
    return inverted.empty() && twisted.empty() && inside_tool.empty() && nonmanifold_edges == 0 && overfull_faces == 0;
  }
  /// Every hex that breaks a per-hex condition, sorted, each once.
  std::vector<CellHandle> bad_cells() const {
    std::vector<CellHandle> b(inverted);
    b.insert(b.end(), twisted.begin(), twisted.end());
    b.insert(b.end(), inside_tool.begin(), inside_tool.end());
    std::sort(b.begin(), b.end(), [](CellHandle x, CellHandle y) { return x.idx() < y.idx(); });
    b.erase(std::unique(b.begin(), b.end()), b.end());
    return b;
  }
};

/// Scaled Jacobian at or below which a hex counts as flat: det J is then a millionth of the
/// product of its edge lengths, i.e. the hex is flat to round-off of its own size (a solver's
/// stiffness matrix would be singular there), so it is as unusable as an inverted one.
constexpr double flat_sj = 1e-6;

/// True when a scaled Jacobian says the hex is unusable: NaN, flat or inverted, or Verdict's
/// sentinel for a zero-length edge.
inline bool sj_unusable(double _q) { return !(_q > flat_sj) || ScaledJacobian::is_degenerate(_q); }

/// True when a hex is unusable at Verdict's nine points (inverted, flat or with a collapsed edge).
inline bool hex_inverted(const std::array<Vec3, 8>& _p) {
  return sj_unusable(ScaledJacobian::evaluate(_p));
}

/// Checks the mesh. `_twist_cells`: the hexes to prove untwisted (the changed region; the
/// others are the input's own). `_tk`: the tool kernel (inside, do_intersect_box). A hex is
/// inverted by its scaled Jacobian whatever the metric; `_acceptable` is a score of `Quality`
/// below which a valid hex is poor.
template <class Quality = ScaledJacobian, class Mesh, class Kernel>
ResultCheck check_result(const Mesh& _m, const Kernel& _tk, const std::vector<CellHandle>& _twist_cells,
                         double _acceptable = 0.0) {
  ResultCheck R;
  std::vector<CellHandle> live;
  live.reserve(_m.n_cells());
  for (CellHandle c : _m.cells()) live.push_back(c);
  // per hex: 1 inverted, 2 centroid inside the tool, 4 poor
  std::vector<unsigned char> flag(live.size(), 0);
  const Vec3 lo = _tk.bbox_min(), hi = _tk.bbox_max();
  parallel_for(live.size(), [&](std::size_t i) {
    auto p = _m.cell_points(live[i]);
    const double q = ScaledJacobian::evaluate(p);
    if (sj_unusable(q)) flag[i] |= 1;
    else if ((std::is_same_v<Quality, ScaledJacobian> ? q : hex_score<Quality>(p)) < _acceptable) flag[i] |= 4;
    Vec3 bl = p[0], bh = p[0], g = Vec3::Zero();
    for (const auto& x : p) { bl = bl.cwiseMin(x); bh = bh.cwiseMax(x); g += x / 8.0; }
    if ((bh.array() < lo.array()).any() || (bl.array() > hi.array()).any()) return;
    // a hex the tool surface does not cross lies wholly on one side; its nodes decided that
    // side already (a kept hex has no node deep inside), so only crossed hexes need the test
    if (_tk.do_intersect_box(bl, bh) && _tk.inside(g)) flag[i] |= 2;
  });
  for (std::size_t i = 0; i < live.size(); ++i) {
    if (flag[i] & 1) R.inverted.push_back(live[i]);
    if (flag[i] & 2) R.inside_tool.push_back(live[i]);
    if (flag[i] & 4) R.poor.push_back(live[i]);
  }
  std::vector<unsigned char> tw(_twist_cells.size(), 0);
  parallel_for(_twist_cells.size(), [&](std::size_t i) {
    if (_m.is_deleted(_twist_cells[i])) return;
    auto p = _m.cell_points(_twist_cells[i]);
    tw[i] = !hex_inverted(p) && !hex_validity(p).valid;
  });
  for (std::size_t i = 0; i < tw.size(); ++i) if (tw[i]) R.twisted.push_back(_twist_cells[i]);

  // Manifold boundary, on the derived topology (current after deletion): a third hex on a
  // quad is kept there as a second face with the same nodes, so it shows up as a boundary quad
  // that duplicates another face, and its edges then miscount too.
  auto sorted_nodes = [&](FaceHandle f) {
    std::array<int, 4> k;
    for (int i = 0; i < 4; ++i) k[i] = _m.face_vertices(f)[i].idx();
    std::sort(k.begin(), k.end());
    return k;
  };
  for (EdgeHandle e : _m.edges()) {
    if (!_m.is_boundary(e)) continue;
    int nb = 0;
    for (FaceHandle f : _m.edge_faces(e)) nb += _m.is_boundary(f);
    if (nb != 2) {
      ++R.nonmanifold_edges;
      R.nonmanifold_at = _m.point(_m.edge_vertices(e)[0]);
    }
  }
  for (FaceHandle f : _m.boundary_faces()) {
    const auto k = sorted_nodes(f);
    EdgeHandle e = _m.find_edge(_m.face_vertices(f)[0], _m.face_vertices(f)[1]);
    if (!e.is_valid()) continue;
    for (FaceHandle g : _m.edge_faces(e))
      if (g != f && sorted_nodes(g) == k) {
        ++R.overfull_faces;
        R.nonmanifold_at = _m.point(_m.face_vertices(f)[0]);
        break;
      }
  }
  return R;
}

/// One line naming what is wrong and where (for the error message of an invalid cut), the
/// positions mapped by `_world` (the cut computes in a normalised frame).
template <class Mesh, class ToWorld>
std::string describe(const ResultCheck& _r, const Mesh& _m, ToWorld&& _world) {
  auto at = [&](CellHandle c) {
    const Vec3 g = _world(_m.cell_centroid(c));
    char b[96];
    std::snprintf(b, sizeof b, " (first at %.6g %.6g %.6g)", g.x(), g.y(), g.z());
    return std::string(b);
  };
  std::string s;
  auto add = [&](const std::string& _t) { s += (s.empty() ? "" : "; ") + _t; };
  if (!_r.inverted.empty()) add(std::to_string(_r.inverted.size()) + " inverted hexes" + at(_r.inverted[0]));
  if (!_r.twisted.empty()) add(std::to_string(_r.twisted.size()) + " twisted hexes" + at(_r.twisted[0]));
  if (!_r.inside_tool.empty()) add(std::to_string(_r.inside_tool.size()) + " hexes inside the tool" + at(_r.inside_tool[0]));
  if (_r.nonmanifold_edges || _r.overfull_faces) {
    char b[128];
    const Vec3 g = _world(_r.nonmanifold_at);
    std::snprintf(b, sizeof b, "non-manifold boundary: %zu edges, %zu faces (near %.6g %.6g %.6g)", _r.nonmanifold_edges,
                  _r.overfull_faces, g.x(), g.y(), g.z());
    add(b);
  }
  return s;
}
template <class Mesh>
std::string describe(const ResultCheck& _r, const Mesh& _m) {
  return describe(_r, _m, [](const Vec3& _p) { return _p; });
}

}  // namespace hexcut
