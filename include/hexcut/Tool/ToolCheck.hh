#pragma once
/// \file ToolCheck.hh
/// check_tool(): is the surface usable as a cutting tool (closed, manifold, consistently and
/// outward oriented, no degenerate triangle)? inspect_tool(): the same facts, without throwing.
///
/// Topology is judged on positions, not on OpenMesh handles: vertices with equal coordinates
/// are one vertex. So faces the importer had to put on duplicated vertices (non-manifold or
/// misoriented input) are seen for what they are, and two shells touching at a point or an
/// edge are non-manifold. Self-intersection needs exact geometry: see
/// CgalKernelT::self_intersection() in Kernel/Cgal.
#include <hexcut/Core/Types.hh>
#include <hexcut/Tool/FeatureGraph.hh>
#include <hexcut/Tool/ToolMesh.hh>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

namespace hexcut {

struct ToolReport {
  bool closed = false;    ///< no boundary edge
  bool manifold = false;  ///< every edge has two faces, every vertex one fan
  bool oriented = false;  ///< consistently oriented and enclosing positive volume
  double volume = 0;      ///< signed volume (positive for an outward surface)
  double area = 0;
  std::size_t n_vertices = 0, n_faces = 0;
  std::size_t n_feature_edges = 0, n_feature_curves = 0, n_corners = 0;
  // Details (counts of each defect).
  std::size_t n_shells = 0, n_patches = 0;
  std::size_t n_boundary_edges = 0, n_nonmanifold_edges = 0, n_nonmanifold_vertices = 0;
  std::size_t n_misoriented_edges = 0, n_degenerate_faces = 0, n_inward_shells = 0;
};

namespace detail {

struct ToolUnionFind {
  std::vector<int> p;
  explicit ToolUnionFind(std::size_t _n) : p(_n) { std::iota(p.begin(), p.end(), 0); }
  int find(int _x) {
    while (p[_x] != _x) _x = p[_x] = p[p[_x]];
    return _x;
  }
  void unite(int _a, int _b) {
    _a = find(_a);
    _b = find(_b);
    if (_a != _b) p[std::max(_a, _b)] = std::min(_a, _b);
  }
};

/// Everything check_tool() and inspect_tool() need, with one example of each defect.
struct ToolAnalysis {
  std::size_t n_vertices = 0, n_faces = 0;
  double volume = 0, area = 0;
  std::size_t n_degenerate = 0;
  int degenerate_face = -1;
  std::size_t n_boundary = 0, n_nonmanifold_edges = 0, n_misoriented = 0, n_nonmanifold_vertices = 0;
  std::array<Vec3, 2> boundary_edge, nonmanifold_edge, misoriented_edge;
  int nonmanifold_edge_faces = 0;
  std::array<int, 2> misoriented_faces{{-1, -1}};
  Vec3 nonmanifold_vertex = Vec3::Zero(), degenerate_at = Vec3::Zero();
  struct Shell { std::size_t n_faces = 0; double volume = 0; Vec3 lo, hi; int first_face = -1; };
  std::vector<Shell> shells;
  std::size_t n_inward = 0;
  int inward_shell = -1;
};

template <class MeshT>
inline ToolAnalysis analyze_tool(const MeshT& _m) {
  ToolAnalysis a;
  a.n_vertices = _m.n_vertices();
  a.n_faces = _m.n_faces();
  const int nv = int(_m.n_vertices()), nf = int(_m.n_faces());

  // Canonical vertex per position (exact equality).
  std::vector<Vec3> pos(nv);
  for (int v = 0; v < nv; ++v) pos[v] = tool_vec3(_m.point(_m.vertex_handle(v)));
  // Signed volumes are summed about the surface's own box centre, not the origin: far from the
  // origin (a tool at 1e6) the origin-based sum cancels to noise and can flip its sign.
  Vec3 centre = Vec3::Zero();
  if (nv > 0) {
    Vec3 lo = pos[0], hi = pos[0];
    for (const auto& p : pos) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
    centre = 0.5 * (lo + hi);
  }
  auto signed_volume = [&](const Vec3& _p, const Vec3& _q, const Vec3& _r) {
    return (_p - centre).dot((_q - centre).cross(_r - centre)) / 6.0;
  };
  std::vector<int> order(nv);
  std::iota(order.begin(), order.end(), 0);
  auto lex = [&](int i, int j) {
    const Vec3 &p = pos[i], &q = pos[j];
    if (p[0] != q[0]) return p[0] < q[0];
    if (p[1] != q[1]) return p[1] < q[1];
    if (p[2] != q[2]) return p[2] < q[2];
    return i < j;
  };
  std::sort(order.begin(), order.end(), lex);
  std::vector<int> canon(nv);
  for (int k = 0; k < nv; ++k)
    canon[order[k]] = (k > 0 && pos[order[k]] == pos[order[k - 1]]) ? canon[order[k - 1]] : order[k];

  // Faces in canonical ids; degenerate ones are reported and left out of the topology.
  std::vector<std::array<int, 3>> tri(nf);
  std::vector<char> good(nf, 1);
  for (auto f : _m.faces()) {
    std::array<int, 3> t;
    int k = 0;
    for (auto v : _m.fv_range(f)) t[k++ % 3] = canon[v.idx()];
    tri[f.idx()] = t;
    const Vec3 &p = pos[t[0]], &q = pos[t[1]], &r = pos[t[2]];
    const Vec3 c = (q - p).cross(r - p);
    a.area += 0.5 * c.norm();
    a.volume += signed_volume(p, q, r);
    // Zero area: sine of the largest angle below 1e-12 (exactly collinear up to rounding).
    const double l2 = std::max((q - p).squaredNorm(), std::max((r - q).squaredNorm(), (p - r).squaredNorm()));
    const bool repeated = t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
    if (repeated || c.norm() <= 1e-12 * l2) {
      good[f.idx()] = 0;
      if (a.n_degenerate++ == 0) {
        a.degenerate_face = f.idx();
        a.degenerate_at = (p + q + r) / 3.0;
      }
    }
  }

  // Undirected edges: (lo, hi, face, corner) sorted, then grouped.
  struct Half { int lo, hi, face, k; bool fwd; };
  std::vector<Half> hs;
  hs.reserve(3 * std::size_t(nf));
  for (int f = 0; f < nf; ++f) {
    if (!good[f]) continue;
    for (int k = 0; k < 3; ++k) {
      const int u = tri[f][k], w = tri[f][(k + 1) % 3];
      hs.push_back({std::min(u, w), std::max(u, w), f, k, u < w});
    }
  }
  std::sort(hs.begin(), hs.end(), [](const Half& x, const Half& y) {
    if (x.lo != y.lo) return x.lo < y.lo;
    if (x.hi != y.hi) return x.hi < y.hi;
    return x.face < y.face;
  });
  ToolUnionFind shells(nf), corners(3 * std::size_t(nf));
  // Corner (f, vertex u) id; u is tri[f][k] for one k.
  auto corner = [&](int f, int u) {
    for (int k = 0; k < 3; ++k)
      if (tri[f][k] == u) return 3 * f + k;
    return 3 * f;
  };
  for (std::size_t i = 0; i < hs.size();) {
    std::size_t j = i;
    while (j < hs.size() && hs[j].lo == hs[i].lo && hs[j].hi == hs[i].hi) ++j;
    const std::size_t n = j - i;
    const std::array<Vec3, 2> ends{{pos[hs[i].lo], pos[hs[i].hi]}};
    if (n == 1) {
      if (a.n_boundary++ == 0) a.boundary_edge = ends;
    } else if (n > 2) {
      if (a.n_nonmanifold_edges++ == 0) {
        a.nonmanifold_edge = ends;
        a.nonmanifold_edge_faces = int(n);
      }
    } else {
      const Half &x = hs[i], &y = hs[i + 1];
      if (x.fwd == y.fwd && a.n_misoriented++ == 0) {
        a.misoriented_edge = ends;
        a.misoriented_faces = {{x.face, y.face}};
      }
      shells.unite(x.face, y.face);
      corners.unite(corner(x.face, x.lo), corner(y.face, x.lo));
      corners.unite(corner(x.face, x.hi), corner(y.face, x.hi));
    }
    i = j;
  }

  // Non-manifold vertices: corners around one position that form more than one fan.
  {
    std::vector<std::pair<int, int>> vc;  // (vertex, fan root)
    vc.reserve(3 * std::size_t(nf));
    for (int f = 0; f < nf; ++f)
      if (good[f])
        for (int k = 0; k < 3; ++k) vc.emplace_back(tri[f][k], corners.find(3 * f + k));
    std::sort(vc.begin(), vc.end());
    vc.erase(std::unique(vc.begin(), vc.end()), vc.end());
    for (std::size_t i = 0; i < vc.size();) {
      std::size_t j = i;
      while (j < vc.size() && vc[j].first == vc[i].first) ++j;
      if (j - i > 1 && a.n_nonmanifold_vertices++ == 0) a.nonmanifold_vertex = pos[vc[i].first];
      i = j;
    }
  }

  // Shells and their volumes; an inward shell is a cavity only if another shell's box holds it.
  std::vector<int> shell_of(nf, -1);
  for (int f = 0; f < nf; ++f) {
    if (!good[f]) continue;
    const int r = shells.find(f);
    if (shell_of[r] < 0) {
      shell_of[r] = int(a.shells.size());
      ToolAnalysis::Shell s;
      s.lo = Vec3::Constant(HUGE_VAL);
      s.hi = Vec3::Constant(-HUGE_VAL);
      s.first_face = f;
      a.shells.push_back(s);
    }
    auto& s = a.shells[shell_of[r]];
    const Vec3 &p = pos[tri[f][0]], &q = pos[tri[f][1]], &r2 = pos[tri[f][2]];
    s.n_faces++;
    s.volume += signed_volume(p, q, r2);
    s.lo = s.lo.cwiseMin(p).cwiseMin(q).cwiseMin(r2);
    s.hi = s.hi.cwiseMax(p).cwiseMax(q).cwiseMax(r2);
  }
  for (std::size_t i = 0; i < a.shells.size(); ++i) {
    const auto& s = a.shells[i];
    if (s.volume >= 0) continue;
    bool enclosed = false;
    for (std::size_t j = 0; j < a.shells.size() && !enclosed; ++j) {
      const auto& o = a.shells[j];
      enclosed = j != i && o.volume > -s.volume && (o.lo.array() < s.lo.array()).all() &&
                 (o.hi.array() > s.hi.array()).all();
    }
    if (!enclosed && a.n_inward++ == 0) a.inward_shell = int(i);
  }
  return a;
}

inline std::string tool_fmt_edge(const std::array<Vec3, 2>& _e) {
  return tool_fmt_point(_e[0]) + "-" + tool_fmt_point(_e[1]);
}

} // namespace detail

/// Throws ToolError("<name>: <what is wrong>, e.g. <one location>") for the first defect found,
/// in this order: degenerate triangles, non-manifold edges, inconsistent orientation, boundary
/// edges, non-manifold vertices, inward orientation. Disconnected shells are fine when each is
/// closed; an inward shell is accepted as a cavity when it lies inside another shell's box.
template <class MeshT = ToolMesh>
inline void check_tool(const MeshT& _m, const std::string& _name) {
  using detail::tool_fmt_edge;
  using detail::tool_fmt_point;
  const std::string who = _name.empty() ? std::string("tool") : _name;
  auto fail = [&](const std::string& _what) { throw ToolError(who + ": " + _what); };
  if (_m.n_faces() == 0) fail("no faces");
  const auto a = detail::analyze_tool(_m);
  if (a.n_degenerate)
    fail(std::to_string(a.n_degenerate) + " degenerate triangle(s) (zero area or repeated vertices), e.g. face " +
         std::to_string(a.degenerate_face) + " at " + tool_fmt_point(a.degenerate_at));
  if (a.n_nonmanifold_edges)
    fail("non-manifold: " + std::to_string(a.n_nonmanifold_edges) +
         " edge(s) shared by more than two faces, e.g. edge " + tool_fmt_edge(a.nonmanifold_edge) + " with " +
         std::to_string(a.nonmanifold_edge_faces) + " faces");
  if (a.n_misoriented)
    fail("inconsistently oriented faces: " + std::to_string(a.n_misoriented) +
         " edge(s) run the same way in both faces, e.g. faces " + std::to_string(a.misoriented_faces[0]) +
         " and " + std::to_string(a.misoriented_faces[1]) + " at edge " + tool_fmt_edge(a.misoriented_edge));
  if (a.n_boundary)
    fail("open surface: " + std::to_string(a.n_boundary) + " boundary edge(s), e.g. edge " +
         tool_fmt_edge(a.boundary_edge));
  if (a.n_nonmanifold_vertices)
    fail("non-manifold: " + std::to_string(a.n_nonmanifold_vertices) +
         " vertex(es) where separate sheets touch, e.g. at " + tool_fmt_point(a.nonmanifold_vertex));
  if (a.volume <= 0)
    fail("oriented inward (signed volume " + std::to_string(a.volume) + " <= 0): flip the faces");
  if (a.n_inward) {
    const auto& s = a.shells[a.inward_shell];
    fail(std::to_string(a.n_inward) + " shell(s) oriented inward and not inside another, e.g. the shell of face " +
         std::to_string(s.first_face) + " (" + std::to_string(s.n_faces) + " faces, volume " +
         std::to_string(s.volume) + ")");
  }
}

/// The facts check_tool() judges, plus sizes and feature counts (never throws on bad input).
template <class MeshT = ToolMesh>
inline ToolReport inspect_tool(const MeshT& _m, double _angle_deg = 30.0) {
  ToolReport r;
  const auto a = detail::analyze_tool(_m);
  r.n_vertices = a.n_vertices;
  r.n_faces = a.n_faces;
  r.volume = a.volume;
  r.area = a.area;
  r.n_shells = a.shells.size();
  r.n_boundary_edges = a.n_boundary;
  r.n_nonmanifold_edges = a.n_nonmanifold_edges;
  r.n_nonmanifold_vertices = a.n_nonmanifold_vertices;
  r.n_misoriented_edges = a.n_misoriented;
  r.n_degenerate_faces = a.n_degenerate;
  r.n_inward_shells = a.n_inward;
  r.closed = a.n_faces > 0 && a.n_boundary == 0;
  r.manifold = a.n_faces > 0 && a.n_nonmanifold_edges == 0 && a.n_nonmanifold_vertices == 0;
  r.oriented = a.n_faces > 0 && a.n_misoriented == 0 && a.volume > 0 && a.n_inward == 0;
  const FeatureGraph g = build_feature_graph(_m, _angle_deg);
  r.n_feature_edges = g.n_feature_edges();
  r.n_feature_curves = g.n_curves();
  r.n_corners = g.n_corners();
  r.n_patches = std::size_t(g.n_patches);
  return r;
}

} // namespace hexcut
