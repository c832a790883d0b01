#pragma once
/// \file Provenance.hh
/// What the cut did to each entity, as arrays an FE user can look at (and a solver can carry):
///  - per hex: `hexcut_origin_cell` (the input hex it is, or grew from as a pillow hex),
///    `hexcut_changed` (0 untouched, 1 a node moved, 2 a new pillow hex), `hexcut_sj` (its
///    scaled Jacobian);
///  - per node: `hexcut_origin_node` (its input node id, -1 for a node the cut added) and
///    `hexcut_entity` (0 none, 1 on a NAGES point, 2 on a curve, 3 on a tool face) with
///    `hexcut_entity_id` (that point's, curve's or tool patch's id; -1 none).
/// The input's real-valued point data is interpolated at every moved or new node from the input
/// field at its new position (trilinear in the input hex that holds it), not copied: a field
/// linear in x stays exactly linear. Integer point data (ids, tags) is copied from the node the
/// new one grew from.
///
/// A mesh cut twice keeps the first cut's origins: the arrays are only created when missing.
#include <hexcut/Core/HexMeshT.hh>
#include <hexcut/Cut/internal/BoundaryModel.hh>
#include <hexcut/Quality/QualityMetric.hh>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

namespace hexcut {

/// The input, as far as provenance needs it: taken before the cut, used after it.
struct ProvenanceSnapshot {
  std::vector<Vec3> points;
  std::vector<std::array<int, 8>> hexes;
  /// real-valued point arrays: name, components, values (points.size() x components)
  struct Field {
    std::string name;
    int n_components = 1;
    std::vector<double> values;
  };
  std::vector<Field> fields;
};

namespace detail {
/// Trilinear shape functions at (u, v, w) in [0,1]^3, VTK hex node order.
inline std::array<double, 8> hex_shape(double _u, double _v, double _w) {
  const double a = 1 - _u, b = 1 - _v, c = 1 - _w;
  return {a * b * c, _u * b * c, _u * _v * c, a * _v * c, a * b * _w, _u * b * _w, _u * _v * _w, a * _v * _w};
}

/// Local coordinates of _p in the hex: damped Newton on the trilinear map, from its centre.
/// The returned `outside` is how far they lie beyond [0,1]^3 (0 inside), +inf when the map
/// cannot be inverted there (no convergence: a folded or degenerate hex).
inline std::pair<Vec3, double> hex_local_coords(const std::array<Vec3, 8>& _x, const Vec3& _p) {
  auto map = [&](const Vec3& _u) {
    const auto N = hex_shape(_u[0], _u[1], _u[2]);
    Vec3 f = -_p;
    for (int i = 0; i < 8; ++i) f += N[i] * _x[i];
    return f;
  };
  double size = 0;
  for (int i = 1; i < 8; ++i) size = std::max(size, (_x[i] - _x[0]).norm());
  const double tol = 1e-12 * (size > 0 ? size : 1.0);
  Vec3 u(0.5, 0.5, 0.5), f = map(u);
  for (int it = 0; it < 50 && f.norm() > tol; ++it) {
    // derivatives of the map along u, v, w
    const double a = 1 - u[0], b = 1 - u[1], c = 1 - u[2];
    Eigen::Matrix3d J;
    J.col(0) = b * c * (_x[1] - _x[0]) + u[1] * c * (_x[2] - _x[3]) + b * u[2] * (_x[5] - _x[4]) + u[1] * u[2] * (_x[6] - _x[7]);
    J.col(1) = a * c * (_x[3] - _x[0]) + u[0] * c * (_x[2] - _x[1]) + a * u[2] * (_x[7] - _x[4]) + u[0] * u[2] * (_x[6] - _x[5]);
    J.col(2) = a * b * (_x[4] - _x[0]) + u[0] * b * (_x[5] - _x[1]) + u[0] * u[1] * (_x[6] - _x[2]) + a * u[1] * (_x[7] - _x[3]);
    if (!(std::abs(J.determinant()) > 1e-300)) break;
    const Vec3 step = J.inverse() * f;
    if (!step.allFinite()) break;
    // halve the step until the residual falls (a full step can overshoot in a distorted hex)
    double t = 1.0;
    Vec3 un = u - step, fn = map(un);
    for (int k = 0; k < 20 && !(fn.norm() < f.norm()); ++k) { t *= 0.5; un = u - t * step; fn = map(un); }
    if (!(fn.norm() < f.norm())) break;
    u = un;
    f = fn;
    if (u.cwiseAbs().maxCoeff() > 10) break;
  }
  if (!(f.norm() <= 1e-9 * (size > 0 ? size : 1.0))) return {u, std::numeric_limits<double>::infinity()};
  double out = 0;
  for (int k = 0; k < 3; ++k) out = std::max({out, -u[k], u[k] - 1});
  return {u, out};
}
}  // namespace detail

/// Creates the provenance arrays a cut needs (when missing) and takes the snapshot of the input
/// (its real-valued point data only when there is some to interpolate).
template <class Mesh>
ProvenanceSnapshot begin_provenance(Mesh& _m) {
  ProvenanceSnapshot S;
  if (!_m.template find_cell_property<int>("hexcut_origin_cell").is_valid()) {
    auto& p = _m.property(_m.template add_cell_property<int>("hexcut_origin_cell", -1));
    for (std::size_t c = 0; c < p.size(); ++c) p[c] = int(c);
  }
  if (!_m.template find_vertex_property<int>("hexcut_origin_node").is_valid()) {
    auto& p = _m.property(_m.template add_vertex_property<int>("hexcut_origin_node", -1));
    for (std::size_t v = 0; v < p.size(); ++v) p[v] = int(v);
  }
  // the positions before the first cut, to tell moved nodes, and which hexes a cut added;
  // internal (not written), and kept by a second cut of the same mesh
  if (!_m.template find_vertex_property<Vec3>("hexcut:origin_point").is_valid()) {
    auto& p = _m.property(_m.template add_vertex_property<Vec3>("hexcut:origin_point", Vec3::Zero()));
    for (VertexHandle v : _m.vertices()) p[v.idx()] = _m.point(v);
  }
  if (!_m.template find_cell_property<int>("hexcut:new").is_valid()) _m.template add_cell_property<int>("hexcut:new", 0);
  for (const auto& [name, type] : _m.vertex_properties().list()) {
    if (name.rfind("hexcut", 0) == 0) continue;
    ProvenanceSnapshot::Field f;
    f.name = name;
    if (*type == typeid(double)) {
      const auto& d = _m.property(_m.template find_vertex_property<double>(name));
      f.values.assign(d.begin(), d.end());
    } else if (*type == typeid(Vec3)) {
      f.n_components = 3;
      for (const Vec3& x : _m.property(_m.template find_vertex_property<Vec3>(name))) f.values.insert(f.values.end(), {x.x(), x.y(), x.z()});
    } else {
      continue;  // ints are ids or tags: copied, never interpolated; others are rare
    }
    S.fields.push_back(std::move(f));
  }
  if (!S.fields.empty()) {
    S.points.assign(_m.points().begin(), _m.points().end());
    for (CellHandle c : _m.cells()) {
      std::array<int, 8> h;
      for (int i = 0; i < 8; ++i) h[i] = _m.cell_vertices(c)[i].idx();
      S.hexes.push_back(h);
    }
  }
  return S;
}

/// Marks the cells with storage index in [_first, _last) as new (a stage just added them).
template <class Mesh>
void mark_new_cells(Mesh& _m, std::size_t _first, std::size_t _last = std::size_t(-1)) {
  auto ph = _m.template find_cell_property<int>("hexcut:new");
  if (!ph.is_valid()) return;
  auto& p = _m.property(ph);
  for (std::size_t c = _first; c < p.size() && c < _last; ++c) p[c] = 1;
}

/// Marks the vertices from index `_first` on as new: no input node of their own.
template <class Mesh>
void mark_new_nodes(Mesh& _m, std::size_t _first) {
  auto ph = _m.template find_vertex_property<int>("hexcut_origin_node");
  if (!ph.is_valid()) return;
  auto& p = _m.property(ph);
  for (std::size_t v = _first; v < p.size(); ++v) p[v] = -1;
}

/// Fills hexcut_changed, hexcut_sj (the scaled Jacobian whatever metric the cut optimised: the
/// name says what it holds, and it is what FE pre-processors show), hexcut_entity (from the final node
/// constraints, empty = none) and interpolates the snapshot's fields at moved and new nodes.
/// `_h` sizes the search grid.
template <class Mesh>
void end_provenance(Mesh& _m, const ProvenanceSnapshot& _S, const std::vector<NodeConstraint>& _constraint, double _h) {
  auto op = _m.template find_vertex_property<Vec3>("hexcut:origin_point");
  auto onode = _m.template find_vertex_property<int>("hexcut_origin_node");
  auto cnew = _m.template find_cell_property<int>("hexcut:new");
  if (!op.is_valid() || !onode.is_valid() || !cnew.is_valid()) return;
  std::vector<unsigned char> moved(_m.n_vertices(), 0);
  for (VertexHandle v : _m.vertices())
    moved[v.idx()] = _m.property(onode, v) < 0 || _m.point(v) != _m.property(op, v);
  auto ch = _m.template find_cell_property<int>("hexcut_changed");
  if (!ch.is_valid()) ch = _m.template add_cell_property<int>("hexcut_changed", 0);
  auto sj = _m.template find_cell_property<double>("hexcut_sj");
  if (!sj.is_valid()) sj = _m.template add_cell_property<double>("hexcut_sj", 0.0);
  for (CellHandle c : _m.cells()) {
    int changed = _m.property(cnew, c) ? 2 : 0;
    if (!changed)
      for (VertexHandle v : _m.cell_vertices(c)) if (moved[v.idx()]) { changed = 1; break; }
    _m.property(ch, c) = changed;
    _m.property(sj, c) = hex_score<ScaledJacobian>(_m.cell_points(c));  // a degenerate hex counts as inverted (-1)
  }
  // entity and its id (NAGES point or curve id, tool patch id); a node this cut left on no
  // entity keeps what an earlier cut gave it
  auto ent = _m.template find_vertex_property<int>("hexcut_entity");
  if (!ent.is_valid()) ent = _m.template add_vertex_property<int>("hexcut_entity", 0);
  auto eid = _m.template find_vertex_property<int>("hexcut_entity_id");
  if (!eid.is_valid()) eid = _m.template add_vertex_property<int>("hexcut_entity_id", -1);
  for (VertexHandle v : _m.vertices()) {
    int e = 0;
    if (std::size_t(v.idx()) < _constraint.size()) {
      const NodeConstraint& c = _constraint[v.idx()];
      if ((c.kind == NodeConstraint::Fixed && c.id >= 0) || c.kind == NodeConstraint::NearPoint) e = 1;
      else if (c.kind == NodeConstraint::ToolCurve || c.kind == NodeConstraint::NearToolCurve) e = 2;
      else if (c.kind == NodeConstraint::ToolPatch) e = 3;
      if (e) { _m.property(ent, v) = e; _m.property(eid, v) = c.id; }
    }
  }
  if (_S.fields.empty()) return;
  // input hexes by a grid of cell size h over their boxes
  const double g = _h > 0 ? _h : 1.0;
  // cells by integer index: offsets are added to indices, never to coordinates (p + g rounds)
  auto cell_of = [&](double _x) { return (long long)std::floor(_x / g); };
  auto key = [](long long _i, long long _j, long long _l) { return (_i * 73856093LL) ^ (_j * 19349663LL) ^ (_l * 83492791LL); };
  std::unordered_map<long long, std::vector<int>> grid;
  for (std::size_t c = 0; c < _S.hexes.size(); ++c) {
    Vec3 lo = _S.points[_S.hexes[c][0]], hi = lo;
    for (int i : _S.hexes[c]) { lo = lo.cwiseMin(_S.points[i]); hi = hi.cwiseMax(_S.points[i]); }
    for (long long x = cell_of(lo.x()); x <= cell_of(hi.x()); ++x)
      for (long long y = cell_of(lo.y()); y <= cell_of(hi.y()); ++y)
        for (long long z = cell_of(lo.z()); z <= cell_of(hi.z()); ++z) grid[key(x, y, z)].push_back(int(c));
  }
  for (VertexHandle v : _m.vertices()) {
    if (!moved[v.idx()]) continue;
    const Vec3 p = _m.point(v);
    // the hex holding p, else the one it lies least outside of (a node projected onto a
    // curved tool face may sit a hair beyond the input's faceted surface)
    int best = -1;
    Vec3 bu;
    double bout = std::numeric_limits<double>::infinity();
    for (int ring = 0; ring <= 1 && bout > 1e-9; ++ring)
      for (int dx = -ring; dx <= ring; ++dx)
        for (int dy = -ring; dy <= ring; ++dy)
          for (int dz = -ring; dz <= ring; ++dz) {
            auto it = grid.find(key(cell_of(p.x()) + dx, cell_of(p.y()) + dy, cell_of(p.z()) + dz));
            if (it == grid.end()) continue;
            for (int c : it->second) {
              std::array<Vec3, 8> x;
              for (int i = 0; i < 8; ++i) x[i] = _S.points[_S.hexes[c][i]];
              auto [u, out] = detail::hex_local_coords(x, p);
              if (out < bout) { bout = out; best = c; bu = u; }
            }
          }
    if (best < 0) continue;  // far from every input hex: keeps the copied value
    // a node a little outside the input (moved on its faceted boundary, which the bilinear
    // hexes bulge past) is extrapolated from the nearest hex, which keeps a linear field exact;
    // one farther out takes the value on that hex's surface
    if (bout > 0.25)
      for (int k2 = 0; k2 < 3; ++k2) bu[k2] = std::clamp(bu[k2], 0.0, 1.0);
    const auto N = detail::hex_shape(bu[0], bu[1], bu[2]);
    for (const auto& f : _S.fields) {
      std::vector<double> val(std::size_t(f.n_components), 0.0);
      for (int i = 0; i < 8; ++i)
        for (int q = 0; q < f.n_components; ++q) val[q] += N[i] * f.values[std::size_t(_S.hexes[best][i]) * f.n_components + q];
      if (f.n_components == 1) _m.property(_m.template find_vertex_property<double>(f.name), v) = val[0];
      else _m.property(_m.template find_vertex_property<Vec3>(f.name), v) = Vec3(val[0], val[1], val[2]);
    }
  }
}

}  // namespace hexcut
