#pragma once
/// \file ReadVTU.hh
/// VTK XML UnstructuredGrid reader (.vtu) for hexahedra: one Piece; arrays inline (ascii, or
/// base64 "binary") or in a raw appended block; UInt32 or UInt64 size headers; little- or
/// big-endian. Compressed files (a `compressor` attribute) are refused with a clear reason:
/// hexcut carries no zlib. The `hexcut_nset:` / `hexcut_elset:` / `hexcut_sideset:` arrays that
/// write_vtu() makes of sets become sets again (WriteVTU.hh).
///
/// Every problem is an IoError naming the file, the byte and what is wrong; the reader never
/// reads past the buffer, whatever the sizes in the file claim.
#include <hexcut/IO/IOCommon.hh>
#include <hexcut/IO/MeshData.hh>
#include <hexcut/IO/ReadVTK.hh>
#include <hexcut/IO/WriteVTU.hh>

#include <cstdint>
#include <map>

namespace hexcut {
namespace detail {

/// A value read from a file, as text (it may be any double: no cast to an integer type).
inline std::string vtu_num(double _v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", _v);
  return b;
}

class VtuReader {
public:
  VtuReader(const std::string& _path, const std::string& _buf) : path_(_path), buf_(_buf) {}

  MeshData run() {
    parse_xml();
    if (!in_file_) fail(0, "not a VTK XML file (no <VTKFile> element)");
    if (!have_piece_) fail(0, "no <Piece> element");
    MeshData m;
    // points
    if (points_.empty()) fail(piece_at_, "no <Points> array");
    std::vector<double> xyz = values(points_.front(), np_ * 3, "Points");
    m.points.resize(np_);
    for (std::size_t i = 0; i < np_; ++i) {
      m.points[i] = Vec3(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
      if (!m.points[i].allFinite()) fail(points_.front().at, "point " + std::to_string(i) + " has a non-finite coordinate");
    }
    // cells
    const Array* conn = find(cells_, "connectivity");
    const Array* offs = find(cells_, "offsets");
    const Array* types = find(cells_, "types");
    if (!conn || !offs || !types) fail(piece_at_, "<Cells> needs the arrays connectivity, offsets and types");
    std::vector<double> t = values(*types, nc_, "types");
    std::map<long long, std::size_t> bad;
    for (double x : t)
      if (x != 12) ++bad[x >= 0 && x < 256 && x == std::floor(x) ? (long long)x : -1];
    if (!bad.empty()) {
      std::string msg;
      for (const auto& [ty, n] : bad) {
        if (!msg.empty()) msg += ", ";
        msg += plural(n, "cell") + (ty < 0 ? std::string(" of no VTK type") : " of VTK type " + std::to_string(ty) + " (" + vtk_cell_name(ty) + ")");
      }
      fail(types->at, msg + "; hexcut needs hexahedra (type 12)");
    }
    std::vector<double> o = values(*offs, nc_, "offsets");
    for (std::size_t c = 0; c < nc_; ++c)
      if (o[c] != 8.0 * double(c + 1))
        fail(offs->at, "cell " + std::to_string(c) + " is a hexahedron (type 12) with " +
                           vtu_num(o[c] - (c ? o[c - 1] : 0.0)) + " points; a hexahedron has 8");
    std::vector<double> cv = values(*conn, 8 * nc_, "connectivity");
    m.hexes.resize(nc_);
    for (std::size_t c = 0; c < nc_; ++c)
      for (int j = 0; j < 8; ++j) {
        const double v = cv[8 * c + std::size_t(j)];
        m.hexes[c][j] = v >= 0 && v < double(np_) ? int(v) : -1;
        if (m.hexes[c][j] < 0)
          fail(conn->at, "cell " + std::to_string(c) + ": point index " + vtu_num(v) +
                             " out of range (the file has " + std::to_string(np_) + " points)");
      }
    check_hexes(path_, m, [&](std::size_t) { return "byte " + std::to_string(conn->at); });
    // data arrays, and the sets write_vtu() made arrays of
    auto starts = [](const std::string& _s, const char* _p) { return _s.rfind(_p, 0) == 0; };
    for (const Array& a : point_data_) {
      std::vector<double> x = values(a, np_ * std::size_t(a.n_components), a.name);
      if (starts(a.name, vtu_nset_prefix()) && a.n_components == 1) {
        NodeSet s{a.name.substr(std::strlen(vtu_nset_prefix())), {}};
        for (std::size_t i = 0; i < np_; ++i)
          if (x[i] != 0) s.nodes.push_back(int(i));
        m.node_sets.push_back(std::move(s));
      } else m.point_data.push_back({a.name, a.n_components, a.integral, std::move(x)});
    }
    for (const Array& a : cell_data_) {
      std::vector<double> x = values(a, nc_ * std::size_t(a.n_components), a.name);
      if (starts(a.name, vtu_elset_prefix()) && a.n_components == 1) {
        ElementSet s{a.name.substr(std::strlen(vtu_elset_prefix())), {}};
        for (std::size_t i = 0; i < nc_; ++i)
          if (x[i] != 0) s.cells.push_back(int(i));
        m.element_sets.push_back(std::move(s));
      } else if (starts(a.name, vtu_sideset_prefix()) && a.n_components == 1) {
        SideSet s{a.name.substr(std::strlen(vtu_sideset_prefix())), {}};
        for (std::size_t i = 0; i < nc_; ++i) {
          if (!(x[i] >= 0 && x[i] <= 63 && x[i] == std::floor(x[i])))
            fail(a.at, "side set array " + a.name + ": cell " + std::to_string(i) + " has mask " + vtu_num(x[i]) + " (6 faces: 0-63)");
          const int mask = int(x[i]);
          for (int f = 0; f < 6; ++f)
            if (mask & (1 << f)) s.sides.push_back({int(i), f});
        }
        m.side_sets.push_back(std::move(s));
      } else m.cell_data.push_back({a.name, a.n_components, a.integral, std::move(x)});
    }
    return m;
  }

private:
  struct Array {
    std::string name, type, format;
    int n_components = 1;
    bool integral = false;
    std::size_t at = 0;                   ///< byte of its <DataArray> tag
    std::size_t text_b = 0, text_e = 0;   ///< inline content
    std::size_t offset = 0;               ///< into the appended block
  };

  [[noreturn]] void fail(std::size_t _at, const std::string& _why) const {
    throw IoError(path_, "byte " + std::to_string(_at), _why);
  }

  static const Array* find(const std::vector<Array>& _v, const char* _name) {
    for (const auto& a : _v)
      if (a.name == _name) return &a;
    return nullptr;
  }

  // --- XML: just enough for VTK's files ----------------------------------------------------------
  using Attrs = std::map<std::string, std::string>;

  /// Parses the tag at buf_[_p] == '<'; returns its name (with a leading '/' for a closing tag),
  /// fills attributes, sets _self_closing and moves _p past '>'.
  std::string tag(std::size_t& _p, Attrs& _a, bool& _self_closing) {
    const std::size_t at = _p++;
    _a.clear();
    _self_closing = false;
    std::size_t b = _p;
    while (_p < buf_.size() && !is_space(buf_[_p]) && buf_[_p] != '>' && buf_[_p] != '/') ++_p;
    if (_p < buf_.size() && buf_[_p] == '/' && _p == b) { ++_p; while (_p < buf_.size() && !is_space(buf_[_p]) && buf_[_p] != '>') ++_p; }
    std::string name = buf_.substr(b, _p - b);
    for (;;) {
      while (_p < buf_.size() && is_space(buf_[_p])) ++_p;
      if (_p >= buf_.size()) fail(at, "unterminated tag <" + name);
      if (buf_[_p] == '>') { ++_p; return name; }
      if (buf_[_p] == '/' && _p + 1 < buf_.size() && buf_[_p + 1] == '>') { _p += 2; _self_closing = true; return name; }
      std::size_t k = _p;
      while (_p < buf_.size() && buf_[_p] != '=' && !is_space(buf_[_p]) && buf_[_p] != '>') ++_p;
      std::string key = buf_.substr(k, _p - k);
      while (_p < buf_.size() && is_space(buf_[_p])) ++_p;
      if (_p >= buf_.size() || buf_[_p] != '=') fail(at, "attribute " + key + " of <" + name + "> has no value");
      ++_p;
      while (_p < buf_.size() && is_space(buf_[_p])) ++_p;
      if (_p >= buf_.size() || (buf_[_p] != '"' && buf_[_p] != '\'')) fail(at, "attribute " + key + " of <" + name + "> is not quoted");
      const char q = buf_[_p++];
      std::size_t v = _p;
      while (_p < buf_.size() && buf_[_p] != q) ++_p;
      if (_p >= buf_.size()) fail(at, "unterminated attribute " + key + " of <" + name + ">");
      _a[key] = unescape(buf_.substr(v, _p - v));
      ++_p;
    }
  }

  static std::string unescape(const std::string& _s) {
    std::string o;
    for (std::size_t i = 0; i < _s.size(); ++i) {
      if (_s[i] != '&') { o += _s[i]; continue; }
      static const std::pair<const char*, char> ent[] = {{"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
      bool done = false;
      for (const auto& [e, c] : ent)
        if (_s.compare(i, std::strlen(e), e) == 0) { o += c; i += std::strlen(e) - 1; done = true; break; }
      if (!done) o += '&';
    }
    return o;
  }

  std::size_t count_attr(const Attrs& _a, const char* _k, std::size_t _at) const {
    auto it = _a.find(_k);
    if (it == _a.end()) fail(_at, std::string("missing attribute ") + _k);
    unsigned long long v = 0;
    auto r = std::from_chars(it->second.data(), it->second.data() + it->second.size(), v);
    if (r.ec != std::errc() || r.ptr != it->second.data() + it->second.size())
      fail(_at, std::string("attribute ") + _k + "=\"" + it->second + "\" is not a count");
    // every point or cell takes at least one byte of the file: a larger count is a lie
    if (v > buf_.size()) fail(_at, std::string(_k) + " " + it->second + " is more than the file can hold");
    return std::size_t(v);
  }

  void parse_xml() {
    std::size_t p = 0;
    std::string section;  // PointData, CellData, Points, Cells
    Array* open = nullptr;
    while (p < buf_.size()) {
      const std::size_t lt = buf_.find('<', p);
      if (lt == std::string::npos) break;
      if (open) { open->text_e = lt; open = nullptr; }
      p = lt;
      if (buf_.compare(p, 4, "<!--") == 0) {
        std::size_t e = buf_.find("-->", p);
        if (e == std::string::npos) fail(p, "unterminated comment");
        p = e + 3;
        continue;
      }
      if (buf_.compare(p, 2, "<?") == 0) {
        std::size_t e = buf_.find("?>", p);
        if (e == std::string::npos) fail(p, "unterminated <?...?>");
        p = e + 2;
        continue;
      }
      Attrs a;
      bool self_closing = false;
      const std::size_t at = p;
      const std::string name = tag(p, a, self_closing);
      if (name == "VTKFile") {
        in_file_ = true;
        if (a["type"] != "UnstructuredGrid") fail(at, "VTKFile type \"" + a["type"] + "\"; hexcut reads UnstructuredGrid");
        if (a.count("compressor")) fail(at, "compressed VTU (" + a["compressor"] + ") is not supported; write it uncompressed");
        big_endian_ = a["byte_order"] == "BigEndian";
        header64_ = a["header_type"] == "UInt64";
      } else if (name == "Piece") {
        if (have_piece_) fail(at, "more than one <Piece>; hexcut reads one");
        have_piece_ = true;
        piece_at_ = at;
        np_ = count_attr(a, "NumberOfPoints", at);
        nc_ = count_attr(a, "NumberOfCells", at);
      } else if (name == "PointData" || name == "CellData" || name == "Points" || name == "Cells") {
        section = self_closing ? "" : name;
      } else if (name == "/PointData" || name == "/CellData" || name == "/Points" || name == "/Cells") {
        section.clear();
      } else if (name == "DataArray") {
        Array r;
        r.at = at;
        r.name = a["Name"];
        r.type = a["type"];
        r.format = a.count("format") ? a["format"] : "ascii";
        if (a.count("NumberOfComponents")) {
          r.n_components = int(count_attr(a, "NumberOfComponents", at));
          if (r.n_components < 1 || r.n_components > 64) fail(at, "NumberOfComponents " + a["NumberOfComponents"]);
        }
        if (bytes_of(r.type) == 0) fail(at, "DataArray " + r.name + ": unknown type \"" + r.type + "\"");
        r.integral = r.type.find("Int") != std::string::npos;
        if (r.format == "appended") r.offset = count_attr(a, "offset", at);
        else if (r.format != "ascii" && r.format != "binary") fail(at, "DataArray " + r.name + ": unknown format \"" + r.format + "\"");
        r.text_b = r.text_e = p;
        std::vector<Array>* into = section == "PointData" ? &point_data_ : section == "CellData" ? &cell_data_
                                   : section == "Points" ? &points_ : section == "Cells" ? &cells_ : nullptr;
        if (into) {
          into->push_back(r);
          if (!self_closing) open = &into->back();
        }
      } else if (name == "AppendedData") {
        if (a.count("encoding") && a["encoding"] != "raw")
          fail(at, "AppendedData encoding \"" + a["encoding"] + "\" is not supported; hexcut reads raw appended data");
        const std::size_t u = buf_.find('_', p);
        if (u == std::string::npos) fail(at, "AppendedData without its '_' marker");
        appended_ = u + 1;
        have_appended_ = true;
        return;  // raw bytes follow: no more XML to read
      }
    }
  }

  static std::size_t bytes_of(const std::string& _t) {
    if (_t == "Int8" || _t == "UInt8") return 1;
    if (_t == "Int16" || _t == "UInt16") return 2;
    if (_t == "Int32" || _t == "UInt32" || _t == "Float32") return 4;
    if (_t == "Int64" || _t == "UInt64" || _t == "Float64") return 8;
    return 0;
  }

  double decode(const unsigned char* _b, const std::string& _t) const {
    unsigned char x[8];
    const std::size_t n = bytes_of(_t);
    std::memcpy(x, _b, n);
    if (big_endian_ == host_is_little_endian()) std::reverse(x, x + n);
    auto as = [&](auto v) { std::memcpy(&v, x, sizeof v); return double(v); };
    if (_t == "Int8") return as(std::int8_t());
    if (_t == "UInt8") return as(std::uint8_t());
    if (_t == "Int16") return as(std::int16_t());
    if (_t == "UInt16") return as(std::uint16_t());
    if (_t == "Int32") return as(std::int32_t());
    if (_t == "UInt32") return as(std::uint32_t());
    if (_t == "Int64") return as(std::int64_t());
    if (_t == "UInt64") return as(std::uint64_t());
    if (_t == "Float32") return as(float());
    return as(double());
  }

  static std::string base64(const std::string& _s, std::size_t _b, std::size_t _e, bool& _ok) {
    std::string o;
    unsigned acc = 0;
    int bits = 0;
    _ok = true;
    for (std::size_t i = _b; i < _e; ++i) {
      const char c = _s[i];
      int v;
      if (c >= 'A' && c <= 'Z') v = c - 'A';
      else if (c >= 'a' && c <= 'z') v = c - 'a' + 26;
      else if (c >= '0' && c <= '9') v = c - '0' + 52;
      else if (c == '+') v = 62;
      else if (c == '/') v = 63;
      else if (c == '=') { bits = 0; acc = 0; continue; }  // padding ends a chunk (VTK encodes header and data apart)
      else if (is_space(c)) continue;
      else { _ok = false; return o; }
      acc = (acc << 6) | unsigned(v);
      bits += 6;
      if (bits >= 8) { bits -= 8; o += char((acc >> bits) & 0xff); }
    }
    return o;
  }

  /// The values of array `_a`: exactly `_n` of them, or an IoError saying why not.
  std::vector<double> values(const Array& _a, std::size_t _n, const std::string& _what) {
    std::vector<double> out;
    const std::size_t w = bytes_of(_a.type), hb = header64_ ? 8 : 4;
    auto from_bytes = [&](const unsigned char* _b, std::size_t _avail) {
      if (_avail < hb) fail(_a.at, _what + ": data ends inside its size header");
      const double size = decode(_b, header64_ ? "UInt64" : "UInt32");
      if (size != double(_n) * double(w))
         fail(_a.at, _what + ": " + vtu_num(size) + " bytes of data, expected " + std::to_string(_n * w) +
                        " (" + std::to_string(_n) + " values)");
      if (_avail - hb < _n * w) fail(_a.at, _what + ": the file ends inside its data (truncated)");
      out.resize(_n);
      for (std::size_t i = 0; i < _n; ++i) out[i] = decode(_b + hb + i * w, _a.type);
    };
    if (_a.format == "appended") {
      if (!have_appended_) fail(_a.at, _what + ": format=\"appended\" but the file has no <AppendedData>");
      if (_a.offset > buf_.size() - appended_) fail(_a.at, _what + ": offset past the end of the file (truncated)");
      // arrays never share their bytes: all of them together fit in the appended block, so
      // many arrays at one offset cannot multiply what the file holds
      appended_used_ += hb + _n * w;
      if (appended_used_ > buf_.size() - appended_)
        fail(_a.at, _what + ": the appended arrays take " + std::to_string(appended_used_) + " bytes, more than the " +
                        std::to_string(buf_.size() - appended_) + " of the appended block");
      from_bytes(reinterpret_cast<const unsigned char*>(buf_.data()) + appended_ + _a.offset, buf_.size() - appended_ - _a.offset);
    } else if (_a.format == "binary") {
      bool ok = true;
      const std::string raw = base64(buf_, _a.text_b, _a.text_e, ok);
      if (!ok) fail(_a.at, _what + ": not base64");
      from_bytes(reinterpret_cast<const unsigned char*>(raw.data()), raw.size());
    } else {
      const char* p = buf_.data() + _a.text_b;
      const char* e = buf_.data() + _a.text_e;
      out.reserve(std::min(_n, std::size_t(e - p)));
      while (true) {
        while (p < e && is_space(*p)) ++p;
        if (p >= e) break;
        const char* q = p;
        while (q < e && !is_space(*q)) ++q;
        char* end = nullptr;
        const std::string tok(p, q);
        const double v = std::strtod(tok.c_str(), &end);
        if (end != tok.c_str() + tok.size()) fail(_a.at, _what + ": \"" + tok + "\" is not a number");
        if (out.size() == _n) fail(_a.at, _what + ": more than the " + std::to_string(_n) + " values expected");
        out.push_back(v);
        p = q;
      }
      if (out.size() != _n) fail(_a.at, _what + ": " + std::to_string(out.size()) + " values, expected " + std::to_string(_n));
    }
    return out;
  }

  const std::string& path_;
  const std::string& buf_;
  bool in_file_ = false, have_piece_ = false, have_appended_ = false, big_endian_ = false, header64_ = false;
  std::size_t piece_at_ = 0, np_ = 0, nc_ = 0, appended_ = 0, appended_used_ = 0;
  std::vector<Array> point_data_, cell_data_, points_, cells_;
};

}  // namespace detail

/// Parses a VTK XML UnstructuredGrid of hexahedra held in memory; `_name` names it in errors.
inline MeshData read_vtu_data(const std::string& _name, const std::string& _buf) {
  detail::VtuReader r(_name, _buf);
  return r.run();
}

/// Reads a VTK XML UnstructuredGrid (.vtu) of hexahedra. Throws IoError on any problem.
inline MeshData read_vtu(const std::string& _path) { return read_vtu_data(_path, detail::read_whole_file(_path)); }

}  // namespace hexcut
