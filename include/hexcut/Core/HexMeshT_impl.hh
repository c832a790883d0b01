#pragma once
/// \file HexMeshT_impl.hh
/// Topology derivation and garbage collection of HexMeshT. Faces and edges are found by
/// bucketing by their smallest vertex id (linear time, no hashing), so 1M hexes take seconds.
#include <hexcut/Core/HexMeshT.hh>
#include <algorithm>
#include <cmath>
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

  // Free the old derived arrays first, so the build never holds two copies.
  release_topology();

  // ---- vertex -> cells, first: faces and edges are then found from the vertex stars ----
  vc_off_.assign(nv + 1, 0);
  for (int c = 0; c < nc; ++c) if (!cell_deleted_[c]) for (auto v : cells_[c]) ++vc_off_[v.idx()];
  detail::csr_offsets(vc_off_);
  vc_.resize(vc_off_[nv]);
  {
    std::vector<int> fill(vc_off_.begin(), vc_off_.end() - 1);
    for (int c = 0; c < nc; ++c) if (!cell_deleted_[c]) for (auto v : cells_[c]) vc_[fill[v.idx()]++] = CellHandle(c);
  }

  // ---- faces: each is found at its smallest vertex v, among the cells of v's star, and
  // matched by its other three vertices (numbering: by v, then those three, then cell) ----
  struct LocalFace { std::array<int, 3> rest; int cell; int local; };
  std::vector<LocalFace> fb;
  cell_faces_.assign(nc, {});
  // a block of n^3 hexes has 3n^3 + 3n^2 faces: reserving that avoids regrowth for compact meshes
  const double n13 = std::cbrt(double(nc));
  const std::size_t nf_guess = std::size_t(3.0 * nc + 3.0 * n13 * n13) + 16;
  faces_.reserve(nf_guess);
  face_cells_.reserve(nf_guess);
  for (int v = 0; v < nv; ++v) {
    fb.clear();
    for (int i = vc_off_[v]; i < vc_off_[v + 1]; ++i) {
      const int c = vc_[i].idx();
      for (int l = 0; l < 6; ++l) {
        std::array<int, 4> k;
        for (int j = 0; j < 4; ++j) k[j] = cells_[c][LF[l][j]].idx();
        if (std::min(std::min(k[0], k[1]), std::min(k[2], k[3])) != v) continue;
        std::sort(k.begin(), k.end());
        fb.push_back(LocalFace{{k[1], k[2], k[3]}, c, l});
      }
    }
    std::sort(fb.begin(), fb.end(), [](const LocalFace& x, const LocalFace& y) {
      return x.rest != y.rest ? x.rest < y.rest : x.cell < y.cell;
    });
    for (auto it = fb.begin(); it != fb.end();) {
      auto jt = it + 1;
      while (jt != fb.end() && jt->rest == it->rest) ++jt;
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
  if (faces_.capacity() > faces_.size() + faces_.size() / 8) { faces_.shrink_to_fit(); face_cells_.shrink_to_fit(); }

  // ---- edges: the same at the smaller end vertex (numbering: by it, then the other end) ----
  std::vector<int> eb;  // far ends of the edges leaving v towards larger vertices
  edges_.reserve(std::size_t(nv) * 3 + 16);
  for (int v = 0; v < nv; ++v) {
    eb.clear();
    for (int i = vc_off_[v]; i < vc_off_[v + 1]; ++i) {
      const int c = vc_[i].idx();
      for (int l = 0; l < 12; ++l) {
        int a = cells_[c][LE[l][0]].idx(), b = cells_[c][LE[l][1]].idx();
        if (std::min(a, b) == v) eb.push_back(std::max(a, b));
      }
    }
    std::sort(eb.begin(), eb.end());
    eb.erase(std::unique(eb.begin(), eb.end()), eb.end());
    for (int o : eb) edges_.push_back({VertexHandle(v), VertexHandle(o)});
  }
  std::vector<int>().swap(eb);
  if (edges_.capacity() > edges_.size() + edges_.size() / 8) edges_.shrink_to_fit();
  const int ne = int(edges_.size());
  const int nf = int(faces_.size());

  // ---- vertex -> edges ----
  ve_off_.assign(nv + 1, 0);
  for (auto& e : edges_) { ++ve_off_[e[0].idx()]; ++ve_off_[e[1].idx()]; }
  detail::csr_offsets(ve_off_);
  ve_.resize(ve_off_[nv]);
  {
    std::vector<int> fill(ve_off_.begin(), ve_off_.end() - 1);
    for (int e = 0; e < ne; ++e) for (auto v : edges_[e]) ve_[fill[v.idx()]++] = EdgeHandle(e);
  }
  // ---- edge -> faces: edges are numbered by (smaller end, other end), so a face side's edge
  // is found among the few edges starting at its smaller end; a counting pass builds the CSR ----
  std::vector<int> e_first(nv + 1, 0);
  for (auto& e : edges_) ++e_first[e[0].idx()];
  detail::csr_offsets(e_first);
  auto edge_of = [&](int _a, int _b) {
    if (_a > _b) std::swap(_a, _b);
    for (int e = e_first[_a]; e < e_first[_a + 1]; ++e) if (edges_[e][1].idx() == _b) return e;
    return -1;  // not reached: every face side is a cell edge
  };
  ef_off_.assign(ne + 1, 0);
  for (int f = 0; f < nf; ++f)
    for (int i = 0; i < 4; ++i) ++ef_off_[edge_of(faces_[f][i].idx(), faces_[f][(i + 1) % 4].idx())];
  detail::csr_offsets(ef_off_);
  ef_.resize(std::size_t(ef_off_[ne]));
  {
    std::vector<int> fill(ef_off_.begin(), ef_off_.end() - 1);
    for (int f = 0; f < nf; ++f)
      for (int i = 0; i < 4; ++i) ef_[fill[edge_of(faces_[f][i].idx(), faces_[f][(i + 1) % 4].idx())]++] = FaceHandle(f);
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
void HexMeshT<Traits>::release_topology() {
  topology_valid_ = false;
  std::vector<FaceVertices>().swap(faces_);
  std::vector<std::array<CellHandle, 2>>().swap(face_cells_);
  std::vector<std::array<FaceHandle, 6>>().swap(cell_faces_);
  std::vector<std::array<VertexHandle, 2>>().swap(edges_);
  std::vector<int>().swap(vc_off_);
  std::vector<int>().swap(ve_off_);
  std::vector<int>().swap(ef_off_);
  std::vector<CellHandle>().swap(vc_);
  std::vector<EdgeHandle>().swap(ve_);
  std::vector<FaceHandle>().swap(ef_);
  std::vector<FaceHandle>().swap(boundary_faces_);
  std::vector<unsigned char>().swap(edge_boundary_);
  std::vector<unsigned char>().swap(vertex_boundary_);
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
  release_topology();
  // compact in place: new indices never exceed old ones
  for (int v = 0; v < nv; ++v) if (vmap[v] >= 0) points_[vmap[v]] = points_[v];
  points_.resize(nvn);
  points_.shrink_to_fit();
  for (int c = 0; c < nc; ++c)
    if (cmap[c] >= 0) for (int i = 0; i < 8; ++i) cells_[cmap[c]][i] = VertexHandle(vmap[cells_[c][i].idx()]);
  cells_.resize(ncn);
  cells_.shrink_to_fit();
  cell_deleted_.assign(ncn, 0);
  n_deleted_cells_ = 0;
  vprops_.compact(vmap, nvn);
  cprops_.compact(cmap, ncn);
  update_topology();
  return vmap;
}

} // namespace hexcut
