#pragma once
/// \file Defeature.hh
/// Letting go of tool faces the cells cannot follow. A smooth patch of the tool narrower than
/// the cells (a fillet strip, a chamfer, the side of a small boss, a sliver between two
/// creases) cannot be given quads of its own: matching would put two rows of nodes on its two
/// bounding curves a fraction of a cell apart, and the hexes between them would be flat. Such
/// a patch is merged into the neighbour it meets at the weakest crease; the creases inside the
/// merged patch stop being features, and the curves and corners are rebuilt from the rest.
/// The cut then follows the merged face within the tolerance its width allows, and the report
/// says which face was let go, where, and how narrow it was.
///
/// Width of a patch: 2 A / P (A its area, P the length of the creases bounding it): the width
/// of a strip, the radius of a disc. A patch with no crease (a whole sphere) is never narrow.
#include <hexcut/Tool/FeatureGraph.hh>

#include <algorithm>
#include <array>
#include <limits>
#include <map>
#include <queue>
#include <utility>
#include <vector>

namespace hexcut {

/// A tool patch that defeature_narrow_patches() merged into a neighbour.
struct LetGoPatch {
  int patch = -1;      ///< its id in the graph before merging
  int into = -1;       ///< the id, before merging, of the patch it went into
  double width = 0;    ///< 2 A / P, in the graph's units
  Vec3 at = Vec3::Zero();  ///< its area-weighted centre
};

/// The width (2 A / P, the file comment) of patch `_patch` of `_g`; infinite for a patch no
/// crease bounds.
template <class MeshT>
double patch_width(const FeatureGraph& _g, const MeshT& _m, int _patch) {
  double area = 0, perim = 0;
  for (auto f : _m.faces()) {
    if (_g.face_patch[f.idx()] != _patch) continue;
    std::array<Vec3, 3> v;
    int k = 0;
    for (auto vh : _m.fv_range(f)) v[std::size_t(k++)] = detail::tool_vec3(_m.point(vh));
    area += 0.5 * (v[1] - v[0]).cross(v[2] - v[0]).norm();
    for (auto h : _m.fh_range(f)) {
      const auto o = _m.face_handle(_m.opposite_halfedge_handle(h));
      if (o.is_valid() && _g.face_patch[o.idx()] != _patch)
        perim += (detail::tool_vec3(_m.point(_m.to_vertex_handle(h))) - detail::tool_vec3(_m.point(_m.from_vertex_handle(h)))).norm();
    }
  }
  return perim > 0 ? 2.0 * area / perim : std::numeric_limits<double>::infinity();
}

/// Merges the patches of `_g` narrower than `_min_width` (see the file comment) whose faces
/// reach the box [_lo, _hi], narrowest first, each into the neighbour it shares its weakest
/// crease with (smallest dihedral over the shared edges, then the longest shared length). A
/// merged patch is measured again and merged on while it is still narrow. Then the feature
/// edges inside merged patches are cleared and the graph's corners, curves and patches are
/// rebuilt. Returns the patches let go, in the order they were.
template <class MeshT>
std::vector<LetGoPatch> defeature_narrow_patches(FeatureGraph& _g, const MeshT& _m, double _min_width, const Vec3& _lo,
                                                 const Vec3& _hi) {
  using HH = typename MeshT::HalfedgeHandle;
  std::vector<LetGoPatch> out;
  if (!(_min_width > 0) || _g.n_patches < 2) return out;
  const int np = _g.n_patches;
  std::vector<double> area(np, 0.0), perim(np, 0.0);
  std::vector<Vec3> centre(np, Vec3::Zero());
  std::vector<char> near(np, 0);
  std::vector<Vec3> fn(_m.n_faces(), Vec3::Zero());
  for (auto f : _m.faces()) {
    const int p = _g.face_patch[f.idx()];
    std::array<Vec3, 3> v;
    int k = 0;
    for (auto vh : _m.fv_range(f)) v[std::size_t(k++)] = detail::tool_vec3(_m.point(vh));
    const Vec3 n = (v[1] - v[0]).cross(v[2] - v[0]);
    const double a = 0.5 * n.norm();
    area[p] += a;
    centre[p] += a * (v[0] + v[1] + v[2]) / 3.0;
    fn[f.idx()] = a > 0 ? Vec3(n.normalized()) : Vec3::Zero();
    for (const Vec3& x : v)
      if (!((x.array() < _lo.array()).any() || (x.array() > _hi.array()).any())) near[p] = 1;
  }
  // the creases between two patches: their length and their weakest dihedral (the cosine of
  // the largest angle between the two faces' normals is the strongest; keep the largest cosine)
  struct Shared { double length = 0, best_cos = -2; };
  std::map<std::pair<int, int>, Shared> shared;
  for (int e : _g.feature_edges) {
    const HH h0 = _m.halfedge_handle(_m.edge_handle(e), 0), h1 = _m.halfedge_handle(_m.edge_handle(e), 1);
    const auto f0 = _m.face_handle(h0), f1 = _m.face_handle(h1);
    if (!f0.is_valid() || !f1.is_valid()) continue;
    const int a = _g.face_patch[f0.idx()], b = _g.face_patch[f1.idx()];
    const double len = (detail::tool_vec3(_m.point(_m.to_vertex_handle(h0))) - detail::tool_vec3(_m.point(_m.from_vertex_handle(h0)))).norm();
    if (a == b) continue;  // a crease ending inside its patch bounds nothing
    perim[a] += len;
    perim[b] += len;
    Shared& s = shared[{std::min(a, b), std::max(a, b)}];
    s.length += len;
    s.best_cos = std::max(s.best_cos, fn[f0.idx()].dot(fn[f1.idx()]));
  }
  std::vector<int> up(np);
  for (int p = 0; p < np; ++p) up[p] = p;
  auto find = [&](int x) { while (up[x] != x) x = up[x] = up[up[x]]; return x; };
  auto width = [&](int p) { return perim[p] > 0 ? 2.0 * area[p] / perim[p] : 1e300; };
  // neighbours of each (root) patch with the shared crease, kept current as patches merge
  std::vector<std::map<int, Shared>> nb(np);
  for (const auto& [k, s] : shared) { nb[k.first][k.second] = s; nb[k.second][k.first] = s; }
  using Item = std::pair<double, int>;  // (width, patch): narrowest first, then by id
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (int p = 0; p < np; ++p)
    if (near[p] && width(p) < _min_width) queue.push({width(p), p});
  while (!queue.empty()) {
    const auto [w, p] = queue.top();
    queue.pop();
    if (find(p) != p || w != width(p) || !(w < _min_width) || nb[p].empty()) continue;  // merged, or stale
    int q = -1;
    Shared best;
    for (const auto& [o, s] : nb[p])
      if (q < 0 || s.best_cos > best.best_cos + 1e-12 || (std::abs(s.best_cos - best.best_cos) <= 1e-12 && s.length > best.length)) {
        q = o;
        best = s;
      }
    out.push_back({p, q, w, area[p] > 0 ? Vec3(centre[p] / area[p]) : Vec3::Zero()});
    // p goes into q: areas add, the crease between them stops counting on either side
    up[p] = q;
    area[q] += area[p];
    centre[q] += centre[p];
    perim[q] += perim[p] - 2.0 * best.length;
    near[q] = near[q] || near[p];
    for (const auto& [o, s] : nb[p]) {
      nb[o].erase(p);
      if (o == q) continue;
      Shared& t = nb[q][o];
      t.length += s.length;
      t.best_cos = std::max(t.best_cos, s.best_cos);
      nb[o][q] = t;
    }
    nb[q].erase(p);
    nb[p].clear();
    if (width(q) < _min_width && near[q]) queue.push({width(q), q});
  }
  if (out.empty()) return out;
  // clear the creases inside merged patches, then rebuild corners, curves and patches
  for (int e : _g.feature_edges) {
    const HH h0 = _m.halfedge_handle(_m.edge_handle(e), 0), h1 = _m.halfedge_handle(_m.edge_handle(e), 1);
    const auto f0 = _m.face_handle(h0), f1 = _m.face_handle(h1);
    if (!f0.is_valid() || !f1.is_valid()) continue;
    const int a = _g.face_patch[f0.idx()], b = _g.face_patch[f1.idx()];
    if (a != b && find(a) == find(b)) _g.is_feature_edge[e] = 0;
  }
  std::vector<int> kept;
  for (int e : _g.feature_edges) if (_g.is_feature_edge[e]) kept.push_back(e);
  _g.feature_edges.swap(kept);
  detail::assemble_feature_graph(_g, _m);
  return out;
}

}  // namespace hexcut
