#pragma once
/// \file Nages.hh
/// Stage 1 of the paper: the newly added geometry entities (NAGES) of "mesh minus tool",
/// computed before any node moves.
///  - points: gp = tool corners inside the mesh; ip = where tool feature edges leave the mesh and
///    where intersection lines meet (a mesh sharp edge crossing a tool face, a tool feature edge
///    crossing the mesh boundary);
///  - edges: ge = tool feature edges inside the mesh; il = tool surface x mesh boundary, chained
///    and split wherever the tool patch or the mesh patch on either side changes (junctions);
///  - faces: the tool patches that reach inside the mesh, minus those lying on the mesh boundary.
/// Every point records the mesh element it came from, for point matching.
#include <hexcut/Geometry/BSpline.hh>
#include <hexcut/Cut/internal/BoundaryModel.hh>
#include <hexcut/Cut/internal/BoundarySide.hh>
#include <hexcut/Geometry/Curve.hh>
#include <hexcut/Tool/FeatureGraph.hh>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <tuple>
#include <unordered_map>

namespace hexcut {

enum class NagesKind : int { gp = 0, ip = 1, ge = 2, il = 3, f = 4 };

/// Where a NAGES entity came from in the input mesh.
struct MeshSource {
  enum Type : unsigned char { None, Node, Edge, Face, Cell } type = None;
  int id = -1;  ///< vertex, edge, face or cell handle index
};

struct NagesPoint {
  Vec3 p;
  NagesKind kind = NagesKind::ip;
  MeshSource source;
  int mesh_curve = -1;  ///< the mesh sharp curve it lies on (a mesh edge crossing a tool face), or -1
  int tool_vertex = -1; ///< the tool corner (gp), or -1
};

struct NagesEdge {
  Curve curve;             ///< the exact polyline (on the tessellated tool); matching follows it
  BSplineCurve spline;     ///< its interpolating cubic B-spline fit (arc length, h/4 samples)
  double spline_deviation = 0; ///< largest distance of the fit from the polyline
  NagesKind kind = NagesKind::il;
  int p0 = -1, p1 = -1;    ///< end points (indices into points); -1 on a closed curve
  int tool_patch = -1;     ///< il: the tool patch it bounds
  int mesh_patch = -1;     ///< il: the mesh boundary patch it lies on
  std::array<int, 2> side_patches{-1, -1};  ///< ge: the tool patches on its two sides
};

struct NagesFace {
  int tool_patch = -1;
  std::vector<int> tool_faces;  ///< tool triangles of the patch with their centroid inside the mesh
};

struct Nages {
  std::vector<NagesPoint> points;
  std::vector<NagesEdge> edges;
  std::vector<NagesFace> faces;
  std::vector<int> excluded_patches;  ///< tool patches lying on the mesh boundary
  std::size_t gaps_closed = 0;        ///< dangling intersection-line ends joined
  std::size_t spurs_pruned = 0;       ///< short dangling pieces removed from intersection lines
  std::size_t points_merged = 0;      ///< points found twice for one place (merge_near_points)
  std::size_t count(NagesKind k) const {
    std::size_t n = 0;
    for (auto& p : points) n += p.kind == k;
    for (auto& e : edges) n += e.kind == k;
    if (k == NagesKind::f) n = faces.size();
    return n;
  }
  bool empty() const { return points.empty() && edges.empty() && faces.empty(); }
  /// Maps every coordinate by p -> _scale p + _shift (the cut computes in a normalised frame).
  void transform(double _scale, const Vec3& _shift) {
    for (auto& p : points) p.p = _scale * p.p + _shift;
    for (auto& e : edges) {
      e.curve.transform(_scale, _shift);
      e.spline.transform(_scale, _shift);
      e.spline_deviation *= _scale;
    }
  }
};

namespace detail {

/// Merges points closer than a tolerance (hash grid), so segments computed in different
/// triangles join into chains.
class PointWelder {
public:
  explicit PointWelder(double _tol) : tol_(_tol) {}
  int add(const Vec3& _p) {
    auto key = cell(_p);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = grid_.find(pack(key[0] + dx, key[1] + dy, key[2] + dz));
          if (it == grid_.end()) continue;
          for (int i : it->second) if ((pts_[i] - _p).norm() <= tol_) return i;
        }
    pts_.push_back(_p);
    grid_[pack(key[0], key[1], key[2])].push_back(int(pts_.size()) - 1);
    return int(pts_.size()) - 1;
  }
  const std::vector<Vec3>& points() const { return pts_; }

private:
  std::array<long long, 3> cell(const Vec3& _p) const {
    return {(long long)std::floor(_p.x() / tol_), (long long)std::floor(_p.y() / tol_), (long long)std::floor(_p.z() / tol_)};
  }
  static std::uint64_t pack(long long a, long long b, long long c) {
    return (std::uint64_t(a & 0x1FFFFF) << 42) | (std::uint64_t(b & 0x1FFFFF) << 21) | std::uint64_t(c & 0x1FFFFF);
  }
  double tol_;
  std::vector<Vec3> pts_;
  std::unordered_map<std::uint64_t, std::vector<int>> grid_;
};

inline double point_segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  Vec3 d = b - a;
  double l2 = d.squaredNorm();
  double t = l2 > 0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

/// Removes the spurs of a line graph: chains that hang from a vertex of degree >= 3 and end
/// in a vertex of degree 1 within `_max_len`. `_adj` (segments per vertex) is updated; returns
/// the per-segment "removed" flags and adds the number of spurs to `*_count`.
inline std::vector<unsigned char> prune_spurs(const std::vector<Vec3>& _pts, const std::vector<std::array<int, 2>>& _ends,
                                              std::vector<std::vector<int>>& _adj, double _max_len, std::size_t* _count) {
  std::vector<unsigned char> dead(_ends.size(), 0);
  for (bool pruned = true; pruned;) {
    pruned = false;
    for (std::size_t v0 = 0; v0 < _pts.size(); ++v0) {
      if (_adj[v0].size() != 1) continue;
      std::vector<int> chain;
      double len = 0;
      int v = int(v0), s = _adj[v0][0];
      while (true) {
        chain.push_back(s);
        const int w = _ends[s][0] == v ? _ends[s][1] : _ends[s][0];
        len += (_pts[w] - _pts[v]).norm();
        v = w;
        if (len > _max_len || _adj[v].size() != 2) break;
        s = _adj[v][0] == s ? _adj[v][1] : _adj[v][0];
      }
      if (len > _max_len || _adj[v].size() < 3) continue;
      for (int t : chain) {
        dead[t] = 1;
        for (int e : _ends[t]) _adj[e].erase(std::find(_adj[e].begin(), _adj[e].end(), t));
      }
      if (_count) ++*_count;
      pruned = true;
    }
  }
  return dead;
}

/// One point where two were found for one place: the junction of two intersection lines is
/// found at a vertex of their polylines where the tool patch changes, while the tool edge that
/// makes it crosses the boundary at an exact point a little away (a thousandth of h, or a
/// hundredth at a steep angle). Points nearer than `_dist` are merged (a tool corner wins,
/// then the end of a tool edge, the exact one), edge ends follow, and an open edge left
/// between one point and itself shorter than 2 `_dist` goes.
inline void merge_near_points(Nages& _N, double _dist) {
  const int n = int(_N.points.size());
  if (n < 2 || !(_dist > 0)) return;
  std::vector<int> rank(n, 0);  // 2 gp, 1 end of a ge, 0 else
  for (int i = 0; i < n; ++i) rank[i] = _N.points[i].kind == NagesKind::gp ? 2 : 0;
  for (const auto& e : _N.edges)
    if (e.kind == NagesKind::ge)
      for (int p : {e.p0, e.p1}) if (p >= 0 && rank[p] == 0) rank[p] = 1;
  std::vector<int> rep(n);
  for (int i = 0; i < n; ++i) rep[i] = i;
  auto find = [&](int i) { while (rep[i] != i) i = rep[i] = rep[rep[i]]; return i; };
  bool any = false;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      if ((_N.points[i].p - _N.points[j].p).norm() > _dist) continue;
      int a = find(i), b = find(j);
      if (a == b) continue;
      if (rank[b] > rank[a] || (rank[b] == rank[a] && b < a)) std::swap(a, b);
      rep[b] = a;
      any = true;
    }
  if (!any) return;
  std::vector<int> index(n, -1);
  std::vector<NagesPoint> kept;
  for (int i = 0; i < n; ++i)
    if (find(i) == i) { index[i] = int(kept.size()); kept.push_back(_N.points[i]); }
  for (int i = 0; i < n; ++i) {
    if (find(i) == i) continue;
    auto& k = kept[index[find(i)]];
    if (k.mesh_curve < 0) k.mesh_curve = _N.points[i].mesh_curve;
    ++_N.points_merged;
  }
  std::vector<NagesEdge> edges;
  for (auto& e : _N.edges) {
    if (e.p0 >= 0) e.p0 = index[find(e.p0)];
    if (e.p1 >= 0) e.p1 = index[find(e.p1)];
    if (!e.curve.closed() && e.p0 >= 0 && e.p0 == e.p1 && e.curve.length() < 2 * _dist) continue;
    edges.push_back(std::move(e));
  }
  _N.points.swap(kept);
  _N.edges.swap(edges);
}

/// Every place where a tool edge (ge) meets the mesh boundary is a junction of the intersection
/// line through it, even where the tool patch does not change there: a sharp edge inside one
/// patch (a concave corner where the patch wraps round to meet itself) leaves both sides with
/// one label. Unsplit, the line would have to pass through the node matched to the ge's end,
/// which is taken, and would be left without a path. Lines passing within `_dist` of a ge end
/// are cut there, a closed one opening into a curve from the point back to itself.
inline void split_lines_at_edge_ends(Nages& _N, double _dist) {
  std::vector<int> ends;
  for (const auto& e : _N.edges)
    if (e.kind == NagesKind::ge)
      for (int p : {e.p0, e.p1})
        if (p >= 0 && _N.points[p].kind == NagesKind::ip) ends.push_back(p);
  std::sort(ends.begin(), ends.end());
  ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
  if (ends.empty()) return;
  std::vector<NagesEdge> out;
  for (auto& e : _N.edges) {
    if (e.kind != NagesKind::il) { out.push_back(std::move(e)); continue; }
    const double L = e.curve.length();
    std::vector<std::pair<double, int>> cuts;  // arc length, point
    for (int p : ends) {
      if (p == e.p0 || p == e.p1) continue;
      auto pr = e.curve.project(_N.points[p].p);
      if (pr.dist > _dist) continue;
      if (!e.curve.closed() && (pr.s <= _dist || pr.s >= L - _dist)) continue;  // at an end already
      cuts.emplace_back(pr.s, p);
    }
    if (cuts.empty()) { out.push_back(std::move(e)); continue; }
    std::sort(cuts.begin(), cuts.end());
    std::vector<std::pair<double, int>> stops;
    if (e.curve.closed()) {
      stops = cuts;
      stops.emplace_back(cuts.front().first + L, cuts.front().second);
    } else {
      stops.emplace_back(0.0, e.p0);
      stops.insert(stops.end(), cuts.begin(), cuts.end());
      stops.emplace_back(L, e.p1);
    }
    for (std::size_t k = 0; k + 1 < stops.size(); ++k) {
      if (stops[k + 1].first - stops[k].first <= _dist) continue;  // two ends at one place
      NagesEdge piece = e;
      piece.curve = e.curve.sub(stops[k].first, stops[k + 1].first);
      piece.p0 = stops[k].second;
      piece.p1 = stops[k + 1].second;
      out.push_back(std::move(piece));
    }
  }
  _N.edges.swap(out);
}
}  // namespace detail

/// Computes the NAGES. `_tool_kernel` answers queries on the tool (patches set from `_fg`),
/// `_mesh_kernel` on the mesh boundary surface `_bm.surface`. `_gap_close` (x h): dangling
/// ends of intersection lines closer than this are joined (see below). `_point_merge` (x h):
/// points nearer than this are one (the tolerance an exact point is held to). `_on_band` (x h):
/// boundary within this of the tool lies *on* it, and is removed only where the material just
/// beneath it is inside the tool (the depth at which classification deletes a node,
/// CutOptions::delete_depth, so the two stages answer alike).
template <class Mesh, class ToolKernel, class MeshKernel>
Nages compute_nages(const Mesh& _m, const BoundaryModelT<Mesh>& _bm, const ToolMesh& _tool, const FeatureGraph& _fg,
                    const ToolKernel& _tool_kernel, const MeshKernel& _mesh_kernel, double _gap_close = 0.5,
                    double _point_merge = 0.05, double _on_band = 0.05) {
  Nages N;
  const double h = _bm.h;
  const double tol = 1e-7 * h;
  detail::PointWelder points(1e-6 * h);
  auto add_point = [&](const NagesPoint& np) {
    std::size_t before = points.points().size();
    int i = points.add(np.p);
    if (std::size_t(i) == before) N.points.push_back(np);
    else if (np.kind == NagesKind::gp) N.points[i].kind = NagesKind::gp, N.points[i].tool_vertex = np.tool_vertex;
    return i;
  };
  auto tool_patch_at = [&](const Vec3& p) {
    auto c = _tool_kernel.closest(p);
    return c.face >= 0 ? _fg.face_patch[c.face] : -1;
  };
  auto on_mesh_sharp_curve = [&](const Vec3& p, int bface) {
    auto fv = _m.face_vertices(_bm.bfaces[bface]);
    for (int i = 0; i < 4; ++i) {
      EdgeHandle e = _m.find_edge(fv[i], fv[(i + 1) % 4]);
      if (!_bm.edge_sharp[e.idx()]) continue;
      if (detail::point_segment_distance(p, _m.point(fv[i]), _m.point(fv[(i + 1) % 4])) <= 10 * tol) {
        for (VertexHandle v : {fv[i], fv[(i + 1) % 4]})
          if (_bm.vertex_constraint[v.idx()].kind == NodeConstraint::MeshCurve) return _bm.vertex_constraint[v.idx()].id;
        return -2;  // on a sharp edge between two corners: no curve id, still a junction
      }
    }
    return -1;
  };

  // ---- il: tool surface x mesh boundary triangles ----
  // A piece of tool surface x mesh boundary is a new line only where it separates kept
  // boundary from removed boundary (BoundarySide.hh: boundary on the tool is removed only where
  // the material beneath it is inside the tool). So a coplanar tool face meeting the boundary
  // faces along their edges (a grid line, a sharp edge) makes no line there, and neither does
  // a tool that follows the boundary within the band (the re-cut of a cut's own output).
  const double side_step = 0.01 * h;
  const BoundarySideT<Mesh, ToolKernel> bside(_m, _bm, _tool_kernel, _on_band * h);
  auto separates = [&](const Vec3& _p, const Vec3& _q, std::size_t _bi) {
    const Vec3 m = 0.5 * (_p + _q);
    Vec3 d = (_q - _p).cross(_bm.normal[_bi]);
    if (d.norm() <= 0) return true;
    d *= side_step / d.norm();
    bool kept = false, removed = false;
    for (const Vec3& x : {Vec3(m + d), Vec3(m - d)}) {
      const auto y = _mesh_kernel.closest(x);  // back on the mesh boundary
      const int bf = y.face >= 0 ? _bm.surface_face_bface[std::size_t(y.face)] : -1;
      const std::size_t bj = bf >= 0 ? std::size_t(bf) : _bi;
      (bside.removed(y.point, bj) ? removed : kept) = true;
    }
    return kept && removed;
  };
  struct Seg { int a, b; int tool_patch, mesh_patch, bface; };
  std::vector<Seg> segs;
  detail::PointWelder welder(tol * 10);
  std::vector<int> weld_bface;  // a boundary face of each welded vertex
  auto weld = [&](const Vec3& p, int bf) {
    int i = welder.add(p);
    if (std::size_t(i) >= weld_bface.size()) weld_bface.push_back(bf);
    return i;
  };
  for (std::size_t bi = 0; bi < _bm.bfaces.size(); ++bi) {
    auto fv = _m.face_vertices(_bm.bfaces[bi]);
    Vec3 lo = _m.point(fv[0]), hi = lo;
    for (auto v : fv) { lo = lo.cwiseMin(_m.point(v)); hi = hi.cwiseMax(_m.point(v)); }
    if (!_tool_kernel.do_intersect_box(lo, hi)) continue;
    for (auto tri : {std::array<int, 3>{0, 1, 2}, std::array<int, 3>{0, 2, 3}}) {
      auto cuts = _tool_kernel.triangle_intersection(_m.point(fv[tri[0]]), _m.point(fv[tri[1]]), _m.point(fv[tri[2]]));
      for (auto& [p, q] : cuts) {
        if ((p - q).norm() <= tol) continue;
        if (!separates(p, q, bi)) continue;
        int a = weld(p, int(bi)), b = weld(q, int(bi));
        if (a == b) continue;
        // The tool face of the line is the one that enters the mesh there: probe a little inside
        // the mesh. (On the line itself a tool face coplanar with the boundary is as near, and
        // would alternate with the real one from piece to piece, making false junctions.)
        const Vec3 probe = 0.5 * (p + q) - side_step * _bm.normal[bi];
        segs.push_back({std::min(a, b), std::max(a, b), tool_patch_at(probe), _bm.patch[bi], int(bi)});
      }
    }
  }
  std::sort(segs.begin(), segs.end(), [](const Seg& x, const Seg& y) { return std::tie(x.a, x.b) < std::tie(y.a, y.b); });
  segs.erase(std::unique(segs.begin(), segs.end(), [](const Seg& x, const Seg& y) { return x.a == y.a && x.b == y.b; }), segs.end());
  const auto& wp = welder.points();
  std::vector<std::vector<int>> adj(wp.size());
  for (std::size_t s = 0; s < segs.size(); ++s) { adj[segs[s].a].push_back(int(s)); adj[segs[s].b].push_back(int(s)); }
  // The tool surface and the mesh boundary are both closed, so their intersection is made of
  // closed loops: a line that just ends is a gap left by a degenerate triangle-triangle case
  // (a tool vertex on a quad diagonal, say). Join each dangling end to the nearest other one,
  // closest pairs first, when they are nearer than the mesh can resolve (_gap_close x h);
  // else the gap would become two junctions and a curve matched the short way round.
  {
    std::vector<int> dangling;
    for (std::size_t v = 0; v < wp.size(); ++v) if (adj[v].size() == 1) dangling.push_back(int(v));
    std::vector<std::tuple<double, int, int>> pairs;
    for (std::size_t i = 0; i < dangling.size(); ++i)
      for (std::size_t j = i + 1; j < dangling.size(); ++j) {
        double d = (wp[dangling[i]] - wp[dangling[j]]).norm();
        if (d <= _gap_close * h) pairs.emplace_back(d, dangling[i], dangling[j]);
      }
    std::sort(pairs.begin(), pairs.end());
    for (auto [d, a, b] : pairs) {
      if (adj[a].size() != 1 || adj[b].size() != 1) continue;
      const Seg& sa = segs[adj[a][0]];
      segs.push_back({std::min(a, b), std::max(a, b), sa.tool_patch, sa.mesh_patch, sa.bface});
      adj[a].push_back(int(segs.size()) - 1);
      adj[b].push_back(int(segs.size()) - 1);
      ++N.gaps_closed;
    }
  }
  // What still dangles after the joining is a spur: a short piece hanging off a line (two
  // gaps in one degenerate spot, joined pairwise, can leave one). On closed surfaces no line
  // ends, so a spur shorter than the mesh can resolve goes; kept, it would make a false
  // junction and a curve of its own, matched by a path that is not there.
  std::vector<std::array<int, 2>> seg_ends(segs.size());
  for (std::size_t s = 0; s < segs.size(); ++s) seg_ends[s] = {segs[s].a, segs[s].b};
  const std::vector<unsigned char> seg_dead = detail::prune_spurs(wp, seg_ends, adj, _gap_close * h, &N.spurs_pruned);
  auto label_of = [&](int s) { return std::make_pair(segs[s].tool_patch, segs[s].mesh_patch); };
  std::vector<unsigned char> junction(wp.size(), 0);
  std::vector<int> junction_curve(wp.size(), -1);
  for (std::size_t v = 0; v < wp.size(); ++v) {
    if (adj[v].empty()) continue;
    bool j = adj[v].size() != 2 || label_of(adj[v][0]) != label_of(adj[v][1]);
    int mc = on_mesh_sharp_curve(wp[v], weld_bface[v]);
    if (mc != -1 && adj[v].size() == 2 && segs[adj[v][0]].mesh_patch != segs[adj[v][1]].mesh_patch) j = true;
    if (j) { junction[v] = 1; junction_curve[v] = mc >= 0 ? mc : -1; }
  }
  std::vector<unsigned char> seg_used(seg_dead);
  auto junction_point = [&](int v) {
    NagesPoint np;
    np.p = wp[v];
    np.kind = NagesKind::ip;
    np.source = {MeshSource::Face, _bm.bfaces[weld_bface[v]].idx()};
    np.mesh_curve = junction_curve[v];
    return add_point(np);
  };
  auto trace_chain = [&](int start, int s0) {
    std::vector<Vec3> pts{wp[start]};
    int v = start, s = s0;
    NagesEdge e;
    e.kind = NagesKind::il;
    e.tool_patch = segs[s0].tool_patch;
    e.mesh_patch = segs[s0].mesh_patch;
    while (true) {
      seg_used[s] = 1;
      v = segs[s].a == v ? segs[s].b : segs[s].a;
      pts.push_back(wp[v]);
      if (junction[v] || v == start) break;
      int nxt = -1;
      for (int t : adj[v]) if (!seg_used[t]) { nxt = t; break; }
      if (nxt < 0) break;
      s = nxt;
    }
    bool closed = v == start && !junction[start];
    if (closed) pts.pop_back();
    e.curve = Curve(pts, closed);
    if (!closed) { e.p0 = junction[start] ? junction_point(start) : -1; e.p1 = junction[v] ? junction_point(v) : -1; }
    N.edges.push_back(std::move(e));
  };
  for (std::size_t v = 0; v < wp.size(); ++v)
    if (junction[v]) for (int s : adj[v]) if (!seg_used[s]) trace_chain(int(v), s);
  for (std::size_t s = 0; s < segs.size(); ++s)
    if (!seg_used[s]) { junction[segs[s].a] = 0; trace_chain(segs[s].a, int(s)); }

  // ---- ge: tool feature curves clipped to the mesh ----
  // strictly inside: a tool edge or corner lying on the mesh boundary is not new there (the
  // intersection lines carry it), and counting it twice would match two paths to one line
  auto inside_mesh = [&](const Vec3& p) { return _mesh_kernel.side(p) < 0; };
  for (std::size_t ci = 0; ci < _fg.curves.size(); ++ci) {
    const auto& fc = _fg.curves[ci];
    std::vector<Vec3> poly = fc.points;
    if (fc.closed && !poly.empty()) poly.push_back(poly.front());
    // split the polyline at every crossing with the mesh boundary
    std::vector<std::pair<Vec3, bool>> pts;  // point, is a crossing
    for (std::size_t i = 0; i + 1 < poly.size(); ++i) {
      pts.emplace_back(poly[i], false);
      for (auto& hit : _mesh_kernel.segment_hits(poly[i], poly[i + 1]))
        if (hit.t > 1e-12 && hit.t < 1 - 1e-12) pts.emplace_back(hit.point, true);
    }
    if (!poly.empty()) pts.emplace_back(poly.back(), false);
    std::vector<Vec3> run;
    int run_start = -1;
    auto end_point = [&](std::size_t i) -> int {
      if (pts[i].second) {
        NagesPoint np;
        np.p = pts[i].first;
        np.kind = NagesKind::ip;
        auto c = _mesh_kernel.closest(np.p);
        if (c.face >= 0) np.source = {MeshSource::Face, _bm.bfaces[_bm.surface_face_bface[c.face]].idx()};
        return add_point(np);
      }
      return -1;  // a tool corner: added as gp below, found by welding
    };
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      bool in = inside_mesh(0.5 * (pts[i].first + pts[i + 1].first));
      if (in) {
        if (run.empty()) { run.push_back(pts[i].first); run_start = int(i); }
        run.push_back(pts[i + 1].first);
      }
      bool close_run = !run.empty() && (!in || i + 2 == pts.size());
      if (close_run) {
        std::size_t run_end = in ? i + 1 : i;
        NagesEdge e;
        e.kind = NagesKind::ge;
        e.side_patches = {fc.patch[0], fc.patch[1]};
        bool whole_loop = fc.closed && run_start == 0 && run_end + 1 == pts.size();
        e.curve = Curve(whole_loop ? std::vector<Vec3>(run.begin(), run.end() - 1) : run, whole_loop);
        if (!whole_loop) {
          e.p0 = end_point(std::size_t(run_start));
          e.p1 = end_point(run_end);
          // a tool corner: gp inside the mesh, ip when it lies on the mesh boundary
          auto corner_point = [&](const Vec3& q) {
            NagesPoint np;
            np.p = q;
            np.kind = _mesh_kernel.side(q) < 0 ? NagesKind::gp : NagesKind::ip;
            if (np.kind == NagesKind::ip) {
              auto c = _mesh_kernel.closest(q);
              if (c.face >= 0) np.source = {MeshSource::Face, _bm.bfaces[_bm.surface_face_bface[c.face]].idx()};
            }
            return add_point(np);
          };
          if (e.p0 < 0) e.p0 = corner_point(run.front());
          if (e.p1 < 0) e.p1 = corner_point(run.back());
        }
        N.edges.push_back(std::move(e));
        run.clear();
      }
    }
  }
  // ---- gp: tool corners inside the mesh (also those on no ge piece) ----
  for (int c : _fg.corners) {
    auto p = _tool.point(ToolMesh::VertexHandle(c));
    Vec3 q(p[0], p[1], p[2]);
    if (!inside_mesh(q)) continue;
    NagesPoint np;
    np.p = q;
    np.kind = NagesKind::gp;
    np.tool_vertex = c;
    np.source = {MeshSource::Cell, -1};
    add_point(np);
  }
  // ---- f: tool patches reaching inside, minus those on the mesh boundary ----
  std::vector<std::vector<int>> patch_faces(_fg.n_patches);
  for (auto fh : _tool.faces()) {
    Vec3 c(0, 0, 0);
    for (auto v : _tool.fv_range(fh)) c += to_vec3(_tool.point(v)) / 3.0;
    if (inside_mesh(c)) patch_faces[_fg.face_patch[fh.idx()]].push_back(fh.idx());
  }
  std::vector<unsigned char> touched(_fg.n_patches, 0);
  for (auto& e : N.edges) {
    if (e.kind == NagesKind::il && e.tool_patch >= 0) touched[e.tool_patch] = 1;
    for (int p : e.side_patches) if (p >= 0) touched[p] = 1;
  }
  // a touched patch with no triangle strictly inside but some lying on the mesh boundary
  // coincides with the boundary: it adds nothing new and is excluded
  std::vector<unsigned char> on_bnd(_fg.n_patches, 0);
  for (auto fh : _tool.faces()) {
    int p = _fg.face_patch[fh.idx()];
    if (on_bnd[p] || !patch_faces[p].empty()) continue;
    Vec3 c(0, 0, 0);
    for (auto v : _tool.fv_range(fh)) c += to_vec3(_tool.point(v)) / 3.0;
    if (_mesh_kernel.side(c) == 0) on_bnd[p] = 1;
  }
  for (int p = 0; p < _fg.n_patches; ++p) {
    if (patch_faces[p].empty()) {
      // coarse tool triangles may have their centres outside although the patch reaches in
      if (on_bnd[p]) N.excluded_patches.push_back(p);
      if (on_bnd[p] || !touched[p]) continue;
    }
    N.faces.push_back(NagesFace{p, patch_faces[p]});
  }
  detail::split_lines_at_edge_ends(N, _point_merge * h);
  detail::merge_near_points(N, _point_merge * h);
  // every edge as an interpolating B-spline
  for (auto& e : N.edges) {
    if (e.curve.length() <= 0) continue;
    auto pts = e.curve.samples(0.25 * h);
    e.spline = BSplineCurve(pts, e.curve.closed());
    double dev = 0;
    for (const auto& q : e.curve.points()) dev = std::max(dev, e.spline.project(q).dist);
    e.spline_deviation = dev;
  }
  return N;
}

}  // namespace hexcut
