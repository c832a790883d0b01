#pragma once
/// \file CutSurface.hh
/// The quads that become the new boundary (the paper's Q): faces between a kept and a deleted
/// hex, and input boundary faces of kept hexes whose centre the tool removes (a shallow cut,
/// like a chamfer, that deletes no hex; `_removed(centre, boundary face index)`, BoundarySide.hh). Each quad is oriented outward from its kept hex. The
/// rim is where Q meets the untouched boundary: those nodes end on the intersection lines.
#include <hexcut/Cut/internal/BoundaryModel.hh>
#include <unordered_map>

namespace hexcut {

struct CutSurface {
  std::vector<std::array<VertexHandle, 4>> quads;  ///< outward from the kept hex
  std::vector<CellHandle> kept_cell;               ///< the kept hex of each quad
  std::vector<int> bface;                          ///< input boundary face index, or -1 for an inner face
  std::vector<VertexHandle> nodes;                 ///< all Q nodes, sorted
  std::vector<int> node_index;                     ///< vertex -> index in nodes, or -1
  std::vector<std::array<int, 2>> edges;           ///< Q edges as node indices
  std::vector<int> edge_nq;                        ///< number of Q quads on each edge
  std::vector<std::array<int, 4>> quad_edges;      ///< edge indices of each quad (edge i joins corners i, i+1)
  std::vector<std::vector<int>> node_edges;        ///< per node, incident edge indices
  std::vector<std::vector<int>> edge_quads;        ///< per edge, incident quads
  std::vector<unsigned char> rim_node;             ///< per node: on the rim
  std::vector<std::vector<int>> node_quads;        ///< per node, the quads around it
  std::vector<Vec3> quad_normal;                   ///< unit normal of each quad (input positions)
  bool is_rim_edge(int _e) const { return edge_nq[_e] == 1; }
  int other(int _e, int _n) const { return edges[_e][0] == _n ? edges[_e][1] : edges[_e][0]; }
  bool empty() const { return quads.empty(); }
};

template <class Mesh, class Removed>
CutSurface build_cut_surface(const Mesh& _m, const BoundaryModelT<Mesh>& _bm, const std::vector<unsigned char>& _remove,
                             Removed&& _removed) {
  CutSurface Q;
  constexpr auto LF = Mesh::hex_faces();
  for (CellHandle c : _m.cells()) {
    if (_remove[c.idx()]) continue;
    const auto& cf = _m.cell_faces(c);
    for (int l = 0; l < 6; ++l) {
      FaceHandle f = cf[l];
      CellHandle o = _m.face_other_cell(f, c);
      int bi = -1;
      if (o.is_valid()) {
        if (!_remove[o.idx()]) continue;
      } else {
        bi = _bm.bface_index(f);
        Vec3 cen(0, 0, 0);
        for (auto v : _m.face_vertices(f)) cen += _m.point(v) / 4.0;
        if (bi < 0 || !_removed(cen, std::size_t(bi))) continue;
      }
      std::array<VertexHandle, 4> q;
      for (int i = 0; i < 4; ++i) q[i] = _m.cell_vertices(c)[LF[l][i]];
      Q.quads.push_back(q);
      Q.kept_cell.push_back(c);
      Q.bface.push_back(bi);
    }
  }
  Q.node_index.assign(_m.n_vertices(), -1);
  for (auto& q : Q.quads) for (auto v : q) Q.node_index[v.idx()] = 0;
  for (VertexHandle v : _m.vertices()) if (Q.node_index[v.idx()] == 0) { Q.node_index[v.idx()] = int(Q.nodes.size()); Q.nodes.push_back(v); }
  Q.node_edges.assign(Q.nodes.size(), {});
  std::unordered_map<std::uint64_t, int> emap;
  Q.quad_edges.resize(Q.quads.size());
  for (std::size_t qi = 0; qi < Q.quads.size(); ++qi) {
    for (int i = 0; i < 4; ++i) {
      int a = Q.node_index[Q.quads[qi][i].idx()], b = Q.node_index[Q.quads[qi][(i + 1) % 4].idx()];
      std::uint64_t key = (std::uint64_t(std::min(a, b)) << 32) | std::uint64_t(std::max(a, b));
      auto it = emap.find(key);
      int e;
      if (it == emap.end()) {
        e = int(Q.edges.size());
        emap.emplace(key, e);
        Q.edges.push_back({a, b});
        Q.edge_nq.push_back(0);
        Q.edge_quads.emplace_back();
        Q.node_edges[a].push_back(e);
        Q.node_edges[b].push_back(e);
      } else {
        e = it->second;
      }
      ++Q.edge_nq[e];
      Q.edge_quads[e].push_back(int(qi));
      Q.quad_edges[qi][i] = e;
    }
  }
  Q.node_quads.assign(Q.nodes.size(), {});
  Q.quad_normal.resize(Q.quads.size());
  for (std::size_t q = 0; q < Q.quads.size(); ++q) {
    const auto& v = Q.quads[q];
    for (auto n : v) Q.node_quads[Q.node_index[n.idx()]].push_back(int(q));
    Q.quad_normal[q] = detail::quad_normal(_m.point(v[0]), _m.point(v[1]), _m.point(v[2]), _m.point(v[3]));
  }
  Q.rim_node.assign(Q.nodes.size(), 0);
  for (std::size_t e = 0; e < Q.edges.size(); ++e)
    if (Q.edge_nq[e] == 1) { Q.rim_node[Q.edges[e][0]] = 1; Q.rim_node[Q.edges[e][1]] = 1; }
  return Q;
}

}  // namespace hexcut
