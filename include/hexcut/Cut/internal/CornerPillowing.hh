#pragma once
/// \file CornerPillowing.hh
/// Stage 4b: a local pillow around the hexes whose boundary quad has three nodes on one curve.
///
/// Why: a curve that crosses the grid at an angle (a rotated box edge, a tilted hole rim) is
/// matched by a staircase path of mesh edges, and at every convex step the path takes two
/// edges of one boundary quad. Once on the curve, that quad has three nodes on a line (an
/// angle of 180 degrees) and its hex is flat, whatever the smoothing does; relaxation would
/// have to give the curve up there. No edge path avoids it (every staircase has such steps),
/// so the fix is topological: pillow those hexes (the shrink set S). Each node of S on a face
/// between S and the rest gets a twin that S keeps; every such face becomes a new hex. On the
/// boundary, the quad that had three nodes on the curve is now ringed by new quads, each with
/// at most one edge on the curve, and its own nodes sit inside its patch, free to make it
/// convex. The curve keeps its nodes: nothing is given up.
#include <hexcut/Cut/internal/BoundaryModel.hh>
#include <hexcut/Cut/internal/Nages.hh>
#include <algorithm>

namespace hexcut {

struct CornerPillowResult {
  std::size_t n_shrink = 0;     ///< hexes pillowed (S)
  std::size_t n_new_hexes = 0;  ///< hexes of the new layer
  std::size_t n_new_nodes = 0;
  std::size_t n_skipped = 0;    ///< candidates left alone (two boundary faces, or a mesh corner or curve node)
  std::vector<int> vmap;        ///< old -> new vertex index after the compaction (empty: nothing done)
};

/// `_hc`, `_ha`: the vertex properties holding each node's constraint and "may move" flag; as
/// properties they grow with the new nodes and follow the compaction. `_project(constraint, p)` puts a point on what its
/// constraint binds it to. `_patch_at(p)`: the tool patch nearest to p.
namespace detail {
/// Pillows the shrink set `_S` (see the file comment) and compacts the mesh. Returns the
/// vertex map of the compaction.
template <class Mesh, class Project, class PatchAt>
std::vector<int> pillow_shrink_set(Mesh& _m, const std::vector<CellHandle>& S, VertexPropertyT<NodeConstraint> _hc,
                                   VertexPropertyT<unsigned char> _ha, Project&& _project, PatchAt&& _patch_at,
                                   double _shrink, CornerPillowResult& R) {
  constexpr auto LF = Mesh::hex_faces();
  const std::size_t nv0 = _m.n_vertices();
  const std::vector<NodeConstraint>& _c = _m.property(_hc);  // read before nodes are added
  std::vector<unsigned char> in_s(_m.n_cells_storage(), 0);
  for (CellHandle c : S) in_s[c.idx()] = 1;

  // ---- which nodes get a twin: those on a face between S and a cell outside it. Where S
  // cells meet at a node only through an edge or the node itself, each face-connected group of
  // them around the node gets a twin of its own, or the new boundary would be pinched there.
  struct Side { CellHandle cell; int local; };
  std::vector<Side> sides;
  std::vector<unsigned char> needs(nv0, 0);
  for (CellHandle s : S) {
    const auto& cf = _m.cell_faces(s);
    for (int l = 0; l < 6; ++l) {
      CellHandle o = _m.face_other_cell(cf[l], s);
      if (!o.is_valid() || in_s[o.idx()]) continue;
      sides.push_back({s, l});
      for (int i = 0; i < 4; ++i) needs[_m.cell_vertices(s)[LF[l][i]].idx()] = 1;
    }
  }
  // group of each (S cell, corner): index into `twins`
  std::vector<std::array<int, 8>> group(S.size());
  std::vector<int> s_index(_m.n_cells_storage(), -1);
  for (std::size_t i = 0; i < S.size(); ++i) { s_index[S[i].idx()] = int(i); group[i].fill(-1); }
  struct Twin { VertexHandle of; Vec3 toward = Vec3::Zero(); int n = 0; NodeConstraint on{}; int handle = -1; };
  std::vector<Twin> twins;
  for (std::size_t i = 0; i < S.size(); ++i)
    for (int k = 0; k < 8; ++k) {
      VertexHandle v = _m.cell_vertices(S[i])[k];
      if (!needs[v.idx()] || group[i][k] >= 0) continue;
      // flood through the faces at v that join two S cells
      const int t = int(twins.size());
      twins.push_back({v});
      std::vector<CellHandle> stack{S[i]};
      group[i][k] = t;
      while (!stack.empty()) {
        CellHandle c = stack.back();
        stack.pop_back();
        for (FaceHandle f : _m.cell_faces(c)) {
          const auto& fv = _m.face_vertices(f);
          if (std::find(fv.begin(), fv.end(), v) == fv.end()) continue;
          CellHandle o = _m.face_other_cell(f, c);
          if (!o.is_valid() || !in_s[o.idx()]) continue;
          const int j = s_index[o.idx()];
          const int ko = _m.local_index(o, v);
          if (group[j][ko] >= 0) continue;
          group[j][ko] = t;
          stack.push_back(o);
        }
      }
    }
  auto twin_of = [&](CellHandle s, int corner) { return group[s_index[s.idx()]][corner]; };
  // per twin: where it moves (the centroids of its S cells) and what it stays on (the patch of
  // the S boundary quads it lies on; inside the domain when none)
  // Inside the domain a twin moves toward its S cells' centroids; on the boundary, within the
  // quad's own surface toward the quad's centre, so it leaves the curve on the right side.
  std::vector<Vec3> face_toward(twins.size(), Vec3::Zero());
  std::vector<int> n_face(twins.size(), 0);
  for (CellHandle s : S) {
    const Vec3 g = _m.cell_centroid(s);
    for (int k = 0; k < 8; ++k)
      if (int t = twin_of(s, k); t >= 0) { twins[t].toward += g; ++twins[t].n; }
    for (FaceHandle f : _m.cell_faces(s)) {
      if (!_m.is_boundary(f)) continue;
      // the quad's surface: the input boundary patch of its nodes, or else the tool patch
      // nearest to its centre (by geometry: a node's own patch may be the other side's)
      NodeConstraint surf{};
      Vec3 fc = Vec3::Zero();
      for (VertexHandle v : _m.face_vertices(f)) {
        fc += _m.point(v) / 4.0;
        const auto& kc = _c[v.idx()];
        if (kc.kind == NodeConstraint::MeshPatch && kc.id >= 0) surf = kc;
      }
      if (surf.kind == NodeConstraint::Free) surf = NodeConstraint{NodeConstraint::ToolPatch, _patch_at(fc), 0};
      for (VertexHandle v : _m.face_vertices(f))
        if (int t = twin_of(s, _m.local_index(s, v)); t >= 0) {
          // on the boundary quads of two S cells on two sides of a curve: on both surfaces,
          // so the twin stays on the curve (as its original does, a little further along)
          const bool clash = n_face[t] > 0 && (twins[t].on.kind != surf.kind || twins[t].on.id != surf.id);
          if (clash || twins[t].on.kind == NodeConstraint::ToolCurve) {
            const auto& orig = _c[v.idx()];
            twins[t].on = orig.kind == NodeConstraint::ToolCurve ? orig : surf;
          } else {
            twins[t].on = surf;
          }
          face_toward[t] += fc;
          ++n_face[t];
        }
    }
  }
  for (std::size_t t = 0; t < twins.size(); ++t)
    if (n_face[t]) { twins[t].toward = face_toward[t]; twins[t].n = n_face[t]; }
  // ---- the twins ----
  _m.reserve(nv0 + twins.size(), _m.n_cells_storage() + sides.size() + S.size());
  for (auto& t : twins) {
    Vec3 g = t.toward / double(std::max(1, t.n));
    Vec3 p = _project(t.on, _m.point(t.of) + _shrink * (g - _m.point(t.of)));
    VertexHandle h = _m.add_vertex(p);
    _m.copy_properties(t.of, h);
    t.handle = h.idx();
    _m.property(_hc, h) = t.on;
    _m.property(_ha, h) = 1;
    _m.property(_ha, t.of) = 1;
    ++R.n_new_nodes;
  }
  auto tw = [&](CellHandle s, int corner) {
    int t = twin_of(s, corner);
    return t >= 0 ? VertexHandle(twins[t].handle) : _m.cell_vertices(s)[corner];
  };
  // ---- the layer: one hex per side face, oriented by its volume; S cells take the twins ----
  auto volume_sign = [&](const typename Mesh::CellVertices& cv) {
    std::array<Vec3, 8> p;
    for (int i = 0; i < 8; ++i) p[i] = _m.point(cv[i]);
    // signed volume of the trilinear hex at its centre (enough to tell the two orders apart)
    Vec3 a = (p[1] + p[2] + p[6] + p[5]) - (p[0] + p[3] + p[7] + p[4]);
    Vec3 b = (p[3] + p[2] + p[6] + p[7]) - (p[0] + p[1] + p[5] + p[4]);
    Vec3 c = (p[4] + p[5] + p[6] + p[7]) - (p[0] + p[1] + p[2] + p[3]);
    return a.cross(b).dot(c);
  };
  for (const Side& sd : sides) {
    typename Mesh::CellVertices cv;
    for (int i = 0; i < 4; ++i) {
      const int corner = LF[sd.local][i];
      cv[i] = _m.cell_vertices(sd.cell)[corner];
      cv[i + 4] = tw(sd.cell, corner);
    }
    if (volume_sign(cv) < 0)
      for (int i = 0; i < 4; ++i) std::swap(cv[i], cv[i + 4]);
    CellHandle nc = _m.add_cell(cv);
    _m.copy_properties(sd.cell, nc);
    ++R.n_new_hexes;
  }
  for (CellHandle s : S) {
    typename Mesh::CellVertices cv;
    for (int k = 0; k < 8; ++k) cv[k] = tw(s, k);
    CellHandle nc = _m.add_cell(cv);
    _m.copy_properties(s, nc);
    _m.delete_cell(s);
  }
  R.vmap = _m.garbage_collection();
  return R.vmap;
}
}  // namespace detail

template <class Mesh, class Project, class PatchAt>
CornerPillowResult pillow_curve_corners(Mesh& _m, const Nages& _N, VertexPropertyT<NodeConstraint> _hc,
                                        VertexPropertyT<unsigned char> _ha, Project&& _project, PatchAt&& _patch_at,
                                        double _shrink = 0.3) {
  CornerPillowResult R;
  const std::vector<NodeConstraint>& _c = _m.property(_hc);  // (the mesh is not changed until the shrink sets)
  constexpr auto LF = Mesh::hex_faces();
  const std::size_t nv0 = _m.n_vertices();
  // the curves a node lies on: its own, or every curve ending at its NAGES point
  std::vector<std::vector<int>> point_curves(_N.points.size());
  for (std::size_t e = 0; e < _N.edges.size(); ++e)
    for (int p : {_N.edges[e].p0, _N.edges[e].p1})
      if (p >= 0 && std::size_t(p) < point_curves.size()) point_curves[p].push_back(int(e));
  auto curves_of = [&](VertexHandle v, std::vector<int>& out) {
    const auto& k = _c[v.idx()];
    if (k.kind == NodeConstraint::ToolCurve) out.push_back(k.id);
    else if (k.kind == NodeConstraint::Fixed && k.id >= 0 && std::size_t(k.id) < point_curves.size())
      out.insert(out.end(), point_curves[k.id].begin(), point_curves[k.id].end());
  };
  // ---- the shrink set: cells of boundary quads with three nodes on one curve ----
  std::vector<unsigned char> in_s(_m.n_cells_storage(), 0);
  std::vector<CellHandle> S;
  std::vector<int> S_patch;  // the surface of each S cell's boundary quad
  for (FaceHandle f : _m.boundary_faces()) {
    std::vector<int> cs;
    for (VertexHandle v : _m.face_vertices(f)) {
      std::vector<int> mine;
      curves_of(v, mine);
      std::sort(mine.begin(), mine.end());
      mine.erase(std::unique(mine.begin(), mine.end()), mine.end());
      cs.insert(cs.end(), mine.begin(), mine.end());
    }
    std::sort(cs.begin(), cs.end());
    bool three = false;
    for (std::size_t i = 0; i + 2 < cs.size(); ++i) three = three || (cs[i] == cs[i + 2]);
    if (!three) continue;
    CellHandle c = _m.face_cells(f)[0];
    if (in_s[c.idx()]) continue;
    int nb = 0;
    bool awkward = false;
    for (FaceHandle g : _m.cell_faces(c)) nb += _m.is_boundary(g);
    for (VertexHandle v : _m.cell_vertices(c)) {
      const auto k = _c[v.idx()].kind;
      awkward = awkward || k == NodeConstraint::MeshCurve || k == NodeConstraint::NearBoundary ||
                (k == NodeConstraint::Fixed && _c[v.idx()].id < 0);
    }
    if (nb != 1 || awkward) { ++R.n_skipped; continue; }
    in_s[c.idx()] = 1;
    S.push_back(c);
    // its boundary quad's surface: an input boundary patch of its nodes, else the nearest tool patch
    int surf = -1;
    Vec3 fc = Vec3::Zero();
    for (VertexHandle v : _m.face_vertices(f)) {
      fc += _m.point(v) / 4.0;
      if (_c[v.idx()].kind == NodeConstraint::MeshPatch) surf = -2 - _c[v.idx()].id;
    }
    S_patch.push_back(surf != -1 ? surf : _patch_at(fc));
  }
  if (S.empty()) return R;
  R.n_shrink = S.size();
  // One shrink set per surface: S cells on two sides of a curve that share a face would share
  // the twins of that face's nodes, and a twin on both surfaces can only sit on the curve,
  // where its original already is. Pillowed apart, the face between them gets a hex of its own.
  auto group = _m.template add_cell_property<int>("hexcut:corner_group", -1);
  for (std::size_t i = 0; i < S.size(); ++i) _m.property(group)[S[i].idx()] = S_patch[i];
  std::vector<int> surfaces(S_patch);
  std::sort(surfaces.begin(), surfaces.end());
  surfaces.erase(std::unique(surfaces.begin(), surfaces.end()), surfaces.end());
  std::vector<int> vmap_all(nv0);
  for (std::size_t v = 0; v < nv0; ++v) vmap_all[v] = int(v);
  for (int sf : surfaces) {
    std::vector<CellHandle> part;
    for (CellHandle c : _m.cells()) if (_m.property(group)[c.idx()] == sf) part.push_back(c);
    if (part.empty()) continue;
    for (CellHandle c : part) _m.property(group)[c.idx()] = -1;  // the new cells inherit the mark
    auto vm = detail::pillow_shrink_set(_m, part, _hc, _ha, _project, _patch_at, _shrink, R);
    for (int& v : vmap_all) if (v >= 0) v = vm[v];
  }
  _m.remove_property(group);
  R.vmap = vmap_all;
  return R;
}

}  // namespace hexcut
