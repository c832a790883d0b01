#pragma once
/// \file ReadVTK.hh
/// Legacy VTK reader: UNSTRUCTURED_GRID, ASCII or BINARY (big-endian), classic CELLS layout and
/// the VTK 5.1 OFFSETS/CONNECTIVITY layout, point and cell data arrays.
///
///   MeshData m = hexcut::read_vtk("part.vtk");
///
/// Only hexahedra (VTK type 12) are accepted. Every problem is an IoError naming the file, the
/// place ("line N" in ASCII files, "byte N" in binary ones) and what is wrong.
#include <hexcut/IO/IOCommon.hh>
#include <hexcut/IO/MeshData.hh>

#include <map>

namespace hexcut {

namespace detail {

/// A legacy VTK data type name.
struct VtkType {
  enum Kind { Bit, I8, U8, I16, U16, I32, U32, I64, U64, F32, F64, Invalid } kind = Invalid;
  int bytes = 0;
  bool integral() const { return kind != F32 && kind != F64; }
};

inline VtkType vtk_type(std::string_view _t) {
  struct Entry { const char* name; VtkType::Kind kind; int bytes; };
  // vtkIdType is 4 bytes: VTK's legacy writer stores id arrays as int.
  static const Entry table[] = {
      {"bit", VtkType::Bit, 0},          {"char", VtkType::I8, 1},
      {"signed_char", VtkType::I8, 1},   {"unsigned_char", VtkType::U8, 1},
      {"short", VtkType::I16, 2},        {"unsigned_short", VtkType::U16, 2},
      {"int", VtkType::I32, 4},          {"unsigned_int", VtkType::U32, 4},
      {"long", VtkType::I64, 8},         {"unsigned_long", VtkType::U64, 8},
      {"long_long", VtkType::I64, 8},    {"unsigned_long_long", VtkType::U64, 8},
      {"vtkIdType", VtkType::I32, 4},    {"vtktypeint8", VtkType::I8, 1},
      {"vtktypeuint8", VtkType::U8, 1},  {"vtktypeint16", VtkType::I16, 2},
      {"vtktypeuint16", VtkType::U16, 2}, {"vtktypeint32", VtkType::I32, 4},
      {"vtktypeuint32", VtkType::U32, 4}, {"vtktypeint64", VtkType::I64, 8},
      {"vtktypeuint64", VtkType::U64, 8}, {"float", VtkType::F32, 4},
      {"double", VtkType::F64, 8},       {"vtktypefloat32", VtkType::F32, 4},
      {"vtktypefloat64", VtkType::F64, 8}};
  for (const auto& e : table)
    if (iequals(_t, e.name)) return VtkType{e.kind, e.bytes};
  return VtkType{};
}

inline const char* vtk_cell_name(long long _t) {
  switch (_t) {
    case 1: return "vertex";
    case 2: return "poly_vertex";
    case 3: return "line";
    case 4: return "poly_line";
    case 5: return "triangle";
    case 6: return "triangle_strip";
    case 7: return "polygon";
    case 8: return "pixel";
    case 9: return "quad";
    case 10: return "tetra";
    case 11: return "voxel";
    case 12: return "hexahedron";
    case 13: return "wedge";
    case 14: return "pyramid";
    case 15: return "pentagonal_prism";
    case 16: return "hexagonal_prism";
    case 21: return "quadratic_edge";
    case 22: return "quadratic_triangle";
    case 23: return "quadratic_quad";
    case 24: return "quadratic_tetra";
    case 25: return "quadratic_hexahedron";
    case 26: return "quadratic_wedge";
    case 27: return "quadratic_pyramid";
    case 28: return "biquadratic_quad";
    case 29: return "triquadratic_hexahedron";
    case 42: return "polyhedron";
    default: return "unknown";
  }
}

/// VTK escapes blanks and other awkward bytes in names as %XX.
inline std::string vtk_decode_name(std::string_view _s) {
  std::string out;
  for (size_t i = 0; i < _s.size(); ++i) {
    auto hex = [](char c) {
      return c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10
                                             : c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1;
    };
    if (_s[i] == '%' && i + 2 < _s.size() && hex(_s[i + 1]) >= 0 && hex(_s[i + 2]) >= 0) {
      out += char(hex(_s[i + 1]) * 16 + hex(_s[i + 2]));
      i += 2;
    } else out += _s[i];
  }
  return out;
}

inline std::vector<std::string_view> split_words(std::string_view _line) {
  std::vector<std::string_view> w;
  size_t i = 0;
  while (i < _line.size()) {
    while (i < _line.size() && is_space(_line[i])) ++i;
    size_t s = i;
    while (i < _line.size() && !is_space(_line[i])) ++i;
    if (i > s) w.push_back(_line.substr(s, i - s));
  }
  return w;
}

class VtkReader {
public:
  VtkReader(const std::string& _path, const std::string& _buf) : c_(_path, _buf) {}

  MeshData run() {
    header();
    for (;;) {
      auto kw = c_.token();
      if (kw.empty()) break;
      const char* kw_pos = c_.token_pos();
      auto args = split_words(c_.line());
      keyword(kw, kw_pos, args);
    }
    return finish();
  }

private:
  Cursor c_;
  bool binary_ = false;
  bool swap_ = host_is_little_endian();  // file is big-endian
  bool have_dataset_ = false, have_points_ = false, have_cells_ = false, have_types_ = false;
  MeshData m_;
  const char* points_pos_ = nullptr;
  const char* cells_pos_ = nullptr;
  std::vector<long long> offs_;   // cell i uses conn_[offs_[i] .. offs_[i+1])
  std::vector<int> conn_;
  std::vector<size_t> cell_loc_;  // file offset where each cell starts (error locations)
  std::vector<int> types_;
  const char* types_pos_ = nullptr;
  const char* first_bad_type_ = nullptr;
  int attr_ = 0;  // 0: none yet, 1: POINT_DATA, 2: CELL_DATA
  size_t attr_n_ = 0;
  const char* point_data_pos_ = nullptr;
  const char* cell_data_pos_ = nullptr;
  size_t point_data_n_ = 0, cell_data_n_ = 0;

  [[noreturn]] void fail(const char* _p, const std::string& _r) const { c_.fail(_p, _r); }

  void header() {
    if (c_.size() == 0) throw IoError(c_.path(), "line 1", "empty file");
    const char* p1 = c_.pos();
    auto l1 = c_.line();
    const std::string_view magic = "# vtk DataFile Version";
    if (l1.size() < magic.size() || !iequals(l1.substr(0, magic.size()), magic))
      fail(p1, "not a legacy VTK file: line 1 is " + quote_text(l1) + ", expected '" +
                   std::string(magic) + " x.y'");
    c_.line();  // title, free text
    const char* p3 = c_.pos();
    auto l3 = split_words(c_.line());
    if (l3.size() == 1 && iequals(l3[0], "ASCII")) binary_ = false;
    else if (l3.size() == 1 && iequals(l3[0], "BINARY")) binary_ = true;
    else fail(p3, "line 3 must be ASCII or BINARY, got " + quote_text(l3.empty() ? "" : l3[0]));
    c_.set_binary_locations(binary_);
  }

  long long arg_int(const std::vector<std::string_view>& _a, size_t _i, const char* _p,
                    const std::string& _what) const {
    if (_i >= _a.size()) fail(_p, "missing " + _what);
    return c_.to_integer(_a[_i], _what);
  }
  VtkType arg_type(const std::vector<std::string_view>& _a, size_t _i, const char* _p) const {
    if (_i >= _a.size()) fail(_p, "missing data type");
    auto t = vtk_type(_a[_i]);
    if (t.kind == VtkType::Invalid)
      fail(_p, "unsupported data type " + quote_text(_a[_i]) +
                   " (expected int, long, vtkIdType, float, double, unsigned_char, ...)");
    return t;
  }
  size_t arg_count(const std::vector<std::string_view>& _a, size_t _i, const char* _p,
                   const std::string& _what, double _bytes_each) const {
    return c_.count(arg_int(_a, _i, _p, _what), _p, _what, _bytes_each);
  }
  /// Smallest number of bytes one value can take: binary size, or digit + separator in ASCII.
  double min_bytes(VtkType _t) const {
    if (!binary_) return 2.0;
    return _t.kind == VtkType::Bit ? 0.125 : double(_t.bytes);
  }

  /// _n values of type _t appended to _out (as doubles).
  void read_values(size_t _n, VtkType _t, std::vector<double>& _out, const std::string& _what) {
    if (!binary_) {
      if (double(_n) * 2.0 > double(c_.remaining()) + 1.0)
        fail(c_.pos(), _what + ": " + std::to_string(_n) + " values cannot fit in the rest of the file (" +
                           std::to_string(c_.remaining()) + " bytes remain)");
      _out.reserve(_out.size() + _n);
      for (size_t i = 0; i < _n; ++i)
        _out.push_back(_t.integral() ? double(c_.integer(_what + " value")) : c_.real(_what + " value"));
      return;
    }
    if (_t.kind == VtkType::Bit) {
      size_t bytes = (_n + 7) / 8;
      c_.need(bytes, _what);
      const unsigned char* p = reinterpret_cast<const unsigned char*>(c_.pos());
      for (size_t i = 0; i < _n; ++i) _out.push_back(double((p[i / 8] >> (7 - i % 8)) & 1));
      c_.skip(bytes);
      return;
    }
    if (_n > c_.remaining() / size_t(_t.bytes)) c_.need(_n * size_t(_t.bytes), _what);
    _out.reserve(_out.size() + _n);
    for (size_t i = 0; i < _n; ++i) _out.push_back(get_binary(_t));
  }
  double get_binary(VtkType _t) {
    switch (_t.kind) {
      case VtkType::I8: return double(c_.get<int8_t>(false));
      case VtkType::U8: return double(c_.get<uint8_t>(false));
      case VtkType::I16: return double(c_.get<int16_t>(swap_));
      case VtkType::U16: return double(c_.get<uint16_t>(swap_));
      case VtkType::I32: return double(c_.get<int32_t>(swap_));
      case VtkType::U32: return double(c_.get<uint32_t>(swap_));
      case VtkType::I64: return double(c_.get<int64_t>(swap_));
      case VtkType::U64: return double(c_.get<uint64_t>(swap_));
      case VtkType::F32: return double(c_.get<float>(swap_));
      case VtkType::F64: return c_.get<double>(swap_);
      default: return 0;
    }
  }
  /// One integer of type _t (ASCII token or binary value); `_p` receives where it was.
  long long read_index(VtkType _t, const std::string& _what, const char*& _p) {
    if (!binary_) {
      long long v = c_.integer(_what);
      _p = c_.token_pos();
      return v;
    }
    _p = c_.pos();
    double v = get_binary(_t);
    return static_cast<long long>(v);
  }

  void keyword(std::string_view _kw, const char* _p, const std::vector<std::string_view>& _a) {
    if (iequals(_kw, "DATASET")) {
      if (_a.empty() || !iequals(_a[0], "UNSTRUCTURED_GRID"))
        fail(_p, "DATASET " + std::string(_a.empty() ? "" : _a[0]) +
                     " not supported; hexcut reads UNSTRUCTURED_GRID");
      have_dataset_ = true;
      return;
    }
    if (!have_dataset_) fail(_p, "expected DATASET UNSTRUCTURED_GRID, got " + quote_text(_kw));
    if (iequals(_kw, "POINTS")) return points(_p, _a);
    if (iequals(_kw, "CELLS")) return cells(_p, _a);
    if (iequals(_kw, "CELL_TYPES")) return cell_types(_p, _a);
    if (iequals(_kw, "METADATA")) return skip_metadata();
    if (iequals(_kw, "POINT_DATA") || iequals(_kw, "CELL_DATA")) {
      bool point = iequals(_kw, "POINT_DATA");
      attr_ = point ? 1 : 2;
      attr_n_ = arg_count(_a, 0, _p, std::string(_kw) + " count", 0.0);
      (point ? point_data_pos_ : cell_data_pos_) = _p;
      (point ? point_data_n_ : cell_data_n_) = attr_n_;
      return;
    }
    if (iequals(_kw, "FIELD")) return field(_p, _a);
    if (attr_ == 0) fail(_p, "unexpected keyword " + quote_text(_kw));
    std::vector<DataArray>& out = attr_ == 1 ? m_.point_data : m_.cell_data;
    auto add = [&](std::string_view _name, int _ncomp, VtkType _t, const std::string& _what) {
      DataArray a;
      a.name = vtk_decode_name(_name);
      a.n_components = _ncomp;
      a.integral = _t.integral();
      read_values(attr_n_ * size_t(_ncomp), _t, a.values, _what + " " + a.name);
      out.push_back(std::move(a));
    };
    auto name_arg = [&](size_t _i) {
      if (_a.size() <= _i) fail(_p, std::string(_kw) + ": missing array name");
      return _a[_i];
    };
    if (iequals(_kw, "SCALARS")) {
      auto name = name_arg(0);
      auto t = arg_type(_a, 1, _p);
      long long nc = _a.size() > 2 ? arg_int(_a, 2, _p, "SCALARS component count") : 1;
      if (nc < 1 || nc > 4) fail(_p, "SCALARS component count " + std::to_string(nc) + " not in 1..4");
      skip_lookup_table_line();
      return add(name, int(nc), t, "SCALARS");
    }
    if (iequals(_kw, "VECTORS") || iequals(_kw, "NORMALS"))
      return add(name_arg(0), 3, arg_type(_a, 1, _p), std::string(_kw));
    if (iequals(_kw, "TENSORS")) return add(name_arg(0), 9, arg_type(_a, 1, _p), "TENSORS");
    if (iequals(_kw, "TENSORS6")) return add(name_arg(0), 6, arg_type(_a, 1, _p), "TENSORS6");
    if (iequals(_kw, "GLOBAL_IDS") || iequals(_kw, "PEDIGREE_IDS"))
      return add(name_arg(0), 1, arg_type(_a, 1, _p), std::string(_kw));
    if (iequals(_kw, "TEXTURE_COORDINATES")) {
      auto name = name_arg(0);
      long long dim = arg_int(_a, 1, _p, "TEXTURE_COORDINATES dimension");
      if (dim < 1 || dim > 3) fail(_p, "TEXTURE_COORDINATES dimension " + std::to_string(dim) + " not in 1..3");
      return add(name, int(dim), arg_type(_a, 2, _p), "TEXTURE_COORDINATES");
    }
    if (iequals(_kw, "COLOR_SCALARS")) {
      auto name = name_arg(0);
      long long nv = arg_int(_a, 1, _p, "COLOR_SCALARS component count");
      if (nv < 1 || nv > 4) fail(_p, "COLOR_SCALARS component count " + std::to_string(nv) + " not in 1..4");
      // Binary colors are bytes 0..255, ASCII ones floats 0..1; keep the ASCII meaning.
      DataArray a;
      a.name = vtk_decode_name(name);
      a.n_components = int(nv);
      read_values(attr_n_ * size_t(nv), binary_ ? VtkType{VtkType::U8, 1} : VtkType{VtkType::F32, 4},
                  a.values, "COLOR_SCALARS " + a.name);
      if (binary_)
        for (double& v : a.values) v /= 255.0;
      out.push_back(std::move(a));
      return;
    }
    if (iequals(_kw, "LOOKUP_TABLE")) {  // a table's colours: not mesh data, skip them
      size_t n = arg_count(_a, 1, _p, "LOOKUP_TABLE size", binary_ ? 4.0 : 8.0);
      std::vector<double> skip;
      read_values(4 * n, binary_ ? VtkType{VtkType::U8, 1} : VtkType{VtkType::F32, 4}, skip,
                  "LOOKUP_TABLE");
      return;
    }
    fail(_p, "unknown keyword " + quote_text(_kw));
  }

  void skip_lookup_table_line() {
    const char* save = c_.pos();
    c_.skip_ws();
    if (c_.remaining() >= 12 && iequals(std::string_view(c_.pos(), 12), "LOOKUP_TABLE")) {
      c_.token();
      c_.line();
    } else c_.set_pos(save);
  }

  /// VTK >= 8 writes "METADATA" blocks (information keys, component names) ending at a blank line.
  void skip_metadata() {
    while (c_.remaining() > 0 && !c_.line().empty()) {
    }
  }

  void points(const char* _p, const std::vector<std::string_view>& _a) {
    if (have_points_) fail(_p, "second POINTS section");
    auto t = arg_type(_a, 1, _p);
    size_t n = arg_count(_a, 0, _p, "POINTS count", 3 * min_bytes(t));
    have_points_ = true;
    points_pos_ = _p;
    m_.points.resize(n);
    if (binary_) {
      c_.need(n * 3 * size_t(t.bytes), "POINTS data");
      for (size_t i = 0; i < n; ++i) {
        const char* at = c_.pos();
        Vec3 x;
        for (int k = 0; k < 3; ++k) x[k] = get_binary(t);
        check_finite_point(c_, at, x, i);
        m_.points[i] = x;
      }
    } else {
      for (size_t i = 0; i < n; ++i) {
        Vec3 x;
        const char* at = nullptr;
        for (int k = 0; k < 3; ++k) {
          x[k] = c_.real("point coordinate");
          if (k == 0) at = c_.token_pos();
        }
        check_finite_point(c_, at, x, i);
        m_.points[i] = x;
      }
    }
  }

  int checked_id(long long _v, const char* _p) const {
    if (_v < 0) fail(_p, "negative point index " + std::to_string(_v));
    if (_v > std::numeric_limits<int>::max()) fail(_p, "point index " + std::to_string(_v) + " out of range");
    return int(_v);
  }

  void cells(const char* _p, const std::vector<std::string_view>& _a) {
    if (have_cells_) fail(_p, "second CELLS section");
    have_cells_ = true;
    cells_pos_ = _p;
    long long a0 = arg_int(_a, 0, _p, "CELLS count");
    long long a1 = arg_int(_a, 1, _p, "CELLS size");
    // VTK 5.1 layout: "CELLS n_offsets n_connectivity" then OFFSETS and CONNECTIVITY arrays.
    const char* save = c_.pos();
    c_.skip_ws();
    if (c_.remaining() >= 7 && iequals(std::string_view(c_.pos(), 7), "OFFSETS"))
      return cells_51(_p, a0, a1);
    c_.set_pos(save);
    const VtkType i32{VtkType::I32, 4};
    size_t ncells = c_.count(a0, _p, "CELLS count", binary_ ? 4.0 : 2.0);
    size_t size = c_.count(a1, _p, "CELLS size", binary_ ? 4.0 : 2.0);
    if (size < ncells) fail(_p, "CELLS size " + std::to_string(size) + " is less than the cell count " + std::to_string(ncells));
    if (binary_) c_.need(size * 4, "CELLS data");
    offs_.reserve(ncells + 1);
    cell_loc_.reserve(ncells);
    conn_.reserve(size - ncells);
    offs_.push_back(0);
    size_t used = 0;
    for (size_t i = 0; i < ncells; ++i) {
      // the count itself is one of the `size` numbers: none left means the sizes disagree
      if (used >= size)
        fail(c_.pos(), "cell " + std::to_string(i) + ": the CELLS size " + std::to_string(size) +
                           " is used up by the " + plural(i, "cell") + " before it");
      const char* at = nullptr;
      long long k = read_index(i32, "cell point count", at);
      cell_loc_.push_back(c_.offset(at));
      if (k < 0) fail(at, "cell " + std::to_string(i) + ": negative point count " + std::to_string(k));
      if (size_t(k) > size - used - 1)
        fail(at, "cell " + std::to_string(i) + " with " + std::to_string(k) +
                     " points overruns the CELLS size " + std::to_string(size));
      used += 1 + size_t(k);
      for (long long j = 0; j < k; ++j) {
        const char* q = nullptr;
        long long v = read_index(i32, "point index", q);
        conn_.push_back(checked_id(v, q));
      }
      offs_.push_back(static_cast<long long>(conn_.size()));
    }
    if (used != size)
      fail(_p, "CELLS size says " + std::to_string(size) + " numbers but the " +
                   plural(ncells, "cell") + " hold " + std::to_string(used));
  }

  VtkType offsets_type(const char* _p, std::string_view _kw) {
    auto kw = c_.token();
    const char* at = c_.token_pos();
    if (!iequals(kw, _kw)) fail(at, "expected " + std::string(_kw) + ", got " + quote_text(kw));
    auto a = split_words(c_.line());
    auto t = arg_type(a, 0, at);
    if (!t.integral() || t.kind == VtkType::Bit) fail(at, std::string(_kw) + " must have an integer type");
    (void)_p;
    return t;
  }

  void cells_51(const char* _p, long long _noffs, long long _nconn) {
    size_t noffs = c_.count(_noffs, _p, "CELLS offset count", binary_ ? 4.0 : 2.0);
    size_t nconn = c_.count(_nconn, _p, "CELLS connectivity size", binary_ ? 4.0 : 2.0);
    size_t ncells = noffs == 0 ? 0 : noffs - 1;
    VtkType ot = offsets_type(_p, "OFFSETS");
    if (binary_) c_.need(noffs * size_t(ot.bytes), "OFFSETS data");
    else if (double(noffs + nconn) * 2 > double(c_.remaining()) + 1)
      fail(_p, "CELLS counts cannot fit in the rest of the file");
    offs_.reserve(noffs);
    for (size_t i = 0; i < noffs; ++i) {
      const char* at = nullptr;
      long long o = read_index(ot, "offset", at);
      if (i == 0 && o != 0) fail(at, "first offset is " + std::to_string(o) + ", expected 0");
      if (i > 0 && o < offs_.back()) fail(at, "offsets decrease (" + std::to_string(offs_.back()) + " then " + std::to_string(o) + ")");
      if (o > static_cast<long long>(nconn))
        fail(at, "offset " + std::to_string(o) + " beyond the connectivity size " + std::to_string(nconn));
      offs_.push_back(o);
    }
    if (noffs > 0 && offs_.back() != static_cast<long long>(nconn))
      fail(_p, "last offset is " + std::to_string(offs_.back()) + " but the connectivity has " +
                   std::to_string(nconn) + " entries");
    if (noffs == 0) offs_.push_back(0);
    VtkType ct = offsets_type(_p, "CONNECTIVITY");
    if (binary_) c_.need(nconn * size_t(ct.bytes), "CONNECTIVITY data");
    conn_.reserve(nconn);
    cell_loc_.reserve(ncells);
    size_t cell = 0;
    for (size_t j = 0; j < nconn; ++j) {
      const char* q = nullptr;
      long long v = read_index(ct, "point index", q);
      while (cell < ncells && offs_[cell] == static_cast<long long>(j)) {
        cell_loc_.push_back(c_.offset(q));
        ++cell;
      }
      conn_.push_back(checked_id(v, q));
    }
    while (cell_loc_.size() < ncells) cell_loc_.push_back(c_.offset());  // trailing empty cells
  }

  void cell_types(const char* _p, const std::vector<std::string_view>& _a) {
    if (have_types_) fail(_p, "second CELL_TYPES section");
    have_types_ = true;
    types_pos_ = _p;
    size_t n = arg_count(_a, 0, _p, "CELL_TYPES count", binary_ ? 4.0 : 2.0);
    if (binary_) c_.need(n * 4, "CELL_TYPES data");
    types_.resize(n);
    const VtkType i32{VtkType::I32, 4};
    for (size_t i = 0; i < n; ++i) {
      const char* at = nullptr;
      long long t = read_index(i32, "cell type", at);
      if (t != 12 && !first_bad_type_) first_bad_type_ = at;
      types_[i] = t < -1000000 || t > 1000000 ? -1 : int(t);
    }
  }

  /// FIELD name n, then n arrays "name n_components n_tuples type". Outside POINT_DATA/CELL_DATA
  /// it is data set field data, which a mesh has no place for: read and dropped.
  void field(const char* _p, const std::vector<std::string_view>& _a) {
    size_t narr = arg_count(_a, 1, _p, "FIELD array count", 4.0);
    for (size_t k = 0; k < narr; ++k) {
      auto name = c_.need_token("FIELD array name");
      const char* at = c_.token_pos();
      if (iequals(name, "NULL_ARRAY")) continue;
      long long nc = c_.integer("FIELD array component count");
      long long nt = c_.integer("FIELD array tuple count");
      auto tname = c_.need_token("FIELD array type");
      c_.end_line();
      if (iequals(tname, "string") || iequals(tname, "utf8_string") || iequals(tname, "variant"))
        fail(at, "FIELD array " + quote_text(name) + " of type " + std::string(tname) + " not supported");
      auto t = vtk_type(tname);
      if (t.kind == VtkType::Invalid) fail(at, "unsupported data type " + quote_text(tname));
      if (nc < 1 || nc > 1000000) fail(at, "FIELD array " + quote_text(name) + ": bad component count " + std::to_string(nc));
      size_t ntup = c_.count(nt, at, "FIELD array tuple count", double(nc) * min_bytes(t));
      DataArray arr;
      arr.name = vtk_decode_name(name);
      arr.n_components = int(nc);
      arr.integral = t.integral();
      if (attr_ != 0 && ntup != attr_n_)
        fail(at, "FIELD array " + quote_text(name) + " has " + std::to_string(ntup) + " tuples, expected " +
                     std::to_string(attr_n_));
      read_values(ntup * size_t(nc), t, arr.values, "FIELD array " + arr.name);
      if (attr_ == 1) m_.point_data.push_back(std::move(arr));
      else if (attr_ == 2) m_.cell_data.push_back(std::move(arr));
      const char* save = c_.pos();
      c_.skip_ws();
      if (c_.remaining() >= 8 && iequals(std::string_view(c_.pos(), 8), "METADATA")) {
        c_.line();
        skip_metadata();
      } else c_.set_pos(save);
    }
  }

  std::string where_offset(size_t _off) const { return c_.where(c_.at(_off)); }

  MeshData finish() {
    const std::string& path = c_.path();
    const char* end = c_.pos();
    if (!have_dataset_) fail(end, "no DATASET line");
    if (!have_points_) fail(end, "no POINTS section");
    if (!have_cells_) fail(end, "no CELLS section");
    if (!have_types_) fail(end, "no CELL_TYPES section");
    size_t ncells = offs_.size() - 1;
    if (types_.size() != ncells)
      fail(types_pos_, "CELL_TYPES has " + std::to_string(types_.size()) + " entries but CELLS has " +
                           std::to_string(ncells));
    if (first_bad_type_) {
      std::map<int, size_t> bad;
      for (int t : types_)
        if (t != 12) ++bad[t];
      std::string msg;
      for (const auto& [t, n] : bad) {
        if (!msg.empty()) msg += ", ";
        msg += plural(n, "cell") + " of VTK type " + std::to_string(t) + " (" + vtk_cell_name(t) + ")";
      }
      fail(first_bad_type_, msg + "; hexcut needs hexahedra (type 12)");
    }
    m_.hexes.resize(ncells);
    for (size_t i = 0; i < ncells; ++i) {
      long long k = offs_[i + 1] - offs_[i];
      if (k != 8)
        throw IoError(path, where_offset(cell_loc_[i]),
                      "cell " + std::to_string(i) + " is a hexahedron (type 12) with " +
                          std::to_string(k) + " points; a hexahedron has 8");
      for (int j = 0; j < 8; ++j) m_.hexes[i][j] = conn_[size_t(offs_[i]) + size_t(j)];
    }
    check_hexes(path, m_, [&](size_t _c) { return where_offset(cell_loc_[_c]); });
    if (point_data_pos_ && point_data_n_ != m_.points.size())
      fail(point_data_pos_, "POINT_DATA " + std::to_string(point_data_n_) + " does not match the " +
                                std::to_string(m_.points.size()) + " points");
    if (cell_data_pos_ && cell_data_n_ != ncells)
      fail(cell_data_pos_, "CELL_DATA " + std::to_string(cell_data_n_) + " does not match the " +
                               std::to_string(ncells) + " cells");
    return std::move(m_);
  }
};

} // namespace detail

/// Parses a legacy VTK UNSTRUCTURED_GRID of hexahedra held in memory; `_name` names it in
/// errors. Throws IoError on any problem (the fuzz targets call this one).
inline MeshData read_vtk_data(const std::string& _name, const std::string& _buf) {
  detail::VtkReader r(_name, _buf);
  return r.run();
}

/// Reads a legacy VTK UNSTRUCTURED_GRID of hexahedra. Throws IoError on any problem.
inline MeshData read_vtk(const std::string& _path) { return read_vtk_data(_path, detail::read_whole_file(_path)); }

} // namespace hexcut
