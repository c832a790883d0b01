#pragma once
/// \file Pillowing.hh
/// Stage 4 (Mitchell and Tautges' pillowing, as the paper applies it): one layer of hexes along
/// the whole cut surface Q. Every Q node v gets a twin v' at its matched position (on the tool);
/// each Q quad (a,b,c,d) becomes the hex (a,b,c,d,a',b',c',d'). The kept hexes keep v, which
/// moves half way toward the centroid of its kept hexes, so no kept hex has two faces on the
/// new boundary (no doublets) and every new boundary node has an inner node free to move.
/// Rim twins stay on the input boundary (their patch or sharp curve).
#include <hexcut/Cut/internal/CellDeletion.hh>
#include <hexcut/Cut/internal/EdgeRings.hh>
#include <hexcut/Cut/internal/Matching.hh>

namespace hexcut {

enum class PillowMode { Auto, Always, Never };

struct PillowResult {
  std::size_t n_new_hexes = 0, n_new_nodes = 0;
  std::vector<NodeConstraint> constraint;  ///< per vertex of the pillowed mesh
  std::vector<unsigned char> active;       ///< per vertex: may move in smoothing
};

namespace detail {
/// Projects a point onto what constraint _c binds it to in the input boundary.
template <class Mesh, class BKernel>
Vec3 project_on_boundary(const BoundaryModelT<Mesh>& _bm, const BKernel& _bk, const NodeConstraint& _c, const Vec3& _p,
                         const Vec3& _orig) {
  switch (_c.kind) {
    case NodeConstraint::MeshPatch: return _bk.closest_on_patch(_p, _c.id).point;
    case NodeConstraint::MeshCurve: return _bm.sharp_curves[_c.id].project(_p).point;
    case NodeConstraint::Fixed: return _orig;
    default: return _p;
  }
}
}  // namespace detail

/// Whether two of the curves leaving one junction (unit tangents `_dirs`, pointing away from
/// it) meet at a narrow angle: one whose sine is below `_target_sj`. The pillow hex spanning
/// that angle has a scaled Jacobian of at most its sine there, so with the hex's inner node
/// held on the boundary the smoother cannot reach `_target_sj` (SmoothingOptions::target_min).
inline bool narrow_junction(const std::vector<Vec3>& _dirs, double _target_sj) {
  const double t = std::min(1.0, std::max(0.0, _target_sj));
  const double cos_limit = std::sqrt(1.0 - t * t);  // cos(asin t): the widest narrow angle
  for (std::size_t i = 0; i < _dirs.size(); ++i)
    for (std::size_t j = i + 1; j < _dirs.size(); ++j)
      if (_dirs[i].dot(_dirs[j]) > cos_limit) return true;
  return false;
}

/// `_narrow_junction(point)`: whether intersection lines meet at NAGES point `point` at a
/// narrow angle (narrow_junction above).
template <class Mesh, class BKernel, class Narrow>
PillowResult pillow(Mesh& _m, const BoundaryModelT<Mesh>& _bm, const BKernel& _bk, const CutSurface& _Q,
                    const MatchState& _S, const std::vector<unsigned char>& _remove, PillowMode _mode, int _rings,
                    Narrow&& _narrow_junction) {
  PillowResult R;
  const std::size_t nv0 = _m.n_vertices();
  R.constraint.assign(nv0, NodeConstraint{});
  for (std::size_t v = 0; v < nv0 && v < _bm.vertex_constraint.size(); ++v) R.constraint[v] = _bm.vertex_constraint[v];
  const bool do_pillow = _mode != PillowMode::Never && !_Q.empty();
  std::vector<Vec3> inner(_Q.nodes.size());
  for (std::size_t n = 0; n < _Q.nodes.size(); ++n) {
    VertexHandle v = _Q.nodes[n];
    if (!do_pillow) { inner[n] = _S.target[n]; continue; }
    Vec3 c(0, 0, 0);
    int k = 0;
    for (CellHandle ch : _m.vertex_cells(v)) {
      if (_remove[ch.idx()]) continue;
      for (auto& p : _m.cell_points(ch)) c += p / 8.0;
      ++k;
    }
    Vec3 p = k ? Vec3(_S.target[n] + 0.5 * (c / k - _S.target[n])) : _m.point(v);
    inner[n] = _m.is_boundary(v) ? detail::project_on_boundary(_bm, _bk, R.constraint[v.idx()], p, _m.point(v)) : p;
  }
  // the active region: nodes within _rings edges of Q (computed on the input topology)
  R.active.assign(nv0, 0);
  {
    const std::vector<int> ring = edge_rings(_m, _Q.nodes, _rings);
    for (std::size_t v = 0; v < nv0; ++v) R.active[v] = ring[v] >= 0;
  }
  if (!do_pillow) {
    // matched nodes move themselves; no layer is inserted
    for (std::size_t n = 0; n < _Q.nodes.size(); ++n) {
      _m.set_point(_Q.nodes[n], _S.target[n]);
      R.constraint[_Q.nodes[n].idx()] = _S.constraint[n];
    }
    return R;
  }
  // exact room for the layer: a vector growing by doubling would hold 3x the cells for a moment
  _m.reserve(_m.n_vertices() + _Q.nodes.size(), _m.n_cells_storage() + _Q.quads.size());
  std::vector<VertexHandle> twin(_Q.nodes.size());
  for (std::size_t n = 0; n < _Q.nodes.size(); ++n) {
    twin[n] = _m.add_vertex(_S.target[n]);
    _m.copy_properties(_Q.nodes[n], twin[n]);
    R.constraint.push_back(_S.constraint[n]);
    R.active.push_back(1);
  }
  for (std::size_t n = 0; n < _Q.nodes.size(); ++n) {
    _m.set_point(_Q.nodes[n], inner[n]);
    // A junction on a sharp edge of the input where the intersection lines meet at a narrow
    // angle (a chamfer running out): its inner twin may leave the boundary a little, else
    // its pillow edge runs along the sharp edge and flattens the hex there.
    if (_Q.rim_node[n] && _S.constraint[n].kind == NodeConstraint::Fixed &&
        R.constraint[_Q.nodes[n].idx()].kind == NodeConstraint::MeshCurve && _narrow_junction(_S.constraint[n].id))
      R.constraint[_Q.nodes[n].idx()].kind = NodeConstraint::NearBoundary;  // keeps its curve id
  }
  for (std::size_t q = 0; q < _Q.quads.size(); ++q) {
    const auto& qv = _Q.quads[q];
    typename Mesh::CellVertices cv;
    for (int i = 0; i < 4; ++i) {
      cv[i] = qv[i];
      cv[i + 4] = twin[_Q.node_index[qv[i].idx()]];
    }
    CellHandle nc = _m.add_cell(cv);
    _m.copy_properties(_Q.kept_cell[q], nc);
  }
  R.n_new_hexes = _Q.quads.size();
  R.n_new_nodes = _Q.nodes.size();
  return R;
}

}  // namespace hexcut
