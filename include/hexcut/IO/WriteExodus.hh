#pragma once
/// \file WriteExodus.hh
/// Exodus II writer (.exo, .e), through Debian's libexodusii (the C API on netCDF). Built only
/// with HEXCUT_WITH_EXODUS (target hexcut::exodus); without it write_exodus() throws an
/// IoError saying so. The mapping is in Exodus.hh.
#include <hexcut/IO/IOCommon.hh>
#include <hexcut/IO/MeshData.hh>
#include <hexcut/IO/ReadExodus.hh>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#if defined(HEXCUT_WITH_EXODUS)
#include <exodusII.h>
#include <netcdf.h>
#endif

namespace hexcut {
namespace detail {

#if defined(HEXCUT_WITH_EXODUS)
/// An open Exodus file, closed on every path out.
struct ExodusFile {
  int id = -1;
  ~ExodusFile() { if (id >= 0) ex_close(id); }
};

/// Names pass to and from the library as char*[]: here, rows of one fixed width in one block,
/// NUL-filled, each row's pointer in `ptr` (rows hold up to MAX_STR_LENGTH characters).
/// (Writer only: the reader reads names with netCDF, ReadExodus.hh.)
struct ExodusNames {
  static constexpr std::size_t width = MAX_STR_LENGTH + 2;
  std::vector<char> rows;
  std::vector<char*> ptr;
  explicit ExodusNames(std::size_t _n) : rows(std::max<std::size_t>(_n, 1) * width, 0) {
    for (std::size_t i = 0; i < _n; ++i) ptr.push_back(rows.data() + i * width);
  }
  explicit ExodusNames(const std::vector<std::string>& _names) : ExodusNames(_names.size()) {
    for (std::size_t i = 0; i < _names.size(); ++i)
      std::copy_n(_names[i].begin(), std::min<std::size_t>(_names[i].size(), MAX_STR_LENGTH), ptr[i]);
  }
  std::vector<std::string> strings() const {
    std::vector<std::string> o;
    for (char* p : ptr) o.emplace_back(p, strnlen(p, width - 1));
    return o;
  }
};

inline void exodus_check(int _rc, const std::string& _path, const char* _what) {
  if (_rc < 0) throw IoError(_path, _what, "Exodus II library error");
}
#endif

}  // namespace detail

/// Writes an Exodus II file (see the file comment for the mapping). Atomic like every writer:
/// the file appears complete or not at all. Throws IoError.
inline void write_exodus(const std::string& _path, const MeshData& _m) {
#if !defined(HEXCUT_WITH_EXODUS)
  (void)_m;
  throw IoError(_path, "format", "Exodus II support was not built (install libexodusii-dev and rebuild)");
#else
  detail::check_for_write(_path, _m);
  const int nn = int(_m.points.size()), ne = int(_m.hexes.size());
  // blocks from the volume tags
  std::vector<int> tag(ne, 1);
  for (const auto& a : _m.cell_data)
    if (a.name == "gmsh:physical" && a.n_components == 1 && a.values.size() == std::size_t(ne)) {
      for (int c = 0; c < ne; ++c) tag[c] = int(a.values[c]);
      break;
    }
  std::map<int, std::vector<int>> blocks;  // id -> cells, in input order
  for (int c = 0; c < ne; ++c) blocks[tag[c] > 0 ? tag[c] : 1].push_back(c);
  std::vector<int> order, file_pos(ne);  // file position -> cell, cell -> file position (1-based)
  for (auto& [id, cells] : blocks) order.insert(order.end(), cells.begin(), cells.end());
  for (int p = 0; p < ne; ++p) file_pos[order[p]] = p + 1;

  // The library writes a file of its own: a scratch file beside the target (created
  // exclusively under a random name, removed on every way out), then copied through an
  // AtomicFile so that a failed or interrupted write leaves nothing behind.
  ex_opts(0);  // no messages, no abort: errors come back as return codes, and become ours
  detail::ExodusFile f;
  const detail::ScratchFile scratch(_path, ".exo-tmp-", [&](const std::string& _name) {
    int cpu = sizeof(double), io = sizeof(double);
    f.id = ex_create(_name.c_str(), EX_NOCLOBBER, &cpu, &io);
    return f.id >= 0;
  });
  const std::string& tmp = scratch.path();
  {
    // The library creates the file without fill values, and writes a variable name's
    // characters but not always the NULs after them; filled, a name row ends in NULs, not in
    // whatever bytes the buffer held (the Exodus id is the NetCDF id).
    int old_fill = 0;
    nc_set_fill(f.id, NC_FILL, &old_fill);

    ex_init_params ip{};
    std::snprintf(ip.title, sizeof ip.title, "hexcut");
    ip.num_dim = 3;
    ip.num_nodes = nn;
    ip.num_elem = ne;
    ip.num_elem_blk = int64_t(blocks.size());
    ip.num_node_sets = int64_t(_m.node_sets.size());
    ip.num_side_sets = int64_t(_m.side_sets.size());
    ip.num_elem_sets = int64_t(_m.element_sets.size());
    ip.num_elem_maps = 0;
    detail::exodus_check(ex_put_init_ext(f.id, &ip), _path, "header");
    std::vector<double> x(nn), y(nn), z(nn);
    for (int i = 0; i < nn; ++i) { x[i] = _m.points[i].x(); y[i] = _m.points[i].y(); z[i] = _m.points[i].z(); }
    detail::exodus_check(ex_put_coord(f.id, x.data(), y.data(), z.data()), _path, "coordinates");
    auto put_names = [&](ex_entity_type _t, const std::vector<std::string>& _names) {
      if (_names.empty()) return;
      detail::ExodusNames b(_names);
      detail::exodus_check(ex_put_names(f.id, _t, b.ptr.data()), _path, "names");
    };
    std::vector<std::string> bnames;
    for (auto& [id, cells] : blocks) {
      detail::exodus_check(ex_put_block(f.id, EX_ELEM_BLOCK, id, "HEX8", int64_t(cells.size()), 8, 0, 0, 0), _path, "block");
      std::vector<int> conn;
      conn.reserve(cells.size() * 8);
      for (int c : cells) for (int k = 0; k < 8; ++k) conn.push_back(_m.hexes[c][k] + 1);
      detail::exodus_check(ex_put_conn(f.id, EX_ELEM_BLOCK, id, conn.data(), nullptr, nullptr), _path, "connectivity");
      std::string name = "block_" + std::to_string(id);
      for (const auto& g : _m.group_names) if (g.dim == 3 && g.tag == id && !g.name.empty()) name = g.name;
      bnames.push_back(name);
    }
    put_names(EX_ELEM_BLOCK, bnames);
    {
      std::vector<int> map(ne);
      for (int p = 0; p < ne; ++p) map[p] = order[p] + 1;
      if (ne > 0) detail::exodus_check(ex_put_id_map(f.id, EX_ELEM_MAP, map.data()), _path, "element map");
    }
    // set `_id` (1-based) of `_entries` (1-based ids), with `_sides` for a side set
    auto put_set = [&](ex_entity_type _t, int _id, const std::vector<int>& _entries, const std::vector<int>* _sides,
                       const char* _what) {
      detail::exodus_check(ex_put_set_param(f.id, _t, _id, int64_t(_entries.size()), 0), _path, _what);
      if (!_entries.empty())
        detail::exodus_check(ex_put_set(f.id, _t, _id, _entries.data(), _sides ? _sides->data() : nullptr), _path, _what);
    };
    std::vector<std::string> names;
    for (std::size_t s = 0; s < _m.node_sets.size(); ++s) {
      std::vector<int> a;
      for (int v : _m.node_sets[s].nodes) a.push_back(v + 1);
      put_set(EX_NODE_SET, int(s) + 1, a, nullptr, "node set");
      names.push_back(_m.node_sets[s].name);
    }
    put_names(EX_NODE_SET, names);
    names.clear();
    for (std::size_t s = 0; s < _m.element_sets.size(); ++s) {
      std::vector<int> a;
      for (int c : _m.element_sets[s].cells) a.push_back(file_pos[c]);
      put_set(EX_ELEM_SET, int(s) + 1, a, nullptr, "element set");
      names.push_back(_m.element_sets[s].name);
    }
    put_names(EX_ELEM_SET, names);
    names.clear();
    for (std::size_t s = 0; s < _m.side_sets.size(); ++s) {
      std::vector<int> a, b;
      for (const auto& sd : _m.side_sets[s].sides) { a.push_back(file_pos[sd[0]]); b.push_back(detail::exodus_side_of_abaqus()[sd[1]]); }
      put_set(EX_SIDE_SET, int(s) + 1, a, &b, "side set");
      names.push_back(_m.side_sets[s].name);
    }
    put_names(EX_SIDE_SET, names);
    // variables, one time step
    std::vector<std::string> nodal, elem;
    std::vector<std::pair<const DataArray*, int>> nodal_src, elem_src;
    for (const auto& a : _m.point_data)
      for (int k = 0; k < a.n_components; ++k) {
        nodal.push_back(a.n_components == 1 ? a.name : a.name + "_" + std::to_string(k));
        nodal_src.emplace_back(&a, k);
      }
    for (const auto& a : _m.cell_data) {
      if (a.name == "gmsh:physical") continue;  // it is the blocks
      for (int k = 0; k < a.n_components; ++k) {
        elem.push_back(a.n_components == 1 ? a.name : a.name + "_" + std::to_string(k));
        elem_src.emplace_back(&a, k);
      }
    }
    if (!nodal.empty() || !elem.empty()) {
      const double t0 = 0.0;
      detail::exodus_check(ex_put_time(f.id, 1, &t0), _path, "time");
    }
    auto put_var_names = [&](ex_entity_type _t, const std::vector<std::string>& _names) {
      detail::exodus_check(ex_put_variable_param(f.id, _t, int(_names.size())), _path, "variables");
      detail::ExodusNames b(_names);
      detail::exodus_check(ex_put_variable_names(f.id, _t, int(_names.size()), b.ptr.data()), _path, "variable names");
    };
    if (!nodal.empty()) {
      put_var_names(EX_NODAL, nodal);
      std::vector<double> v(nn);
      for (std::size_t k = 0; k < nodal_src.size(); ++k) {
        const auto [a, comp] = nodal_src[k];
        for (int i = 0; i < nn; ++i) v[i] = a->values[std::size_t(i) * a->n_components + comp];
        detail::exodus_check(ex_put_var(f.id, 1, EX_NODAL, int(k) + 1, 1, nn, v.data()), _path, "nodal variable");
      }
    }
    if (!elem.empty()) {
      put_var_names(EX_ELEM_BLOCK, elem);
      // every variable on every block, declared before any value is written
      std::vector<int> truth(blocks.size() * elem.size(), 1);
      detail::exodus_check(ex_put_truth_table(f.id, EX_ELEM_BLOCK, int(blocks.size()), int(elem.size()), truth.data()), _path,
                           "truth table");
      std::vector<double> v;
      for (std::size_t k = 0; k < elem_src.size(); ++k) {
        const auto [a, comp] = elem_src[k];
        for (auto& [id, cells] : blocks) {
          v.clear();
          for (int c : cells) v.push_back(a->values[std::size_t(c) * a->n_components + comp]);
          detail::exodus_check(ex_put_var(f.id, 1, EX_ELEM_BLOCK, int(k) + 1, id, int64_t(v.size()), v.data()), _path, "element variable");
        }
      }
    }
    const int rc = ex_close(f.id);
    f.id = -1;
    if (rc < 0) throw IoError(_path, "write", "Exodus II library error on close");
  }
  // copy through the atomic writer
  detail::AtomicFile out(_path);
  out.buf() = detail::read_whole_file(tmp);
  out.commit();
#endif
}

}  // namespace hexcut
