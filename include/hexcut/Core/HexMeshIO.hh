#pragma once
/// \file HexMeshIO.hh
/// MeshData <-> HexMeshT. Data arrays become properties named as in the file: an integral
/// 1-component array an int property, a real one a double property, 3 components a Vec3
/// property, anything else a std::vector<double> property; to_data() turns them back.
#include <hexcut/Core/HexMeshT.hh>
#include <hexcut/IO/CutSets.hh>
#include <hexcut/IO/MeshData.hh>
#include <algorithm>
#include <limits>

namespace hexcut {

namespace detail {
template <class Mesh, class Tag>
void import_array(Mesh& _m, const DataArray& _a, std::size_t _n) {
  auto add = [&](auto def) -> auto& {
    using T = decltype(def);
    if constexpr (std::is_same_v<Tag, VertexTag>) return _m.property(_m.template add_vertex_property<T>(_a.name, def));
    else return _m.property(_m.template add_cell_property<T>(_a.name, def));
  };
  const int c = _a.n_components;
  // integral values beyond an int (a file may hold ids up to 2^53) stay doubles
  const bool ints = c == 1 && _a.integral && std::all_of(_a.values.begin(), _a.values.begin() + std::ptrdiff_t(_n), [](double _v) {
    return _v >= double(std::numeric_limits<int>::min()) && _v <= double(std::numeric_limits<int>::max());
  });
  if (ints) { auto& p = add(int(0)); for (std::size_t i = 0; i < _n; ++i) p[i] = int(_a.values[i]); }
  else if (c == 1) { auto& p = add(double(0)); for (std::size_t i = 0; i < _n; ++i) p[i] = _a.values[i]; }
  else if (c == 3) { auto& p = add(Vec3(0, 0, 0)); for (std::size_t i = 0; i < _n; ++i) p[i] = Vec3(_a.values[3 * i], _a.values[3 * i + 1], _a.values[3 * i + 2]); }
  else { auto& p = add(std::vector<double>()); for (std::size_t i = 0; i < _n; ++i) p[i].assign(_a.values.begin() + i * c, _a.values.begin() + (i + 1) * c); }
}

template <class Mesh, class Tag>
void export_arrays(const Mesh& _m, const PropertyContainer& _pc, std::size_t _n, const std::vector<int>& _order,
                   std::vector<DataArray>& _out) {
  for (std::size_t k = 0; k < _pc.size(); ++k) {
    if (!_pc.alive(int(k))) continue;
    const std::string& nm = _pc.name(int(k));
    if (nm.rfind("hexcut:", 0) == 0) continue;  // internal bookkeeping is not written
    DataArray a;
    a.name = nm;
    const auto& t = _pc.type(int(k));
    if (t == typeid(int)) {
      a.integral = true;
      for (int i : _order) a.values.push_back(_pc.template data<int>(int(k))[i]);
    } else if (t == typeid(double)) {
      for (int i : _order) a.values.push_back(_pc.template data<double>(int(k))[i]);
    } else if (t == typeid(Vec3)) {
      a.n_components = 3;
      for (int i : _order) { const Vec3& v = _pc.template data<Vec3>(int(k))[i]; a.values.insert(a.values.end(), {v.x(), v.y(), v.z()}); }
    } else if (t == typeid(std::vector<double>)) {
      const auto& d = _pc.template data<std::vector<double>>(int(k));
      a.n_components = _order.empty() ? 1 : int(d[_order[0]].size());
      bool ok = a.n_components > 0;
      for (int i : _order) ok = ok && int(d[i].size()) == a.n_components;
      if (!ok) continue;
      for (int i : _order) a.values.insert(a.values.end(), d[i].begin(), d[i].end());
    } else {
      continue;
    }
    (void)_m; (void)_n;
    _out.push_back(std::move(a));
  }
}
} // namespace detail

/// Builds the mesh (and its topology) from file content.
namespace detail {
/// Vertices, cells and data arrays of `_d` into `_m` (topology not built yet).
template <class Traits>
void fill_mesh(const MeshData& _d, HexMeshT<Traits>& _m) {
  _m.clear();
  // 1/32 spare room: a cut's pillow layer (a few % of the cells) is then appended without the
  // vectors reallocating, which would briefly hold them twice
  _m.reserve(_d.points.size() + _d.points.size() / 32, _d.hexes.size() + _d.hexes.size() / 32);
  for (const auto& p : _d.points) _m.add_vertex(p);
  for (const auto& h : _d.hexes) {
    typename HexMeshT<Traits>::CellVertices cv;
    for (int i = 0; i < 8; ++i) cv[i] = VertexHandle(h[i]);
    _m.add_cell(cv);
  }
  for (const auto& a : _d.point_data) import_array<HexMeshT<Traits>, VertexTag>(_m, a, _d.points.size());
  for (const auto& a : _d.cell_data) import_array<HexMeshT<Traits>, CellTag>(_m, a, _d.hexes.size());
  // sets ride along as internal 0/1 properties (a side set: a mask of local faces per cell),
  // so they follow deletion and compaction, and a pillow hex copies its parent's
  for (const auto& st : _d.element_sets) {
    auto& p = _m.property(_m.template add_cell_property<int>("hexcut:elset:" + st.name, 0));
    for (int c : st.cells) if (c >= 0 && std::size_t(c) < p.size()) p[c] = 1;
  }
  for (const auto& st : _d.node_sets) {
    auto& p = _m.property(_m.template add_vertex_property<int>("hexcut:nset:" + st.name, 0));
    for (int v : st.nodes) if (v >= 0 && std::size_t(v) < p.size()) p[v] = 1;
  }
  for (const auto& st : _d.side_sets) {
    auto& p = _m.property(_m.template add_cell_property<int>("hexcut:side:" + st.name, 0));
    for (const auto& sd : st.sides)
      if (sd[0] >= 0 && std::size_t(sd[0]) < p.size() && sd[1] >= 0 && sd[1] < 6) p[sd[0]] |= 1 << sd[1];
  }
}
}  // namespace detail

template <class Traits>
void to_mesh(const MeshData& _d, HexMeshT<Traits>& _m) {
  detail::fill_mesh(_d, _m);
  _m.update_topology();
}

template <class Mesh = HexMesh>
Mesh to_mesh(const MeshData& _d) {
  Mesh m;
  to_mesh(_d, m);
  return m;
}

/// The same, consuming the data: its arrays are freed before the topology is built, so the
/// peak memory holds the file content and the topology never at once.
template <class Mesh = HexMesh>
Mesh to_mesh(MeshData&& _d) {
  Mesh m;
  {
    MeshData d(std::move(_d));
    detail::fill_mesh(d, m);
  }
  m.update_topology();
  return m;
}

/// File content of the live cells (deleted cells skipped, all vertices kept).
template <class Traits>
MeshData to_data(const HexMeshT<Traits>& _m) {
  MeshData d;
  d.points.assign(_m.points().begin(), _m.points().end());
  std::vector<int> corder, vorder(_m.n_vertices());
  d.hexes.reserve(_m.n_cells());
  corder.reserve(_m.n_cells());
  for (CellHandle c : _m.cells()) {
    std::array<int, 8> h;
    for (int i = 0; i < 8; ++i) h[i] = _m.cell_vertices(c)[i].idx();
    d.hexes.push_back(h);
    corder.push_back(c.idx());
  }
  for (std::size_t i = 0; i < vorder.size(); ++i) vorder[i] = int(i);
  detail::export_arrays<HexMeshT<Traits>, VertexTag>(_m, _m.vertex_properties(), _m.n_vertices(), vorder, d.point_data);
  detail::export_arrays<HexMeshT<Traits>, CellTag>(_m, _m.cell_properties(), _m.n_cells(), corder, d.cell_data);
  // sets back from their properties: a node set keeps its surviving nodes (not the ones a cut
  // added), a side set the sides of surviving hexes that are still on the boundary
  const auto origin = _m.template find_vertex_property<int>("hexcut_origin_node");
  const auto changed = _m.template find_cell_property<int>("hexcut_changed");
  std::vector<std::array<int, 2>> bsides;  // the output's boundary sides, once a side set needs them
  for (const auto& [name, type] : _m.cell_properties().list()) {
    if (*type != typeid(int)) continue;
    const bool el = name.rfind("hexcut:elset:", 0) == 0, side = name.rfind("hexcut:side:", 0) == 0;
    if (!el && !side) continue;
    const auto& p = _m.property(_m.template find_cell_property<int>(name));
    if (el) {
      ElementSet st{name.substr(13), {}};
      for (std::size_t k = 0; k < corder.size(); ++k) if (p[corder[k]]) st.cells.push_back(int(k));
      d.element_sets.push_back(std::move(st));
      continue;
    }
    if (bsides.empty()) bsides = boundary_sides(d);
    SideSet st{name.substr(12), {}};
    for (std::size_t k = 0; k < corder.size(); ++k) {
      const int mask = p[corder[k]];
      if (!mask || (changed.is_valid() && _m.property(changed)[corder[k]] == 2)) continue;
      for (int f = 0; f < 6; ++f) {
        const std::array<int, 2> sd{int(k), f};
        if ((mask >> f & 1) && std::binary_search(bsides.begin(), bsides.end(), sd)) st.sides.push_back(sd);
      }
    }
    d.side_sets.push_back(std::move(st));
  }
  for (const auto& [name, type] : _m.vertex_properties().list()) {
    if (*type != typeid(int) || name.rfind("hexcut:nset:", 0) != 0) continue;
    const auto& p = _m.property(_m.template find_vertex_property<int>(name));
    NodeSet st{name.substr(12), {}};
    for (std::size_t v = 0; v < p.size(); ++v)
      if (p[v] && !(origin.is_valid() && _m.property(origin)[v] < 0)) st.nodes.push_back(int(v));
    d.node_sets.push_back(std::move(st));
  }
  return d;
}

} // namespace hexcut
