#pragma once
/// \file HexMeshT_impl.hh
/// Topology derivation and garbage collection of HexMeshT. Faces and edges are found by
/// bucketing by their smallest vertex id (linear time, no hashing), so 1M hexes take seconds.
#include <hexcut/Core/HexMeshT.hh>
#include <algorithm>
#include <utility>

namespace hexcut {

namespace detail {
/// Counting-sort style CSR: offsets from counts.
inline void csr_offsets(std::vector<int>& _off) {
  int run = 0;
  for (auto& o : _off) { int c = o; o = run; run += c; }
}
} // namespace detail

template <class Traits>
void HexMeshT<Traits>::update_topology() {
  const int nv = int(points_.size());
  const int nc = int(cells_.size());
  constexpr auto LF = hex_faces();
  constexpr auto LE = hex_edges();

  // ---- faces: bucket every local face by its smallest vertex, then match sorted keys ----
  struct LocalFace { std::array<int, 3> rest; int cell; int local; };
  std::vector<int> fb_off(nv + 1, 0);
  for (int c = 0; c < nc; ++c) {
    if (cell_deleted_[c]) continue;
    for (auto& lf : LF) {
      int m = cells_[c][lf[0]].idx();
      for (int k = 1; k < 4; ++k) m = std::min(m, cells_[c][lf[k]].idx());
      ++fb_off[m];
    }
  }
  detail::csr_offsets(fb_off);
  std::vector<LocalFace> fb(fb_off[nv]);
  {
    std::vector<int> fill(fb_off.begin(), fb_off.end() - 1);
    for (int c = 0; c < nc; ++c) {
      if (cell_deleted_[c]) continue;
      for (int l = 0; l < 6; ++l) {
        std::array<int, 4> k;
        for (int i = 0; i < 4; ++i) k[i] = cells_[c][LF[l][i]].idx();
        std::sort(k.begin(), k.end());
        fb[fill[k[0]]++] = LocalFace{{k[1], k[2], k[3]}, c, l};
      }
    }
  }
  faces_.clear();
  face_cells_.clear();
  cell_faces_.assign(nc, {});
  boundary_faces_.clear();
  faces_.reserve(std::size_t(nc) * 3 + 16);
  face_cells_.reserve(std::size_t(nc) * 3 + 16);
  for (int v = 0; v < nv; ++v) {
    auto b = fb.begin() + fb_off[v], e = fb.begin() + fb_off[v + 1];
    std::sort(b, e, [](const LocalFace& x, const LocalFace& y) {
      return x.rest != y.rest ? x.rest < y.rest : x.cell < y.cell;
    });
    for (auto it = b; it != e;) {
      auto jt = it + 1;
      while (jt != e && jt->rest == it->rest) ++jt;
      // it..jt share a face: 1 = boundary, 2 = interior; more is a non-manifold input (kept as
      // separate faces so nothing is lost; readers reject such meshes before they get here).
      for (auto p = it; p != jt; p += 2) {
        FaceHandle fh(int(faces_.size()));
        FaceVertices fv;
        for (int i = 0; i < 4; ++i) fv[i] = cells_[p->cell][LF[p->local][i]];
        faces_.push_back(fv);
        std::array<CellHandle, 2> fc{CellHandle(p->cell), CellHandle()};
        cell_faces_[p->cell][p->local] = fh;
        if (p + 1 != jt) {
          fc[1] = CellHandle((p + 1)->cell);
          cell_faces_[(p + 1)->cell][(p + 1)->local] = fh;
        } else {
          boundary_faces_.push_back(fh);
        }
        face_cells_.push_back(fc);
        if (p + 1 == jt) break;
      }
      it = jt;
    }
  }
  std::vector<LocalFace>().swap(fb);

  // ---- edges: same bucketing by the smaller vertex ----
  struct LocalEdge { int other; int cell; int local; };
  std::vector<int> eb_off(nv + 1, 0);
  for (int c = 0; c < nc; ++c) {
    if (cell_deleted_[c]) continue;
    for (auto& le : LE) ++eb_off[std::min(cells_[c][le[0]].idx(), cells_[c][le[1]].idx())];
  }
  detail::csr_offsets(eb_off);
  std::vector<LocalEdge> eb(eb_off[nv]);
  {
    std::vector<int> fill(eb_off.begin(), eb_off.end() - 1);
    for (int c = 0; c < nc; ++c) {
      if (cell_deleted_[c]) continue;
      for (int l = 0; l < 12; ++l) {
        int a = cells_[c][LE[l][0]].idx(), b = cells_[c][LE[l][1]].idx();
        if (a > b) std::swap(a, b);
        eb[fill[a]++] = LocalEdge{b, c, l};
      }
    }
  }
  edges_.clear();
  cell_edges_.assign(nc, {});
  for (int v = 0; v < nv; ++v) {
    auto b = eb.begin() + eb_off[v], e = eb.begin() + eb_off[v + 1];
    std::sort(b, e, [](const LocalEdge& x, const LocalEdge& y) { return x.other != y.other ? x.other < y.other : x.cell < y.cell; });
    for (auto it = b; it != e;) {
      EdgeHandle eh(int(edges_.size()));
      edges_.push_back({VertexHandle(v), VertexHandle(it->other)});
      auto jt = it;
      while (jt != e && jt->other == it->other) { cell_edges_[jt->cell][jt->local] = eh; ++jt; }
      it = jt;
    }
  }
  std::vector<LocalEdge>().swap(eb);
  const int ne = int(edges_.size());
  const int nf = int(faces_.size());

  // ---- vertex -> cells ----
  vc_off_.assign(nv + 1, 0);
  for (int c = 0; c < nc; ++c) if (!cell_deleted_[c]) for (auto v : cells_[c]) ++vc_off_[v.idx()];
  detail::csr_offsets(vc_off_);
  vc_.resize(vc_off_[nv]);
  {
    std::vector<int> fill(vc_off_.begin(), vc_off_.end() - 1);
    for (int c = 0; c < nc; ++c) if (!cell_deleted_[c]) for (auto v : cells_[c]) vc_[fill[v.idx()]++] = CellHandle(c);
  }
  // ---- vertex -> edges ----
  ve_off_.assign(nv + 1, 0);
  for (auto& e : edges_) { ++ve_off_[e[0].idx()]; ++ve_off_[e[1].idx()]; }
  detail::csr_offsets(ve_off_);
  ve_.resize(ve_off_[nv]);
  {
    std::vector<int> fill(ve_off_.begin(), ve_off_.end() - 1);
    for (int e = 0; e < ne; ++e) for (auto v : edges_[e]) ve_[fill[v.idx()]++] = EdgeHandle(e);
  }
  // ---- edge -> faces: each unique face lists its four edges once (from its owner cell's
  // local edges), so a counting pass builds the CSR without sorting ----
  static const std::array<std::array<int, 4>, 6> face_local_edges = [LF, LE] {
    std::array<std::array<int, 4>, 6> r{};
    for (int f = 0; f < 6; ++f)
      for (int i = 0; i < 4; ++i) {
        int a = LF[f][i], b = LF[f][(i + 1) % 4];
        for (int l = 0; l < 12; ++l)
          if ((LE[l][0] == a && LE[l][1] == b) || (LE[l][0] == b && LE[l][1] == a)) r[f][i] = l;
      }
    return r;
  }();
  std::vector<std::pair<int, int>> face_owner(nf);  // (cell, local face) of each face's first cell
  for (int c = 0; c < nc; ++c) {
    if (cell_deleted_[c]) continue;
    for (int l = 0; l < 6; ++l) {
      int f = cell_faces_[c][l].idx();
      if (face_cells_[f][0].idx() == c) face_owner[f] = {c, l};
    }
  }
  ef_off_.assign(ne + 1, 0);
  for (int f = 0; f < nf; ++f)
    for (int i = 0; i < 4; ++i) ++ef_off_[cell_edges_[face_owner[f].first][face_local_edges[face_owner[f].second][i]].idx()];
  detail::csr_offsets(ef_off_);
  ef_.resize(std::size_t(ef_off_[ne]));
  {
    std::vector<int> fill(ef_off_.begin(), ef_off_.end() - 1);
    for (int f = 0; f < nf; ++f)
      for (int i = 0; i < 4; ++i) {
        int e = cell_edges_[face_owner[f].first][face_local_edges[face_owner[f].second][i]].idx();
        ef_[fill[e]++] = FaceHandle(f);
      }
  }

  // ---- boundary flags ----
  edge_boundary_.assign(ne, 0);
  vertex_boundary_.assign(nv, 0);
  for (FaceHandle f : boundary_faces_) for (auto v : faces_[f.idx()]) vertex_boundary_[v.idx()] = 1;
  for (int e = 0; e < ne; ++e)
    for (int i = ef_off_[e]; i < ef_off_[e + 1]; ++i)
      if (!face_cells_[ef_[i].idx()][1].is_valid()) { edge_boundary_[e] = 1; break; }

  fprops_.resize(nf);
  eprops_.resize(ne);
  topology_valid_ = true;
}

template <class Traits>
std::vector<int> HexMeshT<Traits>::garbage_collection() {
  const int nv = int(points_.size());
  const int nc = int(cells_.size());
  std::vector<int> cmap(nc, -1), vmap(nv, -1);
  int ncn = 0;
  for (int c = 0; c < nc; ++c) if (!cell_deleted_[c]) { cmap[c] = ncn++; for (auto v : cells_[c]) vmap[v.idx()] = 0; }
  int nvn = 0;
  for (int v = 0; v < nv; ++v) if (vmap[v] == 0) vmap[v] = nvn++;
  std::vector<Point> np(nvn);
  for (int v = 0; v < nv; ++v) if (vmap[v] >= 0) np[vmap[v]] = points_[v];
  points_.swap(np);
  std::vector<CellVertices> ncells(ncn);
  for (int c = 0; c < nc; ++c)
    if (cmap[c] >= 0) for (int i = 0; i < 8; ++i) ncells[cmap[c]][i] = VertexHandle(vmap[cells_[c][i].idx()]);
  cells_.swap(ncells);
  cell_deleted_.assign(ncn, 0);
  n_deleted_cells_ = 0;
  vprops_.compact(vmap, nvn);
  cprops_.compact(cmap, ncn);
  update_topology();
  return vmap;
}

} // namespace hexcut
