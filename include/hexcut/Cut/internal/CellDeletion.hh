#pragma once
/// \file CellDeletion.hh
/// Stage 3 of the paper, decided early: which hexes lie inside the tool (see classify_cells);
/// then the kept set is repaired so its boundary stays a manifold (no two
/// kept groups touching only at an edge or a node, no pinched cavity), because pillowing and
/// the evaluator's closed-boundary check both need a manifold surface. The cells are actually
/// removed after pillowing, by delete_marked_cells().
#include <hexcut/Core/HexMeshT.hh>
#include <hexcut/Core/Parallel.hh>
#include <algorithm>
#include <type_traits>

namespace hexcut {

struct CellDeletionResult {
  std::vector<unsigned char> remove;  ///< per cell handle: 1 = inside the tool, deleted
  std::size_t n_inside = 0;           ///< centroids inside the tool
  std::size_t n_restored = 0;         ///< inside hexes kept to keep the boundary manifold
  std::size_t n_thin = 0;             ///< hexes kept because they hold a thin wall
  std::size_t n_centre = 0;           ///< of the deleted, those with no deep node but the centre inside
  std::size_t n_dropped = 0;          ///< kept hexes deleted to keep the boundary manifold
};

namespace detail {
/// Number of face-connected groups among the cells of _v's star that satisfy _pred.
template <class Mesh, class Pred>
int star_components(const Mesh& _m, VertexHandle _v, Pred _pred, std::vector<CellHandle>* _smallest = nullptr) {
  auto star = _m.vertex_cells(_v);
  std::vector<int> comp(star.size(), -1);
  int nc = 0;
  std::vector<std::vector<CellHandle>> groups;
  for (std::size_t i = 0; i < star.size(); ++i) {
    if (comp[i] >= 0 || !_pred(star[i])) continue;
    groups.emplace_back();
    std::vector<std::size_t> stack{i};
    comp[i] = nc;
    while (!stack.empty()) {
      std::size_t k = stack.back();
      stack.pop_back();
      groups.back().push_back(star[k]);
      for (FaceHandle f : _m.cell_faces(star[k])) {
        bool has_v = false;
        for (auto fv : _m.face_vertices(f)) has_v |= fv == _v;
        if (!has_v) continue;
        CellHandle o = _m.face_other_cell(f, star[k]);
        if (!o.is_valid()) continue;
        for (std::size_t j = 0; j < star.size(); ++j)
          if (star[j] == o && comp[j] < 0 && _pred(o)) { comp[j] = nc; stack.push_back(j); }
      }
    }
    ++nc;
  }
  if (_smallest && nc > 1) {
    std::size_t best = 0;
    for (std::size_t g = 1; g < groups.size(); ++g) if (groups[g].size() < groups[best].size()) best = g;
    *_smallest = groups[best];
  }
  return nc;
}
}  // namespace detail

/// Marks the hexes to delete: those with a node deeper than `_depth` inside the tool.
/// `_depth_of(p)` returns how far p lies inside the tool (<= 0 outside).
///
/// Why nodes and not centroids: every kept node is then outside the tool or within `_depth`
/// of its surface, so the new surface only ever moves into the deleted space (kept hexes are
/// stretched, never crushed), a shallow cut (chamfer, dimple) still deletes the hexes it
/// crosses, and no kept input boundary face is left on the tool. The cut surface is then made
/// of inner faces only, each with at most one edge on a smooth intersection line; a boundary
/// face on the cut would have corner quads with two edges on the line, which flatten into
/// degenerate hexes once those edges lie on the curve.
///
/// `_thin(c)` (optional): whether hex c, marked by that rule, holds material the tool leaves as
/// a wall thinner than the cells (a fin, a rib between two pockets). Such a hex is kept: where
/// a wall is a cell or two thick and crosses the grid at an angle, no column of hexes has all
/// its nodes within `_depth` of the wall, and the node rule would cut the wall through.
///
/// `_centre_inside(c)` (optional): whether hex c's centre lies inside the tool. Such a hex goes
/// too, whatever its nodes (a fin or a spike of the tool thinner than the cells passes between
/// them): the result check calls a hex whose centre is inside the tool invalid, and this stage
/// must answer the same question the same way. The repair below never brings such a hex back.
template <class Mesh, class Thin, class CentreInside>
CellDeletionResult classify_cells(const Mesh& _m, const std::vector<double>& _node_depth, double _depth, Thin&& _thin,
                                  CentreInside&& _centre_inside) {
  CellDeletionResult R;
  R.remove.assign(_m.n_cells_storage(), 0);
  std::vector<CellHandle> marked, others;
  for (CellHandle c : _m.cells()) {
    bool in = false;
    for (VertexHandle v : _m.cell_vertices(c)) in = in || _node_depth[v.idx()] > _depth;
    (in ? marked : others).push_back(c);
  }
  std::vector<unsigned char> centre_in(others.size(), 0);
  parallel_for(others.size(), [&](std::size_t i) { centre_in[i] = _centre_inside(others[i]) ? 1 : 0; });
  std::vector<unsigned char> pinned(_m.n_cells_storage(), 0);  // centre inside: never restored
  for (std::size_t i = 0; i < others.size(); ++i)
    if (centre_in[i]) { marked.push_back(others[i]); pinned[others[i].idx()] = 1; ++R.n_centre; }
  std::vector<unsigned char> thin(marked.size(), 0);
  parallel_for(marked.size(), [&](std::size_t i) { thin[i] = _thin(marked[i]) ? 1 : 0; });
  for (std::size_t i = 0; i < marked.size(); ++i) {
    if (thin[i] && !pinned[marked[i].idx()]) { ++R.n_thin; continue; }
    R.remove[marked[i].idx()] = 1;
    ++R.n_inside;
  }
  // Repair: where kept cells around a node fall into several groups, or (inside the mesh) the
  // deleted ones do, restore the smallest deleted group. Restoring only ever adds cells, so
  // this terminates. Only nodes of deleted cells can need it, then only nodes of restored ones.
  auto kept = [&](CellHandle c) { return !R.remove[c.idx()]; };
  auto gone = [&](CellHandle c) { return R.remove[c.idx()] != 0; };
  std::vector<int> stamp(_m.n_vertices(), -1), work;
  auto enqueue = [&](CellHandle c, int pass) {
    for (VertexHandle v : _m.cell_vertices(c))
      if (stamp[v.idx()] != pass) { stamp[v.idx()] = pass; work.push_back(v.idx()); }
  };
  for (CellHandle c : _m.cells()) if (R.remove[c.idx()]) enqueue(c, 0);
  for (int pass = 0; !work.empty() && pass < 50; ++pass) {
    std::vector<int> todo;
    todo.swap(work);
    std::sort(todo.begin(), todo.end());  // index order, as a full sweep would go
    for (int vi : todo) {
      VertexHandle v(vi);
      auto star = _m.vertex_cells(v);
      bool any_k = false, any_r = false;
      for (CellHandle c : star) (kept(c) ? any_k : any_r) = true;
      if (!any_k || !any_r) continue;
      std::vector<CellHandle> small;
      int nk = detail::star_components(_m, v, kept);
      int nr = detail::star_components(_m, v, gone, &small);
      // Restoring brings deleted hexes back; where one of them has its centre inside the tool
      // that would leave it inside, so the kept hexes of the star go instead (the deleted
      // region then meets itself through v, a manifold again).
      auto pinned_in = [&](const auto& _cells) {
        for (CellHandle c : _cells) if (gone(c) && pinned[c.idx()]) return true;
        return false;
      };
      auto drop_kept = [&] {
        for (CellHandle c : star)
          if (kept(c)) { R.remove[c.idx()] = 1; pinned[c.idx()] = 1; ++R.n_dropped; enqueue(c, pass + 1); }
      };
      if (nk > 1) {
        // several kept groups meet only at v: restore all deleted cells of the star
        if (pinned_in(star)) drop_kept();
        else for (CellHandle c : star) if (gone(c)) { R.remove[c.idx()] = 0; ++R.n_restored; enqueue(c, pass + 1); }
      } else if (nr > 1 && !_m.is_boundary(v)) {
        if (pinned_in(small)) drop_kept();
        else for (CellHandle c : small) { R.remove[c.idx()] = 0; ++R.n_restored; enqueue(c, pass + 1); }
      }
    }
  }
  return R;
}

template <class Mesh, class Thin>
CellDeletionResult classify_cells(const Mesh& _m, const std::vector<double>& _node_depth, double _depth, Thin&& _thin) {
  return classify_cells(_m, _node_depth, _depth, _thin, [](CellHandle) { return false; });
}
template <class Mesh>
CellDeletionResult classify_cells(const Mesh& _m, const std::vector<double>& _node_depth, double _depth) {
  return classify_cells(_m, _node_depth, _depth, [](CellHandle) { return false; });
}

/// The same with `_depth_of(p)`, how far p lies inside the tool (<= 0 outside), per node.
template <class Mesh, class Depth, class = std::enable_if_t<std::is_invocable_v<Depth, const Vec3&>>>
CellDeletionResult classify_cells(const Mesh& _m, Depth&& _depth_of, double _depth) {
  std::vector<double> d(_m.n_vertices());
  parallel_for(_m.n_vertices(), [&](std::size_t v) { d[v] = _depth_of(_m.point(VertexHandle(int(v)))); });
  return classify_cells(_m, d, _depth);
}

/// Deletes the marked cells and compacts the mesh; returns the old->new vertex map.
template <class Mesh>
std::vector<int> delete_marked_cells(Mesh& _m, const std::vector<unsigned char>& _remove) {
  for (std::size_t c = 0; c < _remove.size() && c < _m.n_cells_storage(); ++c)
    if (_remove[c]) _m.delete_cell(CellHandle(int(c)));
  return _m.garbage_collection();
}

}  // namespace hexcut
