#pragma once
/// \file HexMeshIO.hh
/// MeshData <-> HexMeshT. Data arrays become properties named as in the file: an integral
/// 1-component array an int property, a real one a double property, 3 components a Vec3
/// property, anything else a std::vector<double> property; to_data() turns them back.
#include <hexcut/Core/HexMeshT.hh>
#include <hexcut/IO/MeshData.hh>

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
  if (c == 1 && _a.integral) { auto& p = add(int(0)); for (std::size_t i = 0; i < _n; ++i) p[i] = int(_a.values[i]); }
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
  return d;
}

} // namespace hexcut
