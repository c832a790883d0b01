#pragma once
/// \file Refinement.hh
/// Conforming local 3-refinement of an all-hex mesh by templates: the hexes around a set of
/// marked nodes are split so that cells there are a third of the size, and the mesh stays
/// conforming without hanging nodes. No grid structure is assumed: templates are mapped into
/// each hex trilinearly.
///
/// The rule that keeps neighbours conforming: an edge is *refined* when both its end nodes are
/// marked; it is split in three, every other edge stays whole. A face then shows one of three
/// patterns, decided by the face alone, so both hexes sharing it agree:
///  - no refined edge: whole;
///  - one refined edge: the 1-to-3 transition (three quads on the split edge, one on the
///    opposite edge, two interior nodes two thirds of the way across);
///  - four: 3 x 3.
/// A hex then needs one of four templates: none, one refined edge (5 hexes), one refined face
/// (13 hexes) or all (27 hexes). In a unit cube their worst scaled Jacobians are 0.577 (edge) and
/// 0.5 (face): the node heights (2/3 on the faces, 1/3 for the face template's inner nodes) are
/// the best of a search over twelfths. Marks are closed first (close_marks) so no hex has any other
/// configuration: refined edges that lie in one face mark that face, any others the hex.
///
///   std::vector<unsigned char> marked(points.size(), 0);  ... mark nodes ...
///   hexcut::close_marks(hexes, marked);
///   hexcut::RefinedMesh r = hexcut::refine_marked(points, hexes, marked);
///
/// The input nodes keep their indices (new ones follow), so data on them stays valid;
/// `RefinedMesh::parent` names the input hex each new hex lies in.
#include <hexcut/Core/Types.hh>
#include <algorithm>
#include <array>
#include <bitset>
#include <map>
#include <vector>

namespace hexcut {

struct RefinedMesh {
  std::vector<Vec3> points;                 ///< the input points first, then the new ones
  std::vector<std::array<int, 8>> hexes;
  std::vector<int> parent;                  ///< per hex: the input hex it lies in
  /// per hex and local face (S1..S6 order): the face of the parent it lies on, or -1 inside
  std::vector<std::array<signed char, 6>> parent_face;
  /// per new node (index - input size): the input nodes it interpolates, weights in 1/1728
  std::vector<std::vector<std::pair<int, int>>> sources;
  std::size_t refined_hexes = 0;            ///< input hexes that were split (any template)
};

namespace detail {

// Reference coordinates are integers in twelfths of the unit cube (VTK corner order), so
// every template node has an exact trilinear weight in 1/1728 on the corners of its hex.
using RefPoint = std::array<int, 3>;

struct RefTemplate {
  std::vector<RefPoint> nodes;
  std::vector<std::array<int, 8>> hexes;
};

inline const std::array<RefPoint, 8>& ref_corners() {
  static const std::array<RefPoint, 8> c = {{{0, 0, 0}, {12, 0, 0}, {12, 12, 0}, {0, 12, 0},
                                             {0, 0, 12}, {12, 0, 12}, {12, 12, 12}, {0, 12, 12}}};
  return c;
}

/// Hex edges and faces by corner (VTK order).
inline const std::array<std::array<int, 2>, 12>& ref_edges() {
  static const std::array<std::array<int, 2>, 12> e = {{{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                                        {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}}};
  return e;
}
inline const std::array<std::array<int, 4>, 6>& ref_faces() {
  static const std::array<std::array<int, 4>, 6> f = {{{0, 1, 2, 3}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                                       {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}};
  return f;
}

/// Signed volume sign of a template hex in reference coordinates (at its centre), so a
/// template written in either orientation is stored right-handed.
inline void orient(const std::vector<RefPoint>& _n, std::array<int, 8>& _h) {
  auto v = [&](int i) { return Vec3(_n[_h[i]][0], _n[_h[i]][1], _n[_h[i]][2]); };
  Vec3 a = (v(1) + v(2) + v(5) + v(6)) - (v(0) + v(3) + v(4) + v(7));
  Vec3 b = (v(2) + v(3) + v(6) + v(7)) - (v(0) + v(1) + v(4) + v(5));
  Vec3 c = (v(4) + v(5) + v(6) + v(7)) - (v(0) + v(1) + v(2) + v(3));
  if (a.dot(b.cross(c)) < 0) { std::swap(_h[1], _h[3]); std::swap(_h[5], _h[7]); }
}

/// Builds a template from named points and hexes over them.
class TemplateBuilder {
public:
  int at(int x, int y, int z) {
    RefPoint p{x, y, z};
    auto it = index_.find(p);
    if (it != index_.end()) return it->second;
    t_.nodes.push_back(p);
    return index_[p] = int(t_.nodes.size()) - 1;
  }
  void hex(std::array<RefPoint, 8> _c) {
    std::array<int, 8> h;
    for (int i = 0; i < 8; ++i) h[i] = at(_c[i][0], _c[i][1], _c[i][2]);
    orient(t_.nodes, h);
    t_.hexes.push_back(h);
  }
  RefTemplate done() { return std::move(t_); }

private:
  RefTemplate t_;
  std::map<RefPoint, int> index_;
};

/// All edges refined: 27 hexes.
inline const RefTemplate& template_full() {
  static const RefTemplate t = [] {
    TemplateBuilder b;
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) {
          auto P = [&](int di, int dj, int dk) { return RefPoint{4 * (i + di), 4 * (j + dj), 4 * (k + dk)}; };
          b.hex({P(0, 0, 0), P(1, 0, 0), P(1, 1, 0), P(0, 1, 0), P(0, 0, 1), P(1, 0, 1), P(1, 1, 1), P(0, 1, 1)});
        }
    return b.done();
  }();
  return t;
}

/// Edge 0-1 (x axis, y = z = 0) refined: 5 hexes; the faces y = 0 and z = 0 show the 1-to-3
/// transition, the other four are whole.
inline const RefTemplate& template_edge() {
  static const RefTemplate t = [] {
    TemplateBuilder b;
    const RefPoint A{0, 0, 0}, p1{4, 0, 0}, p2{8, 0, 0}, B{12, 0, 0}, D{0, 12, 0}, C{12, 12, 0}, E{0, 0, 12},
        F{12, 0, 12}, H{0, 12, 12}, G{12, 12, 12}, s1{4, 8, 0}, s2{8, 8, 0}, r1{4, 0, 8}, r2{8, 0, 8},
        t1{4, 8, 8}, t2{8, 8, 8};
    b.hex({A, p1, s1, D, E, r1, t1, H});
    b.hex({p1, p2, s2, s1, r1, r2, t2, t1});
    b.hex({p2, B, C, s2, r2, F, G, t2});
    b.hex({s1, s2, C, D, t1, t2, G, H});
    b.hex({r1, r2, F, E, t1, t2, G, H});
    return b.done();
  }();
  return t;
}

/// Face z = 0 (corners 0-3) refined: 13 hexes; that face is 3 x 3, the four side faces show
/// the 1-to-3 transition from it, the top is whole. Nine cells stand on the 3 x 3 face (the
/// inner four reach the interior nodes m at height mu), two wedges take the front and back
/// corners, and two slabs close the middle row.
inline const RefTemplate& template_face() {
  static const RefTemplate t = [] {
    TemplateBuilder b;
    const int mu = 4;  // height of the interior nodes, in twelfths
    auto g = [](int i, int j) { return RefPoint{4 * i, 4 * j, 0}; };
    auto m = [&](int i, int j) { return RefPoint{4 * i, 4 * j, mu}; };
    const RefPoint f1{4, 0, 8}, f2{8, 0, 8}, b1{4, 12, 8}, b2{8, 12, 8}, l1{0, 4, 8}, l2{0, 8, 8}, r1{12, 4, 8},
        r2{12, 8, 8}, t00{0, 0, 12}, t10{12, 0, 12}, t11{12, 12, 12}, t01{0, 12, 12};
    b.hex({g(1, 1), g(2, 1), g(2, 2), g(1, 2), m(1, 1), m(2, 1), m(2, 2), m(1, 2)});
    b.hex({g(1, 0), g(2, 0), g(2, 1), g(1, 1), f1, f2, m(2, 1), m(1, 1)});
    b.hex({g(1, 2), g(2, 2), g(2, 3), g(1, 3), m(1, 2), m(2, 2), b2, b1});
    b.hex({g(0, 1), g(1, 1), g(1, 2), g(0, 2), l1, m(1, 1), m(1, 2), l2});
    b.hex({g(2, 1), g(3, 1), g(3, 2), g(2, 2), m(2, 1), r1, r2, m(2, 2)});
    b.hex({g(0, 0), g(1, 0), g(1, 1), g(0, 1), t00, f1, m(1, 1), l1});
    b.hex({g(2, 0), g(3, 0), g(3, 1), g(2, 1), f2, t10, r1, m(2, 1)});
    b.hex({g(2, 2), g(3, 2), g(3, 3), g(2, 3), m(2, 2), r2, t11, b2});
    b.hex({g(0, 2), g(1, 2), g(1, 3), g(0, 3), l2, m(1, 2), b1, t01});
    b.hex({f1, f2, m(2, 1), m(1, 1), t00, t10, r1, l1});
    b.hex({b2, b1, m(1, 2), m(2, 2), t11, t01, l2, r2});
    b.hex({l1, m(1, 1), m(2, 1), r1, l2, m(1, 2), m(2, 2), r2});
    b.hex({l1, r1, t10, t00, l2, r2, t11, t01});
    return b.done();
  }();
  return t;
}

/// The 24 rotations of the cube: the corner each corner goes to, and the map of reference
/// coordinates (signed axis permutation about the centre).
struct CubeRotation {
  std::array<int, 8> corner;
  std::array<int, 3> axis;  // output axis d takes input axis axis[d]
  std::array<int, 3> sign;
  RefPoint apply(const RefPoint& _p) const {
    RefPoint q;
    for (int d = 0; d < 3; ++d) q[d] = sign[d] > 0 ? _p[axis[d]] : 12 - _p[axis[d]];
    return q;
  }
};

inline const std::vector<CubeRotation>& cube_rotations() {
  static const std::vector<CubeRotation> r = [] {
    std::vector<CubeRotation> out;
    std::array<int, 3> perm{0, 1, 2};
    do {
      for (int s = 0; s < 8; ++s) {
        CubeRotation R;
        R.axis = perm;
        for (int d = 0; d < 3; ++d) R.sign[d] = (s >> d) & 1 ? -1 : 1;
        // determinant of the signed permutation
        int inv = 0;
        for (int i = 0; i < 3; ++i)
          for (int j = i + 1; j < 3; ++j) inv += perm[i] > perm[j];
        const int det = (inv % 2 ? -1 : 1) * R.sign[0] * R.sign[1] * R.sign[2];
        if (det < 0) continue;
        for (int k = 0; k < 8; ++k) {
          RefPoint q = R.apply(ref_corners()[k]);
          R.corner[k] = int(std::find(ref_corners().begin(), ref_corners().end(), q) - ref_corners().begin());
        }
        out.push_back(R);
      }
    } while (std::next_permutation(perm.begin(), perm.end()));
    return out;
  }();
  return r;
}

/// Per local face: the bit mask (over ref_edges) of its four edges.
inline const std::array<unsigned, 6>& face_edge_masks() {
  static const std::array<unsigned, 6> m = [] {
    std::array<unsigned, 6> out{};
    for (int f = 0; f < 6; ++f)
      for (int e = 0; e < 12; ++e) {
        const auto& F = ref_faces()[f];
        const auto& E = ref_edges()[e];
        if (std::count(F.begin(), F.end(), E[0]) && std::count(F.begin(), F.end(), E[1])) out[f] |= 1u << e;
      }
    return out;
  }();
  return m;
}

/// The bit mask of a hex's refined edges: both ends marked.
inline unsigned refined_edges(const std::array<int, 8>& _h, const std::vector<unsigned char>& _marked) {
  unsigned mask = 0;
  for (int e = 0; e < 12; ++e)
    if (_marked[_h[ref_edges()[e][0]]] && _marked[_h[ref_edges()[e][1]]]) mask |= 1u << e;
  return mask;
}

/// Which template a hex needs from the marks on its corners, and where: kind 0 none, 1 edge
/// (local edge id), 2 face (local face id), 3 all; -1 a configuration close_marks resolves.
inline std::pair<int, int> refine_config(const std::array<int, 8>& _h, const std::vector<unsigned char>& _marked) {
  const unsigned mask = refined_edges(_h, _marked);
  const int n = std::bitset<12>(mask).count();
  if (n == 0) return {0, -1};
  if (n == 1) {
    int e = 0;
    while (!((mask >> e) & 1u)) ++e;
    return {1, e};
  }
  if (n == 12) return {3, -1};
  for (int f = 0; f < 6; ++f)
    if (mask == face_edge_masks()[f]) return {2, f};
  return {-1, -1};
}

}  // namespace detail

/// Adds marks until every hex has one of the four refinable configurations: refined edges
/// that all lie in one face mark that face's nodes, any other set marks the whole hex.
/// Returns the number of nodes it added.
inline std::size_t close_marks(const std::vector<std::array<int, 8>>& _hexes, std::vector<unsigned char>& _marked) {
  std::size_t added = 0;
  for (bool changed = true; changed;) {
    changed = false;
    for (const auto& h : _hexes) {
      if (detail::refine_config(h, _marked).first >= 0) continue;
      // the face holding every refined edge, if there is one
      const unsigned mask = detail::refined_edges(h, _marked);
      int face = -1;
      for (int f = 0; f < 6 && face < 0; ++f)
        if ((mask & ~detail::face_edge_masks()[f]) == 0) face = f;
      auto mark = [&](int v) { if (!_marked[v]) { _marked[v] = 1; ++added; changed = true; } };
      if (face >= 0) for (int c : detail::ref_faces()[face]) mark(h[c]);
      else for (int v : h) mark(v);
    }
  }
  return added;
}

/// Splits every hex by the template its marks call for (close_marks must have run). Nodes
/// shared between hexes are made once: a node is keyed by the input nodes it interpolates and
/// their exact weights, which both hexes of a shared face or edge compute alike.
inline RefinedMesh refine_marked(const std::vector<Vec3>& _points, const std::vector<std::array<int, 8>>& _hexes,
                                 const std::vector<unsigned char>& _marked) {
  using namespace detail;
  RefinedMesh out;
  out.points = _points;
  std::map<std::vector<std::pair<int, int>>, int> made;
  for (std::size_t c = 0; c < _hexes.size(); ++c) {
    const auto& h = _hexes[c];
    const auto cfg = refine_config(h, _marked);
    if (cfg.first <= 0) {
      out.hexes.push_back(h);
      out.parent.push_back(int(c));
      out.parent_face.push_back({0, 1, 2, 3, 4, 5});
      continue;
    }
    ++out.refined_hexes;
    const RefTemplate& T = cfg.first == 1 ? template_edge() : cfg.first == 2 ? template_face() : template_full();
    // the rotation that takes the template's refined edge (0-1) or face (0-3) onto this hex's
    const CubeRotation* R = &cube_rotations()[0];
    if (cfg.first != 3)
      for (const auto& rot : cube_rotations()) {
        bool fits;
        if (cfg.first == 1) {
          const auto& E = ref_edges()[cfg.second];
          fits = (rot.corner[0] == E[0] && rot.corner[1] == E[1]) || (rot.corner[0] == E[1] && rot.corner[1] == E[0]);
        } else {
          const auto& F = ref_faces()[cfg.second];
          fits = true;
          for (int k = 0; k < 4; ++k) fits = fits && std::count(F.begin(), F.end(), rot.corner[k]);
        }
        if (fits) { R = &rot; break; }
      }
    std::vector<int> local(T.nodes.size());
    std::vector<RefPoint> at(T.nodes.size());
    for (std::size_t i = 0; i < T.nodes.size(); ++i) {
      const RefPoint q = at[i] = R->apply(T.nodes[i]);
      std::vector<std::pair<int, int>> key;
      for (int k = 0; k < 8; ++k) {
        int w = 1;
        for (int d = 0; d < 3; ++d) w *= ref_corners()[k][d] ? q[d] : 12 - q[d];
        if (w) key.emplace_back(h[k], w);
      }
      std::sort(key.begin(), key.end());
      if (key.size() == 1) { local[i] = key[0].first; continue; }  // an input corner
      auto it = made.find(key);
      if (it == made.end()) {
        Vec3 p = Vec3::Zero();
        for (const auto& [v, w] : key) p += (double(w) / 1728.0) * _points[v];
        out.points.push_back(p);
        out.sources.push_back(key);
        it = made.emplace(std::move(key), int(out.points.size()) - 1).first;
      }
      local[i] = it->second;
    }
    // the parent face a child face lies on: all four nodes on that face's plane
    auto on_face = [&](const RefPoint& _q, int _f) {
      const auto& F = ref_faces()[_f];
      for (int d = 0; d < 3; ++d) {
        const int v = ref_corners()[F[0]][d];
        bool fixed = true;
        for (int k : F) fixed = fixed && ref_corners()[k][d] == v;
        if (fixed) return _q[d] == v;
      }
      return false;
    };
    for (const auto& th : T.hexes) {
      std::array<int, 8> nh;
      for (int k = 0; k < 8; ++k) nh[k] = local[th[k]];
      out.hexes.push_back(nh);
      out.parent.push_back(int(c));
      std::array<signed char, 6> pf;
      for (int cf = 0; cf < 6; ++cf) {
        pf[cf] = -1;
        for (int f = 0; f < 6 && pf[cf] < 0; ++f) {
          bool all = true;
          for (int k : ref_faces()[cf]) all = all && on_face(at[th[k]], f);
          if (all) pf[cf] = static_cast<signed char>(f);
        }
      }
      out.parent_face.push_back(pf);
    }
  }
  return out;
}

}  // namespace hexcut
