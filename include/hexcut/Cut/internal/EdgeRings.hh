#pragma once
/// \file EdgeRings.hh
/// How many mesh edges separate each node from a seed set, up to a limit: the "nodes within k
/// rings of ..." regions that pillowing (the smoothing region around the cut) and the validity
/// fallback (the neighbourhood of a bad hex) both use.
#include <hexcut/Core/HexMeshT.hh>
#include <vector>

namespace hexcut {

/// Per vertex: 0 for the seeds, r for nodes r edges away (r <= _rings), -1 beyond.
template <class Mesh, class Seeds>
std::vector<int> edge_rings(const Mesh& _m, const Seeds& _seeds, int _rings) {
  std::vector<int> ring(_m.n_vertices(), -1), front;
  for (VertexHandle v : _seeds)
    if (ring[v.idx()] < 0) { ring[v.idx()] = 0; front.push_back(v.idx()); }
  for (int r = 1; r <= _rings; ++r) {
    std::vector<int> next;
    for (int v : front)
      for (EdgeHandle e : _m.vertex_edges(VertexHandle(v))) {
        int o = _m.edge_other(e, VertexHandle(v)).idx();
        if (ring[o] < 0) { ring[o] = r; next.push_back(o); }
      }
    front.swap(next);
  }
  return ring;
}

}  // namespace hexcut
