#pragma once
/// \file Exodus.hh
/// Exodus II reader and writer (.exo, .e), through Debian's libexodusii (the C API on NetCDF).
/// Built only when CMake finds the library (target hexcut::exodus defines HEXCUT_WITH_EXODUS);
/// without it both functions throw an IoError saying so, so callers need no #ifdef.
///
/// Mapping (MeshData <-> Exodus):
///  - element blocks <-> the volume tags, cell array "gmsh:physical" (one block per tag, ids
///    ascending; no tags: one block 1), named by the dim-3 group names ("block_ID" otherwise);
///    the elements are written block by block, and the element id map keeps the input order,
///    which the reader restores;
///  - node sets, side sets (hex sides: MeshData's S1..S6 become Exodus's side numbers) and
///    element sets, with their names;
///  - point and cell data arrays <-> nodal and element variables at one time step (t = 0); a
///    k-component array becomes k variables NAME_0 .. NAME_k-1, read back as such.
///
///   hexcut::write_exodus("part.exo", mesh_data);
#include <hexcut/IO/IOCommon.hh>
#include <hexcut/IO/MeshData.hh>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <numeric>
#include <string>
#include <vector>

#if defined(HEXCUT_WITH_EXODUS)
#include <exodusII.h>
#include <netcdf.h>
#endif

namespace hexcut {
namespace detail {

/// Exodus side number (1-based) of each MeshData hex side S1..S6 (hex_side_nodes()).
/// Exodus HEX8 sides: 1 = nodes 0154, 2 = 1265, 3 = 2376, 4 = 0473, 5 = 0321, 6 = 4567.
inline const std::array<int, 6>& exodus_side_of_abaqus() {
  static const std::array<int, 6> s = {5, 6, 1, 2, 3, 4};
  return s;
}

#if defined(HEXCUT_WITH_EXODUS)
/// An open Exodus file, closed on every path out.
struct ExodusFile {
  int id = -1;
  ~ExodusFile() { if (id >= 0) ex_close(id); }
};

/// Names pass to and from the library as char*[]: here, rows of one fixed width in one block,
/// NUL-filled, each row's pointer in `ptr` (rows hold up to MAX_STR_LENGTH characters).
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

/// A classic NetCDF file (the Exodus default) cut short still opens, and its missing data reads
/// as fill values. So the header is read (CDF-1, -2 and -5: magic, record count, dimensions,
/// attributes, then each variable's size and offset) and the file must reach the end of every
/// fixed-size variable and of the last record (unpadded: the format may leave the padding off at
/// the very end). NetCDF-4 files are HDF5, which checks itself.
inline void exodus_check_length(const std::string& _path) {
  std::FILE* f = std::fopen(_path.c_str(), "rb");
  if (!f) return;
  struct Close { std::FILE* f; ~Close() { std::fclose(f); } } close_f{f};
  bool ok = true;
  auto get = [&](int _n) {  // big-endian unsigned of _n bytes
    unsigned long long v = 0;
    for (int i = 0; i < _n; ++i) {
      const int c = std::fgetc(f);
      if (c == EOF) { ok = false; return 0ULL; }
      v = (v << 8) | unsigned(c);
    }
    return v;
  };
  auto skip = [&](unsigned long long _n) {
    if (!ok || _n > (1ULL << 40) || std::fseek(f, long(_n), SEEK_CUR) != 0) ok = false;
  };
  char magic[3] = {0, 0, 0};
  if (std::fread(magic, 1, 3, f) != 3 || magic[0] != 'C' || magic[1] != 'D' || magic[2] != 'F') return;
  const int version = int(get(1));
  if (version != 1 && version != 2 && version != 5) return;
  const int nb = version == 5 ? 8 : 4;  // size of counts
  const unsigned long long numrecs = get(nb);
  if (numrecs == (version == 5 ? ~0ULL : 0xFFFFFFFFULL)) return;  // streaming: no count
  auto type_size = [](unsigned long long _t) -> unsigned long long {
    switch (_t) {
      case 1: case 2: case 7: return 1;
      case 3: case 8: return 2;
      case 4: case 5: case 9: return 4;
      case 6: case 10: case 11: return 8;
      default: return 0;
    }
  };
  auto name = [&] { skip((get(nb) + 3) / 4 * 4); };
  auto atts = [&] {
    const unsigned long long tag = get(4), n = get(nb);
    if (tag == 0) return;
    for (unsigned long long i = 0; i < n && ok; ++i) {
      name();
      const unsigned long long t = type_size(get(4)), cnt = get(nb);
      if (t == 0) { ok = false; return; }
      skip((t * cnt + 3) / 4 * 4);
    }
  };
  // dimensions: which is the record dimension (length 0)
  std::vector<unsigned long long> dim_len;
  {
    const unsigned long long tag = get(4), n = get(nb);
    if (tag != 0)
      for (unsigned long long i = 0; i < n && ok && i < 100000; ++i) { name(); dim_len.push_back(get(nb)); }
  }
  atts();
  unsigned long long need = 0, rec_size = 0, rec_last = ~0ULL, rec_last_bytes = 0;
  {
    const unsigned long long tag = get(4), n = get(nb);
    if (tag != 0)
      for (unsigned long long i = 0; i < n && ok && i < 1000000; ++i) {
        name();
        const unsigned long long nd = get(nb);
        bool rec = false;
        unsigned long long count = 1;  // values per variable (per record)
        for (unsigned long long d = 0; d < nd && ok && d < 1024; ++d) {
          const unsigned long long id = get(nb);
          const unsigned long long len = id < dim_len.size() ? dim_len[id] : 0;
          if (d == 0 && len == 0) rec = true;
          else count *= len;
        }
        atts();
        const unsigned long long t = type_size(get(4));
        const unsigned long long vsize = get(nb), begin = get(version == 1 ? 4 : 8);
        const unsigned long long bytes = t * count;  // unpadded: the file may end right after it
        if (rec) {
          rec_size += vsize;
          if (rec_last == ~0ULL || begin > rec_last) { rec_last = begin; rec_last_bytes = bytes; }
        } else {
          need = std::max(need, begin + bytes);
        }
      }
  }
  if (!ok) return;  // a header the library opened but we cannot walk: leave it to the library
  if (rec_last != ~0ULL && numrecs > 0) need = std::max(need, rec_last + (numrecs - 1) * rec_size + rec_last_bytes);
  std::error_code ec;
  const auto have = std::filesystem::file_size(_path, ec);
  if (!ec && have < need)
    throw IoError(_path, "byte " + std::to_string(have), "truncated: the header declares " + std::to_string(need) + " bytes");
}
#endif

}  // namespace detail

/// True when this build reads and writes Exodus II.
constexpr bool exodus_available() {
#if defined(HEXCUT_WITH_EXODUS)
  return true;
#else
  return false;
#endif
}

/// Reads an Exodus II file of HEX8 element blocks. Throws IoError on any problem.
inline MeshData read_exodus(const std::string& _path) {
#if !defined(HEXCUT_WITH_EXODUS)
  throw IoError(_path, "format", "Exodus II support was not built (install libexodusii-dev and rebuild)");
#else
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(_path, ec)) throw IoError(_path, "open", "cannot open file: no such file");
  if (!fs::is_regular_file(_path, ec)) throw IoError(_path, "open", "cannot open file: not a regular file");
  ex_opts(0);  // no messages, no abort: errors come back as return codes
  int cpu = sizeof(double), io = 0;
  float version = 0;
  detail::ExodusFile f;
  f.id = ex_open(_path.c_str(), EX_READ, &cpu, &io, &version);
  if (f.id < 0) throw IoError(_path, "open", "not an Exodus II file (or truncated)");
  detail::exodus_check_length(_path);
  ex_init_params ip{};
  detail::exodus_check(ex_get_init_ext(f.id, &ip), _path, "header");
  if (ip.num_dim != 3) throw IoError(_path, "header", std::to_string(ip.num_dim) + "-D mesh; only 3-D hex meshes are read");
  if (ip.num_nodes < 0 || ip.num_elem < 0 || ip.num_nodes > (1LL << 31) - 1 || ip.num_elem > (1LL << 31) - 1)
    throw IoError(_path, "header", "absurd node or element count");
  MeshData m;
  const int nn = int(ip.num_nodes), ne = int(ip.num_elem);
  std::vector<double> x(nn), y(nn), z(nn);
  detail::exodus_check(ex_get_coord(f.id, x.data(), y.data(), z.data()), _path, "coordinates");
  m.points.resize(nn);
  for (int i = 0; i < nn; ++i) {
    m.points[i] = Vec3(x[i], y[i], z[i]);
    if (!m.points[i].allFinite()) throw IoError(_path, "node " + std::to_string(i + 1), "non-finite coordinate");
  }
  auto names_of = [&](ex_entity_type _t, int _n) {
    detail::ExodusNames b{std::size_t(std::max(_n, 0))};
    if (_n > 0 && ex_get_names(f.id, _t, b.ptr.data()) < 0) return std::vector<std::string>(std::size_t(_n));
    return b.strings();
  };
  // blocks, in file order
  std::vector<int> block_ids(std::max<int64_t>(ip.num_elem_blk, 0));
  if (!block_ids.empty()) detail::exodus_check(ex_get_ids(f.id, EX_ELEM_BLOCK, block_ids.data()), _path, "block ids");
  const auto block_names = names_of(EX_ELEM_BLOCK, int(block_ids.size()));
  std::vector<int> tag;
  std::vector<std::pair<int, int>> block_range;  // first element, count
  for (std::size_t b = 0; b < block_ids.size(); ++b) {
    char type[MAX_STR_LENGTH + 1] = {0};
    int n = 0, npe = 0, ned = 0, nfa = 0, nat = 0;
    detail::exodus_check(ex_get_block(f.id, EX_ELEM_BLOCK, block_ids[b], type, &n, &npe, &ned, &nfa, &nat), _path, "block");
    std::string t(type);
    for (char& c : t) c = char(std::toupper(static_cast<unsigned char>(c)));
    const std::string where = "block " + std::to_string(block_ids[b]);
    if (n > 0 && (t.rfind("HEX", 0) != 0 || npe != 8))
      throw IoError(_path, where, "element type '" + std::string(type) + "' with " + std::to_string(npe) + " nodes; only 8-node hexahedra are read");
    if (n < 0 || std::size_t(n) + m.hexes.size() > std::size_t(ne)) throw IoError(_path, where, "more elements than the header says");
    std::vector<int> conn(std::size_t(n) * 8);
    if (n > 0) detail::exodus_check(ex_get_conn(f.id, EX_ELEM_BLOCK, block_ids[b], conn.data(), nullptr, nullptr), _path, "connectivity");
    block_range.emplace_back(int(m.hexes.size()), n);
    for (int e = 0; e < n; ++e) {
      std::array<int, 8> h;
      for (int k = 0; k < 8; ++k) {
        const int v = conn[std::size_t(e) * 8 + k];
        if (v < 1 || v > nn) throw IoError(_path, where + " element " + std::to_string(e + 1), "node " + std::to_string(v) + " out of range");
        h[k] = v - 1;
      }
      m.hexes.push_back(h);
      tag.push_back(block_ids[b]);
    }
    m.group_names.push_back({3, block_ids[b], block_names[b].empty() ? "block_" + std::to_string(block_ids[b]) : block_names[b]});
  }
  if (int(m.hexes.size()) != ne) throw IoError(_path, "blocks", "the blocks hold " + std::to_string(m.hexes.size()) + " elements, the header " + std::to_string(ne));
  // Cell order: the element id map, when it is a permutation of 1..ne (the writer stores the
  // input order there), else file order. file_of[i] = the file position of cell i.
  std::vector<int> file_of(ne);
  std::iota(file_of.begin(), file_of.end(), 0);
  {
    std::vector<int> map(ne);
    if (ne > 0 && ex_get_id_map(f.id, EX_ELEM_MAP, map.data()) >= 0) {
      std::vector<int> inv(ne, -1);
      bool perm = true;
      for (int p = 0; p < ne && perm; ++p) {
        const int c = map[p] - 1;
        if (c < 0 || c >= ne || inv[c] >= 0) perm = false;
        else inv[c] = p;
      }
      if (perm) file_of = inv;
    }
  }
  std::vector<int> cell_at(ne);  // file position -> cell
  for (int c = 0; c < ne; ++c) cell_at[file_of[c]] = c;
  {
    std::vector<std::array<int, 8>> hexes(ne);
    DataArray t{"gmsh:physical", 1, true, std::vector<double>(ne)};
    for (int c = 0; c < ne; ++c) { hexes[c] = m.hexes[file_of[c]]; t.values[c] = tag[file_of[c]]; }
    m.hexes.swap(hexes);
    if (!block_ids.empty()) m.cell_data.push_back(std::move(t));
  }
  // sets
  auto read_sets = [&](ex_entity_type _t, int64_t _n, const char* _kind, auto&& _add) {
    if (_n <= 0) return;
    std::vector<int> ids(_n);
    detail::exodus_check(ex_get_ids(f.id, _t, ids.data()), _path, _kind);
    const auto names = names_of(_t, int(_n));
    for (int64_t s = 0; s < _n; ++s) {
      int cnt = 0, ndf = 0;
      detail::exodus_check(ex_get_set_param(f.id, _t, ids[s], &cnt, &ndf), _path, _kind);
      if (cnt < 0 || cnt > std::max(nn, ne) * 6) throw IoError(_path, _kind, "absurd set size");
      std::vector<int> a(cnt), b(_t == EX_SIDE_SET ? cnt : 0);
      if (cnt > 0) detail::exodus_check(ex_get_set(f.id, _t, ids[s], a.data(), b.empty() ? nullptr : b.data()), _path, _kind);
      const std::string name = names[s].empty() ? std::string(_kind) + "_" + std::to_string(ids[s]) : names[s];
      _add(name, a, b);
    }
  };
  read_sets(EX_NODE_SET, ip.num_node_sets, "nodeset", [&](const std::string& n, const std::vector<int>& a, const std::vector<int>&) {
    NodeSet s{n, {}};
    for (int v : a) {
      if (v < 1 || v > nn) throw IoError(_path, "node set '" + n + "'", "node " + std::to_string(v) + " out of range");
      s.nodes.push_back(v - 1);
    }
    m.node_sets.push_back(std::move(s));
  });
  read_sets(EX_ELEM_SET, ip.num_elem_sets, "elemset", [&](const std::string& n, const std::vector<int>& a, const std::vector<int>&) {
    ElementSet s{n, {}};
    for (int e : a) {
      if (e < 1 || e > ne) throw IoError(_path, "element set '" + n + "'", "element " + std::to_string(e) + " out of range");
      s.cells.push_back(cell_at[e - 1]);
    }
    m.element_sets.push_back(std::move(s));
  });
  read_sets(EX_SIDE_SET, ip.num_side_sets, "sideset", [&](const std::string& n, const std::vector<int>& a, const std::vector<int>& b) {
    SideSet s{n, {}};
    const auto& ex = detail::exodus_side_of_abaqus();
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (a[i] < 1 || a[i] > ne) throw IoError(_path, "side set '" + n + "'", "element " + std::to_string(a[i]) + " out of range");
      const int side = int(std::find(ex.begin(), ex.end(), b[i]) - ex.begin());
      if (side >= 6) throw IoError(_path, "side set '" + n + "'", "side " + std::to_string(b[i]) + " of a hex (1-6 expected)");
      s.sides.push_back({cell_at[a[i] - 1], side});
    }
    m.side_sets.push_back(std::move(s));
  });
  // variables at the last time step
  auto var_names = [&](ex_entity_type _t, int _nv) {
    detail::ExodusNames b{std::size_t(_nv)};
    ex_get_variable_names(f.id, _t, _nv, b.ptr.data());
    return b.strings();
  };
  const int nt = int(ex_inquire_int(f.id, EX_INQ_TIME));
  if (nt > 0) {
    int nv = 0;
    if (ex_get_variable_param(f.id, EX_NODAL, &nv) >= 0 && nv > 0) {
      const auto names = var_names(EX_NODAL, nv);
      for (int k = 0; k < nv; ++k) {
        DataArray a{names[k].empty() ? "nodal_" + std::to_string(k + 1) : names[k], 1, false, std::vector<double>(nn)};
        detail::exodus_check(ex_get_var(f.id, nt, EX_NODAL, k + 1, 1, nn, a.values.data()), _path, "nodal variable");
        m.point_data.push_back(std::move(a));
      }
    }
    nv = 0;
    if (ex_get_variable_param(f.id, EX_ELEM_BLOCK, &nv) >= 0 && nv > 0) {
      const auto names = var_names(EX_ELEM_BLOCK, nv);
      for (int k = 0; k < nv; ++k) {
        DataArray a{names[k].empty() ? "element_" + std::to_string(k + 1) : names[k], 1, false, std::vector<double>(ne, 0.0)};
        std::vector<double> v;
        for (std::size_t b = 0; b < block_ids.size(); ++b) {
          const auto [first, n] = block_range[b];
          v.assign(n, 0.0);
          if (n > 0 && ex_get_var(f.id, nt, EX_ELEM_BLOCK, k + 1, block_ids[b], n, v.data()) >= 0)
            for (int e = 0; e < n; ++e) a.values[cell_at[first + e]] = v[e];
        }
        m.cell_data.push_back(std::move(a));
      }
    }
  }
  for (auto& a : m.point_data) a.integral = detail::all_integers(a.values, 9.0e15);
  for (auto& a : m.cell_data) a.integral = detail::all_integers(a.values, 9.0e15);
  detail::check_hexes(_path, m, [](size_t c) { return "element " + std::to_string(c + 1); });
  return m;
#endif
}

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

  // the library writes its own file: write it beside the target, then copy it through an
  // AtomicFile so a failed or interrupted write leaves nothing behind
  const std::string tmp = _path + ".exo-tmp-" + std::to_string(long(::getpid()));
  // (registered, so a signal mid-write removes it too)
  struct Remove {
    std::string p;
    int slot;
    ~Remove() { std::remove(p.c_str()); if (slot >= 0) detail::unregister_temp(slot); }
  } remove_tmp{tmp, detail::register_temp(tmp)};
  {
    ex_opts(0);
    int cpu = sizeof(double), io = sizeof(double);
    detail::ExodusFile f;
    f.id = ex_create(tmp.c_str(), EX_CLOBBER, &cpu, &io);
    if (f.id < 0) throw IoError(_path, "open", "cannot create the Exodus II file");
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
