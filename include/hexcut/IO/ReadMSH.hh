#pragma once
/// \file ReadMSH.hh
/// gmsh MSH reader: formats 2.2 and 4.1, ASCII and binary.
///
///   MeshData m = hexcut::read_msh("part.msh");
///
/// Keeps the 8-node hexahedra (gmsh type 5, whose node order is VTK's); points, lines, triangles
/// and quadrangles (boundary elements) are skipped; any other volume element is an error.
/// Points are ordered by node tag, cells by element tag. Cell data "gmsh:physical" and
/// "gmsh:geometrical" hold the physical and elementary (entity) tags; $NodeData/$ElementData
/// become point/cell data (integral if every value is an integer: MSH stores no type);
/// $PhysicalNames become MeshData::group_names. Quadrangles (type 3) of a physical surface that
/// lie on hex faces become a side set per physical tag, named by $PhysicalNames (else
/// "surface_TAG"); a quadrangle of a physical surface that is no hex's face is an error.
#include <hexcut/IO/IOCommon.hh>
#include <hexcut/IO/MeshData.hh>

#include <map>
#include <numeric>
#include <unordered_map>

namespace hexcut {
namespace detail {

struct MshElementType {
  int nodes;  ///< 0: unknown type
  int dim;
  const char* name;
};

inline MshElementType msh_element_type(long long _t) {
  switch (_t) {
    case 1: return {2, 1, "2-node line"};
    case 2: return {3, 2, "3-node triangle"};
    case 3: return {4, 2, "4-node quadrangle"};
    case 4: return {4, 3, "4-node tetrahedron"};
    case 5: return {8, 3, "8-node hexahedron"};
    case 6: return {6, 3, "6-node prism"};
    case 7: return {5, 3, "5-node pyramid"};
    case 8: return {3, 1, "3-node line"};
    case 9: return {6, 2, "6-node triangle"};
    case 10: return {9, 2, "9-node quadrangle"};
    case 11: return {10, 3, "10-node tetrahedron"};
    case 12: return {27, 3, "27-node hexahedron"};
    case 13: return {18, 3, "18-node prism"};
    case 14: return {14, 3, "14-node pyramid"};
    case 15: return {1, 0, "1-node point"};
    case 16: return {8, 2, "8-node quadrangle"};
    case 17: return {20, 3, "20-node hexahedron"};
    case 18: return {15, 3, "15-node prism"};
    case 19: return {13, 3, "13-node pyramid"};
    case 20: return {9, 2, "9-node triangle"};
    case 21: return {10, 2, "10-node triangle"};
    case 22: return {12, 2, "12-node triangle"};
    case 23: return {15, 2, "15-node triangle"};
    case 24: return {15, 2, "15-node triangle"};
    case 25: return {21, 2, "21-node triangle"};
    case 26: return {4, 1, "4-node line"};
    case 27: return {5, 1, "5-node line"};
    case 28: return {6, 1, "6-node line"};
    case 29: return {20, 3, "20-node tetrahedron"};
    case 30: return {35, 3, "35-node tetrahedron"};
    case 31: return {56, 3, "56-node tetrahedron"};
    case 92: return {64, 3, "64-node hexahedron"};
    case 93: return {125, 3, "125-node hexahedron"};
    default: return {0, -1, "unknown"};
  }
}

class MshReader {
public:
  MshReader(const std::string& _path, const std::string& _buf) : c_(_path, _buf) {}

  MeshData run() {
    if (c_.size() == 0) throw IoError(c_.path(), "line 1", "empty file");
    bool have_format = false;
    for (;;) {
      auto sec = c_.token();
      if (sec.empty()) break;
      const char* at = c_.token_pos();
      if (!have_format) {
        if (sec != "$MeshFormat")
          fail(at, "not a gmsh MSH file: expected $MeshFormat, got " + quote_text(sec));
        mesh_format(at);
        have_format = true;
        continue;
      }
      if (sec[0] != '$') fail(at, "expected a section such as $Nodes, got " + quote_text(sec));
      std::string name(sec.substr(1));
      if (name == "Nodes") version_ == 2 ? nodes2(at) : nodes4(at);
      else if (name == "Elements") version_ == 2 ? elements2(at) : elements4(at);
      else if (name == "Entities" && version_ == 4) entities(at);
      else if (name == "NodeData" || name == "ElementData") data(at, name == "NodeData");
      else if (name == "PhysicalNames") physical_names(at);
      else {
        skip_section(at, name);
        continue;
      }
      end_section(name);
    }
    if (!have_format) fail(c_.pos(), "not a gmsh MSH file: no $MeshFormat");
    return finish();
  }

private:
  struct Hex {
    long long tag;
    std::array<long long, 8> nodes;
    int phys, geo;
    size_t loc;
  };
  struct RawData {
    std::string name;
    int n_components;
    bool node;
    std::vector<long long> tags;
    std::vector<double> values;
    size_t loc;
  };

  Cursor c_;
  int version_ = 0;
  bool binary_ = false, swap_ = false;
  bool have_nodes_ = false, have_elements_ = false;
  std::vector<long long> node_tags_;
  std::vector<Vec3> node_xyz_;
  std::vector<size_t> node_loc_;
  std::vector<Hex> hexes_;
  std::vector<Hex> quads_;                             // quadrangles of physical surfaces
  std::map<long long, std::pair<size_t, size_t>> bad_;
  std::vector<GroupName> names_;  // type -> (count, location of the first)
  std::unordered_map<int, int> volume_phys_;           // v4 volume entity -> first physical tag
  std::unordered_map<int, int> surface_phys_;          // v4 surface entity -> first physical tag
  bool any_phys_ = false, any_geo_ = false;
  std::vector<RawData> data_;

  [[noreturn]] void fail(const char* _p, const std::string& _r) const { c_.fail(_p, _r); }

  // Values: ASCII tokens or binary (4-byte int, size_t of the declared data size, double).
  long long get_int(const std::string& _what) {
    if (!binary_) return c_.integer(_what);
    c_.need(4, _what);
    return c_.get<int32_t>(swap_);
  }
  long long get_size(const std::string& _what) {
    if (!binary_) return c_.integer(_what);
    c_.need(8, _what);
    const char* at = c_.pos();
    uint64_t v = c_.get<uint64_t>(swap_);
    if (v > uint64_t(std::numeric_limits<long long>::max())) fail(at, _what + " " + std::to_string(v) + " is out of range");
    return static_cast<long long>(v);
  }
  double get_real(const std::string& _what) {
    if (!binary_) return c_.real(_what);
    c_.need(8, _what);
    return c_.get<double>(swap_);
  }
  /// A count checked against the rest of the file before anything is allocated.
  size_t get_count(bool _size_t, const std::string& _what, double _ascii_bytes, double _binary_bytes) {
    const char* at = binary_ ? c_.pos() : nullptr;
    long long v = _size_t ? get_size(_what) : get_int(_what);
    if (!binary_) at = c_.token_pos();
    return c_.count(v, at, _what, binary_ ? _binary_bytes : _ascii_bytes);
  }
  const char* value_pos() const { return binary_ ? c_.pos() : nullptr; }

  void mesh_format(const char* _at) {
    c_.line();
    const char* lp = c_.pos();
    auto ver = c_.need_token("MSH version");
    long long file_type = c_.integer("MSH file type");
    long long data_size = c_.integer("MSH data size");
    if (ver == "2" || ver == "2.0" || ver == "2.1" || ver == "2.2") version_ = 2;
    else if (ver == "4.1") version_ = 4;
    else if (ver == "4" || ver == "4.0")
      fail(lp, "MSH version 4.0 not supported; save as MSH 4.1 or 2.2");
    else fail(lp, "MSH version " + quote_text(ver) + " not supported (hexcut reads 2.2 and 4.1)");
    if (file_type != 0 && file_type != 1) fail(lp, "MSH file type " + std::to_string(file_type) + " is neither 0 (ASCII) nor 1 (binary)");
    if (data_size != 8) fail(lp, "MSH data size " + std::to_string(data_size) + " not supported (expected 8)");
    c_.end_line();
    if (file_type == 1) {
      binary_ = true;
      c_.set_binary_locations(true);
      c_.need(4, "the binary MSH endianness marker");
      const char* at = c_.pos();
      int32_t one = c_.get<int32_t>(false);
      if (one == 1) swap_ = false;
      else {
        c_.set_pos(at);
        if (c_.get<int32_t>(true) != 1) fail(at, "bad binary MSH endianness marker (expected the integer 1)");
        swap_ = true;
      }
    }
    end_section("MeshFormat");
    (void)_at;
  }

  void end_section(const std::string& _name) {
    auto t = c_.token();
    if (t != "$End" + _name)
      fail(t.empty() ? c_.pos() : c_.token_pos(),
           t.empty() ? "unexpected end of file, expected $End" + _name
                     : "expected $End" + _name + ", got " + quote_text(t));
  }
  void skip_section(const char* _at, const std::string& _name) {
    const std::string end = "$End" + _name;
    const char* p = c_.pos();
    const char* e = c_.at(c_.size());
    const char* f = std::search(p, e, end.begin(), end.end());
    if (f == e) fail(_at, "section $" + _name + " has no " + end);
    c_.set_pos(f + end.size());
  }

  // "n", then n lines "dim tag \"name\"": ASCII even in binary files.
  void physical_names(const char* _at) {
    (void)_at;
    const size_t n = c_.read_count("physical name count", 6.0);
    for (size_t i = 0; i < n; ++i) {
      GroupName g;
      const long long dim = c_.integer("physical dimension"), tag = c_.integer("physical tag");
      if (dim < 0 || dim > 3) c_.fail(c_.token_pos(), "physical dimension " + std::to_string(dim) + " is not 0 to 3");
      if (tag < 1 || tag > 2147483647) c_.fail(c_.token_pos(), "physical tag " + std::to_string(tag) + " is out of range");
      g.dim = int(dim);
      g.tag = int(tag);
      c_.skip_ws();
      const std::string_view rest = c_.line();
      if (rest.size() < 2 || rest.front() != '"' || rest.back() != '"')
        c_.fail(c_.token_pos(), "physical name must be a quoted string on its line, got " + quote_text(rest));
      g.name = std::string(rest.substr(1, rest.size() - 2));
      names_.push_back(std::move(g));
    }
  }

  void add_node(long long _tag, const Vec3& _x, const char* _at) {
    check_finite_point(c_, _at, _x, node_xyz_.size());
    node_tags_.push_back(_tag);
    node_xyz_.push_back(_x);
    node_loc_.push_back(c_.offset(_at));
  }

  void nodes2(const char* _at) {
    if (have_nodes_) fail(_at, "second $Nodes section");
    have_nodes_ = true;
    c_.end_line();
    size_t n = c_.read_count("node count", binary_ ? 28.0 : 8.0);
    if (binary_) {
      c_.end_line();
      c_.need(n * 28, "$Nodes data");
    }
    reserve_nodes(n);
    for (size_t i = 0; i < n; ++i) {
      const char* at = value_pos();
      long long tag = get_int("node tag");
      if (!binary_) at = c_.token_pos();
      Vec3 x;
      for (int k = 0; k < 3; ++k) x[k] = get_real("node coordinate");
      add_node(tag, x, at);
    }
  }
  void reserve_nodes(size_t _n) {
    node_tags_.reserve(node_tags_.size() + _n);
    node_xyz_.reserve(node_xyz_.size() + _n);
    node_loc_.reserve(node_loc_.size() + _n);
  }

  void nodes4(const char* _at) {
    if (have_nodes_) fail(_at, "second $Nodes section");
    have_nodes_ = true;
    c_.end_line();
    size_t nblocks = get_count(true, "node block count", 8.0, 20.0);
    size_t nnodes = get_count(true, "node count", 8.0, 32.0);
    get_size("minimum node tag");
    get_size("maximum node tag");
    reserve_nodes(nnodes);
    size_t total = 0;
    for (size_t b = 0; b < nblocks; ++b) {
      const char* bat = value_pos();
      long long dim = get_int("entity dimension");
      if (!binary_) bat = c_.token_pos();
      get_int("entity tag");
      long long param = get_int("parametric flag");
      size_t n = get_count(true, "node count of block", 8.0, 32.0);
      if (dim < 0 || dim > 3) fail(bat, "entity dimension " + std::to_string(dim) + " not in 0..3");
      if (param != 0 && param != 1) fail(bat, "parametric flag " + std::to_string(param) + " is neither 0 nor 1");
      total += n;
      if (total > nnodes) fail(bat, "node blocks hold more than the " + std::to_string(nnodes) + " nodes announced");
      const int ncoord = 3 + (param ? int(dim) : 0);
      if (binary_) c_.need(n * (8 + 8 * size_t(ncoord)), "$Nodes data");
      size_t first = node_tags_.size();
      for (size_t i = 0; i < n; ++i) {
        const char* at = value_pos();
        node_tags_.push_back(get_size("node tag"));
        node_loc_.push_back(c_.offset(binary_ ? at : c_.token_pos()));
      }
      for (size_t i = 0; i < n; ++i) {
        const char* at = value_pos();
        Vec3 x;
        for (int k = 0; k < ncoord; ++k) {
          double v = get_real("node coordinate");
          if (k < 3) x[k] = v;
          if (k == 0 && !binary_) at = c_.token_pos();
        }
        check_finite_point(c_, at, x, first + i);
        node_xyz_.push_back(x);
      }
    }
    if (total != nnodes) fail(_at, "$Nodes announces " + std::to_string(nnodes) + " nodes, its blocks hold " + std::to_string(total));
  }

  void entities(const char* _at) {
    c_.end_line();
    size_t n[4];
    for (int d = 0; d < 4; ++d) n[d] = get_count(true, "entity count", 10.0, 36.0);
    for (int d = 0; d < 4; ++d) {
      for (size_t i = 0; i < n[d]; ++i) {
        long long tag = get_int("entity tag");
        for (int k = 0; k < (d == 0 ? 3 : 6); ++k) get_real("entity bounding box");
        size_t nphys = get_count(true, "physical tag count", 2.0, 4.0);
        int first = 0;
        for (size_t k = 0; k < nphys; ++k) {
          long long p = get_int("physical tag");
          if (k == 0) first = int(p);
        }
        if (d > 0) {
          size_t nb = get_count(true, "bounding entity count", 2.0, 4.0);
          for (size_t k = 0; k < nb; ++k) get_int("bounding entity tag");
        }
        if (d == 3) {
          volume_phys_[int(tag)] = first;
          if (nphys > 0) any_phys_ = true;
        }
        if (d == 2 && nphys > 0) surface_phys_[int(tag)] = first;
      }
    }
    (void)_at;
  }

  void element(long long _type, long long _tag, int _phys, int _geo, const char* _at) {
    auto et = msh_element_type(_type);
    Hex h;
    h.tag = _tag;
    h.phys = _phys;
    h.geo = _geo;
    h.loc = c_.offset(_at);
    for (int k = 0; k < et.nodes; ++k) {
      long long v = binary_ && version_ == 4 ? get_size("element node tag") : get_int("element node tag");
      if (k < 8) h.nodes[size_t(k)] = v;
    }
    if (_type == 5) hexes_.push_back(h);
    else if (_type == 3 && _phys != 0) quads_.push_back(h);
    else if (et.dim != 0 && et.dim != 1 && et.dim != 2) note_bad(_type, _at, 1);
  }
  void note_bad(long long _type, const char* _at, size_t _n) {
    auto& b = bad_[_type];
    if (b.first == 0) b.second = c_.offset(_at);
    b.first += _n;
  }

  void elements2(const char* _at) {
    if (have_elements_) fail(_at, "second $Elements section");
    have_elements_ = true;
    c_.end_line();
    size_t n = c_.read_count("element count", 8.0);
    if (binary_) c_.end_line();
    hexes_.reserve(std::min(n, c_.remaining() / 16));
    size_t done = 0;
    while (done < n) {
      if (binary_) {
        // Binary 2.2: blocks of (type, count, tag count), then count x (tag, tags, nodes).
        const char* bat = c_.pos();
        long long type = get_int("element type");
        long long cnt = get_int("element count");
        long long ntags = get_int("element tag count");
        auto et = msh_element_type(type);
        if (et.nodes == 0) fail(bat, "unknown gmsh element type " + std::to_string(type));
        if (ntags < 0 || ntags > 1000) fail(bat, "bad element tag count " + std::to_string(ntags));
        size_t k = c_.count(cnt, bat, "element count", 4.0 * double(1 + ntags + et.nodes));
        if (k > n - done) fail(bat, "element blocks hold more than the " + std::to_string(n) + " elements announced");
        for (size_t i = 0; i < k; ++i) {
          const char* at = c_.pos();
          long long tag = get_int("element tag");
          int phys = 0, geo = 0;
          for (long long t = 0; t < ntags; ++t) {
            long long v = get_int("element tag");
            if (t == 0) phys = int(v);
            if (t == 1) geo = int(v);
          }
          element(type, tag, phys, geo, at);
        }
        if (ntags >= 1) any_phys_ = true;
        if (ntags >= 2) any_geo_ = true;
        done += k;
        continue;
      }
      long long tag = c_.integer("element tag");
      const char* at = c_.token_pos();
      long long type = c_.integer("element type");
      long long ntags = c_.integer("element tag count");
      if (ntags < 0 || ntags > 1000) fail(at, "bad element tag count " + std::to_string(ntags));
      int phys = 0, geo = 0;
      for (long long t = 0; t < ntags; ++t) {
        long long v = c_.integer("element tag");
        if (t == 0) phys = int(v);
        if (t == 1) geo = int(v);
      }
      if (ntags >= 1) any_phys_ = true;
      if (ntags >= 2) any_geo_ = true;
      if (msh_element_type(type).nodes == 0) {
        c_.line();  // unknown type: its nodes are the rest of the line
        note_bad(type, at, 1);
      } else element(type, tag, phys, geo, at);
      ++done;
    }
  }

  void elements4(const char* _at) {
    if (have_elements_) fail(_at, "second $Elements section");
    have_elements_ = true;
    c_.end_line();
    size_t nblocks = get_count(true, "element block count", 8.0, 20.0);
    size_t nelem = get_count(true, "element count", 4.0, 16.0);
    get_size("minimum element tag");
    get_size("maximum element tag");
    hexes_.reserve(std::min(nelem, c_.remaining() / 16));
    size_t total = 0;
    any_geo_ = true;
    for (size_t b = 0; b < nblocks; ++b) {
      const char* bat = value_pos();
      long long dim = get_int("entity dimension");
      if (!binary_) bat = c_.token_pos();
      long long etag = get_int("entity tag");
      long long type = get_int("element type");
      auto et = msh_element_type(type);
      size_t n = get_count(true, "element count of block", 4.0, 8.0 * (1 + et.nodes));
      total += n;
      if (total > nelem) fail(bat, "element blocks hold more than the " + std::to_string(nelem) + " elements announced");
      if (dim < 0 || dim > 3) fail(bat, "entity dimension " + std::to_string(dim) + " not in 0..3");
      if (et.nodes == 0) {
        if (binary_) fail(bat, "unknown gmsh element type " + std::to_string(type));
        c_.end_line();
        for (size_t i = 0; i < n; ++i) c_.line();  // one element per line in ASCII
        if (dim == 3) note_bad(type, bat, n);
        continue;
      }
      if (binary_) c_.need(n * 8 * size_t(1 + et.nodes), "$Elements data");
      const auto& phys_of = dim == 3 ? volume_phys_ : surface_phys_;
      auto it = phys_of.find(int(etag));
      int phys = (dim == 3 || dim == 2) && it != phys_of.end() ? it->second : 0;
      for (size_t i = 0; i < n; ++i) {
        const char* at = value_pos();
        long long tag = get_size("element tag");
        if (!binary_) at = c_.token_pos();
        element(type, tag, phys, int(etag), at);
      }
    }
    if (total != nelem) fail(_at, "$Elements announces " + std::to_string(nelem) + " elements, its blocks hold " + std::to_string(total));
  }

  std::string quoted_string() {
    c_.skip_ws();
    const char* s = c_.pos();
    if (c_.remaining() == 0 || *s != '"') {
      auto t = c_.token();
      return std::string(t);  // gmsh itself writes quotes, but be lenient
    }
    const char* p = s + 1;
    const char* e = c_.at(c_.size());
    while (p < e && *p != '"' && *p != '\n') ++p;
    if (p == e || *p != '"') fail(s, "unterminated string");
    c_.set_pos(p + 1);
    return std::string(s + 1, p);
  }

  void data(const char* _at, bool _node) {
    c_.end_line();
    RawData d;
    d.node = _node;
    d.loc = c_.offset(_at);
    // String, real and integer tags are ASCII even in binary files.
    long long ns = c_.integer("string tag count");
    if (ns < 0 || ns > 100) fail(c_.token_pos(), "bad string tag count " + std::to_string(ns));
    for (long long i = 0; i < ns; ++i) {
      std::string s = quoted_string();
      if (i == 0) d.name = s;
    }
    long long nr = c_.integer("real tag count");
    if (nr < 0 || nr > 100) fail(c_.token_pos(), "bad real tag count " + std::to_string(nr));
    for (long long i = 0; i < nr; ++i) c_.real("real tag");
    long long ni = c_.integer("integer tag count");
    const char* ip = c_.token_pos();
    if (ni < 3 || ni > 100) fail(ip, "integer tag count " + std::to_string(ni) + ": expected at least 3 (step, components, count)");
    long long itag[3] = {0, 0, 0};
    for (long long i = 0; i < ni; ++i) {
      long long v = c_.integer("integer tag");
      if (i < 3) itag[i] = v;
    }
    if (itag[1] < 1 || itag[1] > 1000) fail(ip, "bad component count " + std::to_string(itag[1]));
    d.n_components = int(itag[1]);
    size_t n = c_.count(itag[2], ip, "data entry count", binary_ ? 4.0 + 8.0 * double(itag[1]) : 2.0 * double(1 + itag[1]));
    if (binary_) c_.end_line();
    d.tags.reserve(n);
    d.values.reserve(n * size_t(d.n_components));
    for (size_t i = 0; i < n; ++i) {
      d.tags.push_back(get_int(_node ? "node tag" : "element tag"));
      for (int k = 0; k < d.n_components; ++k) d.values.push_back(get_real("data value"));
    }
    data_.push_back(std::move(d));
  }

  std::string where_offset(size_t _off) const { return c_.where(c_.at(_off)); }

  /// The quadrangles of physical surfaces as side sets: each must be a face of a hex (the first
  /// one found, for a face between two hexes), in Abaqus's face order (MeshData.hh).
  template <class NodeIndex>
  void surface_groups(MeshData& _m, NodeIndex&& _node_index) {
    if (quads_.empty()) return;
    const auto& face = hex_side_nodes();
    auto key = [](std::array<int, 4> _k) { std::sort(_k.begin(), _k.end()); return _k; };
    std::map<std::array<int, 4>, std::array<int, 2>> side_of;
    for (std::size_t c = 0; c < _m.hexes.size(); ++c)
      for (int f = 0; f < 6; ++f) {
        std::array<int, 4> k;
        for (int i = 0; i < 4; ++i) k[size_t(i)] = _m.hexes[c][size_t(face[size_t(f)][size_t(i)])];
        side_of.emplace(key(k), std::array<int, 2>{int(c), f});
      }
    std::map<int, SideSet> by_tag;
    for (const Hex& q : quads_) {
      std::array<int, 4> k;
      for (int i = 0; i < 4; ++i) {
        const long long idx = _node_index(q.nodes[size_t(i)]);
        if (idx < 0)
          throw IoError(c_.path(), where_offset(q.loc), "element " + std::to_string(q.tag) + " references node tag " +
                                                           std::to_string(q.nodes[size_t(i)]) + ", which is not in $Nodes");
        k[size_t(i)] = int(idx);
      }
      auto it = side_of.find(key(k));
      if (it == side_of.end())
        throw IoError(c_.path(), where_offset(q.loc), "quadrangle " + std::to_string(q.tag) + " of physical surface " +
                                                         std::to_string(q.phys) + " is not a face of any hexahedron");
      by_tag[q.phys].sides.push_back(it->second);
    }
    for (auto& [tag, set] : by_tag) {
      set.name = "surface_" + std::to_string(tag);
      for (const GroupName& g : names_)
        if (g.dim == 2 && g.tag == tag) set.name = g.name;
      std::sort(set.sides.begin(), set.sides.end());
      set.sides.erase(std::unique(set.sides.begin(), set.sides.end()), set.sides.end());
      _m.side_sets.push_back(std::move(set));
    }
  }

  MeshData finish() {
    const std::string& path = c_.path();
    if (!have_nodes_) fail(c_.pos(), "no $Nodes section");
    if (!have_elements_) fail(c_.pos(), "no $Elements section");
    if (!bad_.empty()) {
      std::string msg;
      size_t first = std::numeric_limits<size_t>::max();
      for (const auto& [t, b] : bad_) {
        if (!msg.empty()) msg += ", ";
        msg += plural(b.first, "element") + " of gmsh type " + std::to_string(t) + " (" +
               msh_element_type(t).name + ")";
        first = std::min(first, b.second);
      }
      throw IoError(path, where_offset(first), msg + "; hexcut needs hexahedra (gmsh type 5)");
    }
    MeshData m;
    // Points in node tag order.
    const size_t nn = node_tags_.size();
    std::vector<size_t> order(nn);
    std::iota(order.begin(), order.end(), size_t(0));
    bool sorted = std::is_sorted(node_tags_.begin(), node_tags_.end());
    if (!sorted)
      std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return node_tags_[a] < node_tags_[b]; });
    m.points.resize(nn);
    std::vector<long long> tags(nn);
    for (size_t r = 0; r < nn; ++r) {
      m.points[r] = node_xyz_[order[r]];
      tags[r] = node_tags_[order[r]];
      if (r > 0 && tags[r] == tags[r - 1])
        throw IoError(path, where_offset(node_loc_[order[r]]), "node tag " + std::to_string(tags[r]) + " appears twice");
    }
    auto node_index = [&](long long _tag) -> long long {
      auto it = std::lower_bound(tags.begin(), tags.end(), _tag);
      return it != tags.end() && *it == _tag ? it - tags.begin() : -1;
    };
    // Cells in element tag order.
    if (!std::is_sorted(hexes_.begin(), hexes_.end(), [](const Hex& a, const Hex& b) { return a.tag < b.tag; }))
      std::stable_sort(hexes_.begin(), hexes_.end(), [](const Hex& a, const Hex& b) { return a.tag < b.tag; });
    const size_t nc = hexes_.size();
    m.hexes.resize(nc);
    DataArray phys{"gmsh:physical", 1, true, {}}, geo{"gmsh:geometrical", 1, true, {}};
    for (size_t i = 0; i < nc; ++i) {
      const Hex& h = hexes_[i];
      if (i > 0 && h.tag == hexes_[i - 1].tag)
        throw IoError(path, where_offset(h.loc), "element tag " + std::to_string(h.tag) + " appears twice");
      for (int k = 0; k < 8; ++k) {
        long long idx = node_index(h.nodes[size_t(k)]);
        if (idx < 0)
          throw IoError(path, where_offset(h.loc),
                        "element " + std::to_string(h.tag) + " references node tag " +
                            std::to_string(h.nodes[size_t(k)]) + ", which is not in $Nodes");
        m.hexes[i][size_t(k)] = int(idx);
      }
      phys.values.push_back(h.phys);
      geo.values.push_back(h.geo);
    }
    check_hexes(path, m, [&](size_t _c) { return where_offset(hexes_[_c].loc); });
    surface_groups(m, node_index);
    if (any_phys_) m.cell_data.push_back(std::move(phys));
    if (any_geo_) m.cell_data.push_back(std::move(geo));
    m.group_names = std::move(names_);
    // A data block may name few entities, and becomes an array over all of them: all such
    // arrays together may hold at most as many values as the file has bytes (a million
    // besides), so a file of many small blocks cannot ask for memory it does not hold.
    const size_t max_values = c_.size() + (size_t(1) << 20);
    size_t n_values = 0;
    for (auto& d : data_) {
      DataArray a;
      a.name = d.name;
      a.n_components = d.n_components;
      const size_t nent = d.node ? nn : nc;
      n_values += nent * size_t(d.n_components);
      if (n_values > max_values)
        throw IoError(path, where_offset(d.loc), std::string(d.node ? "$NodeData " : "$ElementData ") + quote_text(d.name) +
                                                     ": the data blocks spread over " + std::to_string(n_values) +
                                                     " values, more than the file's " + std::to_string(c_.size()) + " bytes can hold");
      a.values.assign(nent * size_t(d.n_components), 0.0);
      for (size_t i = 0; i < d.tags.size(); ++i) {
        long long idx = -1;
        if (d.node) {
          idx = node_index(d.tags[i]);
          if (idx < 0)
            throw IoError(path, where_offset(d.loc), "$NodeData " + quote_text(d.name) + " references node tag " +
                                                         std::to_string(d.tags[i]) + ", which is not in $Nodes");
        } else {
          auto it = std::lower_bound(hexes_.begin(), hexes_.end(), d.tags[i],
                                     [](const Hex& h, long long t) { return h.tag < t; });
          if (it == hexes_.end() || it->tag != d.tags[i]) continue;  // e.g. a skipped boundary element
          idx = it - hexes_.begin();
        }
        std::copy_n(d.values.begin() + std::ptrdiff_t(i * size_t(d.n_components)), d.n_components,
                    a.values.begin() + std::ptrdiff_t(size_t(idx) * size_t(d.n_components)));
      }
      a.integral = all_integers(a.values, 9.0e15);
      auto& dst = d.node ? m.point_data : m.cell_data;
      auto same = std::find_if(dst.begin(), dst.end(), [&](const DataArray& x) { return x.name == a.name; });
      if (same != dst.end()) *same = std::move(a);  // a later time step replaces an earlier one
      else dst.push_back(std::move(a));
    }
    return m;
  }
};

} // namespace detail

/// Parses a gmsh MSH 2.2 or 4.1 file (ASCII or binary) of hexahedra held in memory; `_name`
/// names it in errors. Throws IoError on any problem (the fuzz targets call this one).
inline MeshData read_msh_data(const std::string& _name, const std::string& _buf) {
  detail::MshReader r(_name, _buf);
  return r.run();
}

/// Reads a gmsh MSH 2.2 or 4.1 file (ASCII or binary) of hexahedra. Throws IoError on any problem.
inline MeshData read_msh(const std::string& _path) { return read_msh_data(_path, detail::read_whole_file(_path)); }

} // namespace hexcut
