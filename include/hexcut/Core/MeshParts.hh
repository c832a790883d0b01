#pragma once
/// \file MeshParts.hh
/// A mesh's bodies: the groups of hexes connected through shared faces. A model of several
/// parts in one file (blocks whose interfaces carry their own, coincident nodes; plates in
/// contact) has several; each is a solid of its own, and a cut treats it alone (HexCutterT).
#include <hexcut/Core/HexMeshT.hh>

#include <vector>

namespace hexcut {

/// Per cell (storage index): its body, 0.. in the order of each body's first cell; -1 for a
/// deleted cell. `_n` gets the number of bodies.
template <class Mesh>
std::vector<int> cell_bodies(const Mesh& _m, int& _n) {
  std::vector<int> body(_m.n_cells_storage(), -1);
  std::vector<CellHandle> stack;
  _n = 0;
  for (CellHandle s : _m.cells()) {
    if (body[s.idx()] >= 0) continue;
    body[s.idx()] = _n;
    stack.assign(1, s);
    while (!stack.empty()) {
      const CellHandle c = stack.back();
      stack.pop_back();
      for (FaceHandle f : _m.cell_faces(c)) {
        const CellHandle o = _m.face_other_cell(f, c);
        if (o.is_valid() && !_m.is_deleted(o) && body[o.idx()] < 0) {
          body[o.idx()] = _n;
          stack.push_back(o);
        }
      }
    }
    ++_n;
  }
  return body;
}

/// The cells of body `_k` (cell_bodies) as a mesh of their own, with their nodes and every
/// property, in the original order; topology built.
template <class Mesh>
Mesh body_mesh(const Mesh& _m, const std::vector<int>& _body, int _k) {
  Mesh b = _m;
  for (CellHandle c : b.cells())
    if (_body[c.idx()] != _k) b.delete_cell(c);
  b.garbage_collection();
  return b;
}

}  // namespace hexcut
