#pragma once
/// \file ReadTool.hh
/// read_tool(): load a tool surface (STL ascii/binary, OFF, OBJ, PLY). STL and binary OFF go
/// through OpenMesh::IO after the project's header and size checks; ASCII OFF, OBJ and PLY are
/// parsed here (parse_off, parse_obj, parse_ply: every count bounded by what the file holds,
/// coordinates in double precision), since OpenMesh's readers for them hung, aborted or
/// allocated without bound on fuzzed files.
///
/// The reader only rejects what makes a file unusable as data (missing, empty, truncated,
/// unparsable, non-finite, no faces). Topological defects (open, non-manifold, misoriented,
/// zero-area) are kept in the mesh so that check_tool() can name them precisely: faces OpenMesh
/// cannot link are added on duplicated vertices (as OpenMesh's own importer does, silently).
/// Triangles with a repeated corner are dropped in every format (OpenMesh's STL reader does it
/// before any importer sees them): they have no area, and their two edges a-b, b-a cancel, so
/// dropping them changes neither volume nor topology. ReadToolInfo counts them.
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/System/omstream.hh>
#include <OpenMesh/Core/IO/importer/ImporterT.hh>
#include <OpenMesh/Core/IO/reader/OBJReader.hh>
#include <OpenMesh/Core/IO/reader/OFFReader.hh>
#include <OpenMesh/Core/IO/reader/PLYReader.hh>
#include <OpenMesh/Core/IO/reader/STLReader.hh>

#include <hexcut/Core/Types.hh>
#include <hexcut/IO/IOCommon.hh>
#include <hexcut/Tool/ToolMesh.hh>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace hexcut {

/// What read_tool() saw besides the mesh.
struct ReadToolInfo {
  std::string format;                 ///< "STL", "OFF", "OBJ" or "PLY"
  bool binary = false;                ///< binary STL
  std::size_t n_file_faces = 0;       ///< triangles (or polygons) in the file
  std::size_t n_dropped_repeated = 0; ///< triangles with a repeated corner, dropped
  std::size_t n_split_faces = 0;      ///< faces put on duplicated vertices (non-manifold input)
};

namespace detail {

/// Number of "facet" keywords of an ASCII STL.
inline std::size_t tool_count_facets(const std::string& _data) {
  std::size_t n = 0;
  std::istringstream in(_data);
  std::string t;
  while (in >> t)
    if (t.size() == 5) {
      std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return char(std::tolower(c)); });
      n += t == "facet";
    }
  return n;
}

/// The readers register themselves when their singletons are first touched. With a static
/// OpenMesh nothing else touches them, so do it explicitly (harmless with a shared library).
inline void register_tool_readers() {
  static const bool done = [] {
    (void)OpenMesh::IO::STLReader();
    (void)OpenMesh::IO::OFFReader();
    (void)OpenMesh::IO::OBJReader();
    (void)OpenMesh::IO::PLYReader();
    return true;
  }();
  (void)done;
}

/// ImporterT that never drops a face and never prints: faces OpenMesh's add_face would reject
/// are added on fresh copies of their vertices (what ImporterT does, minus the omerr noise),
/// faces with a repeated vertex become zero-area triangles that check_tool() reports.
class ToolImporter : public OpenMesh::IO::ImporterT<ToolMesh> {
public:
  using Base = OpenMesh::IO::ImporterT<ToolMesh>;
  using VHandle = OpenMesh::VertexHandle;

  explicit ToolImporter(ToolMesh& _mesh) : Base(_mesh), m_(_mesh) {}

  OpenMesh::FaceHandle add_face(const VHandles& _vh) override {
    ++n_input;
    if (_vh.size() < 3) { ++n_dropped; return OpenMesh::FaceHandle(); }
    for (auto v : _vh)
      if (!m_.is_valid_handle(v)) { ++n_invalid; return OpenMesh::FaceHandle(); }
    // Polygons (OBJ/OFF/PLY): fan triangulation, like TriMesh::add_face.
    OpenMesh::FaceHandle first;
    for (std::size_t i = 1; i + 1 < _vh.size(); ++i) {
      auto fh = add_triangle(_vh[0], _vh[i], _vh[i + 1]);
      if (!first.is_valid()) first = fh;
    }
    return first;
  }

  std::size_t n_input = 0;     ///< faces handed over by the reader
  std::size_t n_dropped = 0;   ///< triangles with a repeated corner (dropped)
  std::size_t n_invalid = 0;   ///< faces referring to a missing vertex (dropped)
  std::size_t n_split = 0;     ///< faces added on duplicated vertices

private:
  bool can_link(VHandle _a, VHandle _b, VHandle _c) const {
    const VHandle v[3] = {_a, _b, _c};
    for (int i = 0; i < 3; ++i) {
      if (!m_.is_boundary(v[i])) return false;  // complex vertex
      auto h = m_.find_halfedge(v[i], v[(i + 1) % 3]);
      if (h.is_valid() && !m_.is_boundary(h)) return false;  // complex edge
    }
    return true;
  }

  OpenMesh::FaceHandle add_triangle(VHandle _a, VHandle _b, VHandle _c) {
    if (_a == _b || _b == _c || _a == _c) { ++n_dropped; return OpenMesh::FaceHandle(); }
    if (can_link(_a, _b, _c)) {
      auto fh = m_.add_face(_a, _b, _c);
      if (fh.is_valid()) return fh;
    }
    // Copies: the point must be copied before add_vertex may reallocate.
    const ToolMesh::Point pa = m_.point(_a), pb = m_.point(_b), pc = m_.point(_c);
    VHandle a = m_.add_vertex(pa), b = m_.add_vertex(pb), c = m_.add_vertex(pc);
    auto fh = m_.add_face(a, b, c);
    ++n_split;
    m_.status(a).set_fixed_nonmanifold(true);
    m_.status(b).set_fixed_nonmanifold(true);
    m_.status(c).set_fixed_nonmanifold(true);
    if (fh.is_valid()) {
      m_.status(fh).set_fixed_nonmanifold(true);
      for (auto e : m_.fe_range(fh)) m_.status(e).set_fixed_nonmanifold(true);
    }
    return fh;
  }

  ToolMesh& m_;
};

inline std::string tool_lower_ext(const std::string& _path) {
  auto slash = _path.find_last_of("/\\");
  auto dot = _path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string e = _path.substr(dot + 1);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return e;
}

inline std::uint32_t tool_le_u32(const unsigned char* _b) {
  return std::uint32_t(_b[0]) | (std::uint32_t(_b[1]) << 8) | (std::uint32_t(_b[2]) << 16) |
         (std::uint32_t(_b[3]) << 24);
}

inline float tool_le_f32(const unsigned char* _b) {
  std::uint32_t u = tool_le_u32(_b);
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

/// Validates a binary STL before OpenMesh sees it: OpenMesh reads a short file silently.
/// Returns true if the file is binary STL (false: leave it to the ASCII parser).
inline bool precheck_stl(const std::string& _path, const std::string& _data) {
  const std::size_t size = _data.size();
  const auto* b = reinterpret_cast<const unsigned char*>(_data.data());
  std::size_t i = 0;
  while (i < size && std::isspace(b[i])) ++i;
  const bool says_solid = size - i >= 5 && _data.compare(i, 5, "solid") == 0;
  if (size >= 84) {
    const std::uint64_t n = tool_le_u32(b + 80);
    const std::uint64_t expect = 84 + 50 * n;
    // Some binary exporters write "solid" into the header: the size decides then.
    if (says_solid && expect != size) return false;
    if (size < expect)
      throw IoError(_path, "byte " + std::to_string(size),
                    "truncated binary STL: the header announces " + std::to_string(n) +
                        " triangles (" + std::to_string(expect) + " bytes) but the file has " +
                        std::to_string(size) + " bytes");
    if (n == 0) throw IoError(_path, "byte 80", "binary STL holds no triangles");
    for (std::uint64_t t = 0; t < n; ++t) {
      const unsigned char* f = b + 84 + 50 * t + 12;  // skip the normal
      for (int k = 0; k < 9; ++k)
        if (!std::isfinite(tool_le_f32(f + 4 * k)))
          throw IoError(_path, "triangle " + std::to_string(t),
                        "non-finite coordinate (NaN or inf) in vertex " + std::to_string(k / 3));
    }
    return true;
  }
  if (says_solid) return false;
  throw IoError(_path, "byte " + std::to_string(size),
                "not an STL file: no 'solid' keyword and " + std::to_string(size) +
                    " bytes, less than a binary STL's 84-byte header");
}

/// Splits text into lines with their 1-based numbers; '#' starts a comment.
inline std::vector<std::pair<int, std::vector<std::string>>> tool_token_lines(const std::string& _data,
                                                                        bool _comments) {
  std::vector<std::pair<int, std::vector<std::string>>> out;
  std::istringstream in(_data);
  std::string line;
  int no = 0;
  while (std::getline(in, line)) {
    ++no;
    if (_comments) {
      auto h = line.find('#');
      if (h != std::string::npos) line.erase(h);
    }
    std::istringstream ls(line);
    std::vector<std::string> tok;
    std::string t;
    while (ls >> t) tok.push_back(t);
    if (!tok.empty()) out.emplace_back(no, std::move(tok));
  }
  return out;
}

/// Parses one coordinate in double precision (strtod accepts nan/inf: they are refused here).
inline double tool_parse_coord(const std::string& _path, int _line, const std::string& _tok) {
  char* end = nullptr;
  const double x = std::strtod(_tok.c_str(), &end);
  if (end == _tok.c_str() || *end != '\0')
    throw IoError(_path, "line " + std::to_string(_line), "bad coordinate '" + _tok + "'");
  if (!std::isfinite(x))
    throw IoError(_path, "line " + std::to_string(_line),
                  "non-finite coordinate '" + _tok + "' (NaN or inf)");
  return x;
}

/// A polygon surface as the project's own OFF, OBJ and PLY readers parse it.
struct PolygonSoup {
  std::vector<Vec3> vertices;
  std::vector<std::vector<long>> faces;  ///< 0-based vertex indices
};
/// ASCII OFF, read by the project itself (OpenMesh's reader allocates without bound, or runs
/// for minutes, on a face line with a huge vertex count): header, "x y z [colour...]" vertex
/// lines in double precision, "n i0 .. i(n-1) [colour...]" face lines with 3 <= n and every
/// index in range. `_ascii` is false for "OFF BINARY", which is left to OpenMesh (its
/// counts checked here first). Homogeneous (4OFF) and n-dimensional (nOFF) files are refused.
inline PolygonSoup parse_off(const std::string& _path, const std::string& _data, bool& _ascii) {
  auto lines = tool_token_lines(_data, true);
  _ascii = false;
  if (lines.empty()) throw IoError(_path, "", "empty file (only comments or white space)");
  const std::string& head = lines[0].second[0];
  if (head.size() < 3 || head.compare(head.size() - 3, 3, "OFF") != 0)
    throw IoError(_path, "line " + std::to_string(lines[0].first),
                  "not an OFF file (header '" + head + "')");
  if (head.find('4') != std::string::npos || head.find('n') != std::string::npos)
    throw IoError(_path, "line " + std::to_string(lines[0].first), "unsupported OFF variant '" + head + "' (homogeneous or n-dimensional)");
  if (lines[0].second.size() > 1 && lines[0].second[1] == "BINARY") return {};  // OpenMesh's job
  // Counts follow the keyword, on the same line or the next one.
  std::vector<std::string> counts(lines[0].second.begin() + 1, lines[0].second.end());
  std::size_t li = 1;
  if (counts.empty()) {
    if (lines.size() < 2) throw IoError(_path, "line 1", "truncated OFF: no vertex/face counts");
    counts = lines[1].second;
    li = 2;
  }
  const int cline = lines[li - 1].first;
  long nv = -1, nf = -1;
  try {
    // exactly "nv nf [ne]": anything else on the line is junk OpenMesh would misread
    if (counts.size() < 2 || counts.size() > 3) throw 0;
    std::size_t pos;
    nv = std::stol(counts[0], &pos);
    if (pos != counts[0].size()) throw 0;
    nf = std::stol(counts[1], &pos);
    if (pos != counts[1].size()) throw 0;
    if (counts.size() == 3 && (std::stol(counts[2], &pos), pos != counts[2].size())) throw 0;
  } catch (...) {
    throw IoError(_path, "line " + std::to_string(cline), "bad OFF header: expected vertex and face counts");
  }
  if (nv < 0 || nf < 0) throw IoError(_path, "line " + std::to_string(cline), "negative counts in OFF header");
  if (nv < 3 || nf < 1)
    throw IoError(_path, "line " + std::to_string(cline),
                  "OFF header announces " + std::to_string(nv) + " vertices and " + std::to_string(nf) + " faces: no surface");
  if (lines.size() < li + std::size_t(nv) + std::size_t(nf))
    throw IoError(_path, "line " + std::to_string(lines.back().first),
                  "truncated OFF: header announces " + std::to_string(nv) + " vertices and " +
                      std::to_string(nf) + " faces, the file has " + std::to_string(lines.size() - li) +
                      " data lines");
  PolygonSoup d;
  d.vertices.reserve(std::size_t(nv));
  for (long i = 0; i < nv; ++i) {
    const auto& l = lines[li + std::size_t(i)];
    if (l.second.size() < 3)
      throw IoError(_path, "line " + std::to_string(l.first), "vertex needs 3 coordinates");
    d.vertices.emplace_back(tool_parse_coord(_path, l.first, l.second[0]), tool_parse_coord(_path, l.first, l.second[1]),
                            tool_parse_coord(_path, l.first, l.second[2]));
  }
  d.faces.reserve(std::size_t(nf));
  for (long i = 0; i < nf; ++i) {
    const auto& l = lines[li + std::size_t(nv + i)];
    const std::string at = "line " + std::to_string(l.first);
    auto integer = [&](const std::string& _t) {
      char* end = nullptr;
      errno = 0;
      const long x = std::strtol(_t.c_str(), &end, 10);
      if (_t.empty() || *end != '\0' || errno == ERANGE) throw IoError(_path, at, "bad number '" + _t + "' in a face");
      return x;
    };
    const long n = integer(l.second[0]);
    if (n < 3) throw IoError(_path, at, "face with " + std::to_string(n) + " vertices (needs at least 3)");
    if (long(l.second.size()) - 1 < n)
      throw IoError(_path, at, "face announces " + std::to_string(n) + " vertices, the line has " + std::to_string(l.second.size() - 1));
    std::vector<long> f;
    f.reserve(std::size_t(n));
    for (long k = 1; k <= n; ++k) {
      const long v = integer(l.second[std::size_t(k)]);
      if (v < 0 || v >= nv)
        throw IoError(_path, at, "face refers to vertex " + std::to_string(v) + " of " + std::to_string(nv));
      f.push_back(v);
    }
    d.faces.push_back(std::move(f));
  }
  _ascii = true;
  return d;
}

/// OBJ, read by the project itself (OpenMesh's reader aborts on an assertion for a face line
/// without a usable vertex reference): "v x y z" in double precision and "f a b c ..." with
/// references "i", "i/t", "i//n" or "i/t/n", negative ones counting back from the vertices
/// read so far. Every other line (vt, vn, g, o, s, usemtl, l, ...) is skipped.
inline PolygonSoup parse_obj(const std::string& _path, const std::string& _data) {
  PolygonSoup d;
  std::vector<int> face_line;
  for (auto& l : tool_token_lines(_data, true)) {
    const std::string at = "line " + std::to_string(l.first);
    if (l.second[0] == "v") {
      if (l.second.size() < 4) throw IoError(_path, at, "vertex needs 3 coordinates");
      d.vertices.emplace_back(tool_parse_coord(_path, l.first, l.second[1]), tool_parse_coord(_path, l.first, l.second[2]),
                              tool_parse_coord(_path, l.first, l.second[3]));
    } else if (l.second[0] == "f") {
      if (l.second.size() < 4) throw IoError(_path, at, "face needs at least 3 vertices");
      std::vector<long> f;
      for (std::size_t k = 1; k < l.second.size(); ++k) {
        const std::string& t = l.second[k];
        const std::string ref = t.substr(0, t.find('/'));
        char* end = nullptr;
        errno = 0;
        const long i = std::strtol(ref.c_str(), &end, 10);
        if (ref.empty() || *end != '\0' || errno == ERANGE || i == 0)
          throw IoError(_path, at, "bad vertex reference '" + t + "'");
        // negative: relative to the vertices read so far (-1 is the last one)
        f.push_back(i > 0 ? i - 1 : long(d.vertices.size()) + i);
      }
      d.faces.push_back(std::move(f));
      face_line.push_back(l.first);
    }
  }
  for (std::size_t k = 0; k < d.faces.size(); ++k)
    for (long i : d.faces[k])
      if (i < 0 || i >= long(d.vertices.size()))
        throw IoError(_path, "line " + std::to_string(face_line[k]),
                      "face refers to vertex " + std::to_string(i + 1) + " of " + std::to_string(d.vertices.size()));
  return d;
}

/// PLY, read by the project itself (OpenMesh's reader loops forever on some edited format
/// lines, crashes on some element lines, and runs for minutes on a face with a huge vertex
/// count): ASCII and binary (both byte orders), elements in any order, every count bounded by
/// the bytes or words left. Takes x, y, z of "vertex" (in double precision) and the list
/// "vertex_indices" (or "vertex_index") of "face"; everything else is read past.
inline PolygonSoup parse_ply(const std::string& _path, const std::string& _data) {
  auto lines = tool_token_lines(_data, false);
  if (lines.empty() || lines[0].second[0] != "ply")
    throw IoError(_path, "line 1", "not a PLY file (no 'ply' magic)");
  std::size_t i = 1, end_header = 0;
  bool ascii = false;
  struct Prop { std::string name, type, count_type; bool list = false; };
  struct Elem { std::string name; long n; std::vector<Prop> props; };
  bool little = true;
  std::vector<Elem> elems;
  // The header is checked line by line before OpenMesh sees it: its reader loops forever on
  // some edited format lines and crashes on some edited element lines.
  auto is_type = [](const std::string& _t) {
    static const char* const types[] = {"char", "uchar", "short", "ushort", "int", "uint", "float", "double",
                                        "int8", "uint8", "int16", "uint16", "int32", "uint32", "float32", "float64"};
    for (const char* k : types) if (_t == k) return true;
    return false;
  };
  bool have_format = false;
  for (; i < lines.size(); ++i) {
    const auto& t = lines[i].second;
    auto bad = [&](const std::string& _why) {
      std::string l;
      for (const auto& w : t) l += (l.empty() ? "" : " ") + w;
      throw IoError(_path, "line " + std::to_string(lines[i].first), "bad PLY header line " + quote_text(l) + ": " + _why);
    };
    if (t[0] == "end_header") { end_header = i; break; }
    if (t[0] == "comment" || t[0] == "obj_info") continue;
    if (t[0] == "format") {
      if (have_format || i != 1) bad("the format line comes once, right after 'ply'");
      if (t.size() != 3 || t[2] != "1.0" || (t[1] != "ascii" && t[1] != "binary_little_endian" && t[1] != "binary_big_endian"))
        bad("expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
      have_format = true;
      ascii = t[1] == "ascii";
      little = t[1] != "binary_big_endian";
    } else if (t[0] == "element") {
      if (t.size() != 3) bad("expected 'element NAME COUNT'");
      Elem e;
      e.name = t[1];
      std::size_t pos = 0;
      try { e.n = std::stol(t[2], &pos); } catch (...) { pos = 0; }
      if (pos != t[2].size() || e.n < 0) bad("bad element count '" + t[2] + "'");
      if (std::size_t(e.n) > _data.size()) bad("more elements than the file has bytes");
      elems.push_back(e);
    } else if (t[0] == "property") {
      if (elems.empty()) bad("a property before any element");
      if (t.size() == 5 && t[1] == "list") {
        if (!is_type(t[2]) || !is_type(t[3])) bad("unknown list types");
        if (t[2] == "float" || t[2] == "double" || t[2] == "float32" || t[2] == "float64") bad("a list count must be an integer type");
        elems.back().props.push_back({t[4], t[3], t[2], true});
      } else if (t.size() != 3 || !is_type(t[1])) {
        bad("expected 'property TYPE NAME' or 'property list TYPE TYPE NAME'");
      } else {
        elems.back().props.push_back({t[2], t[1], "", false});
      }
    } else {
      bad("unknown keyword " + quote_text(t[0]));
    }
  }
  if (!have_format && end_header != 0) throw IoError(_path, "line 2", "PLY header without a format line");
  if (end_header == 0) throw IoError(_path, "header", "truncated PLY: no end_header");
  // ---- the body: a word stream (ASCII) or a byte cursor (binary) ----
  auto type_size = [](const std::string& _t) -> std::size_t {
    if (_t == "char" || _t == "uchar" || _t == "int8" || _t == "uint8") return 1;
    if (_t == "short" || _t == "ushort" || _t == "int16" || _t == "uint16") return 2;
    if (_t == "double" || _t == "float64") return 8;
    return 4;
  };
  std::size_t pos = 0;  // binary: byte offset of the body
  std::vector<std::pair<int, std::string>> words;  // ASCII: (line, word) after end_header
  if (ascii) {
    for (std::size_t k = end_header + 1; k < lines.size(); ++k)
      for (const auto& w : lines[k].second) words.emplace_back(lines[k].first, w);
  } else {
    const std::size_t e = _data.find("end_header");
    pos = _data.find('\n', e);
    if (e == std::string::npos || pos == std::string::npos) throw IoError(_path, "header", "truncated PLY: no end_header");
    ++pos;
  }
  std::size_t wi = 0;
  auto where = [&]() {
    return ascii ? "line " + std::to_string(wi < words.size() ? words[wi].first : (lines.empty() ? 0 : lines.back().first))
                 : "byte " + std::to_string(pos);
  };
  // one value of type _t, as a double (integers exactly up to 2^53)
  auto value = [&](const std::string& _t) -> double {
    if (ascii) {
      if (wi >= words.size()) throw IoError(_path, where(), "truncated PLY: the data ends early");
      const auto& w = words[wi++];
      char* end = nullptr;
      const double x = std::strtod(w.second.c_str(), &end);
      if (end == w.second.c_str() || *end != '\0') throw IoError(_path, "line " + std::to_string(w.first), "bad number '" + w.second + "'");
      return x;
    }
    const std::size_t n = type_size(_t);
    if (pos + n > _data.size()) throw IoError(_path, where(), "truncated PLY: the data ends early");
    unsigned char b[8];
    for (std::size_t k = 0; k < n; ++k) b[k] = static_cast<unsigned char>(_data[pos + (little ? k : n - 1 - k)]);
    pos += n;
    if (_t == "float" || _t == "float32") { float f; std::memcpy(&f, b, 4); return f; }
    if (_t == "double" || _t == "float64") { double d; std::memcpy(&d, b, 8); return d; }
    std::uint64_t u = 0;
    for (std::size_t k = 0; k < n; ++k) u |= std::uint64_t(b[k]) << (8 * k);
    const bool is_signed = _t[0] != 'u';
    if (is_signed && (u >> (8 * n - 1)) & 1) return double(std::int64_t(u) - (std::int64_t(1) << (8 * n - 1)) * 2);
    return double(u);
  };
  auto items_left = [&](const std::string& _t) {
    return ascii ? words.size() - wi : (_data.size() - pos) / type_size(_t);
  };
  PolygonSoup d;
  std::size_t n_vertex = 0;
  bool have_vertex = false;
  for (const Elem& e : elems) {
    const bool is_vertex = e.name == "vertex", is_face = e.name == "face";
    int ix = -1, iy = -1, iz = -1, il = -1;
    for (int k = 0; k < int(e.props.size()); ++k) {
      const Prop& pr = e.props[std::size_t(k)];
      if (!pr.list && pr.name == "x") ix = k;
      if (!pr.list && pr.name == "y") iy = k;
      if (!pr.list && pr.name == "z") iz = k;
      if (pr.list && (pr.name == "vertex_indices" || pr.name == "vertex_index")) il = k;
    }
    if (is_vertex) {
      if (ix < 0 || iy < 0 || iz < 0) throw IoError(_path, "header", "PLY vertex element without x, y and z");
      have_vertex = true;
      n_vertex = std::size_t(e.n);
      d.vertices.reserve(n_vertex);
    }
    if (is_face && il < 0) throw IoError(_path, "header", "PLY face element without a vertex_indices list");
    for (long r = 0; r < e.n; ++r) {
      Vec3 p = Vec3::Zero();
      for (int k = 0; k < int(e.props.size()); ++k) {
        const Prop& pr = e.props[std::size_t(k)];
        if (!pr.list) {
          if (is_vertex && (k == ix || k == iy || k == iz)) {
            double x;
            if (ascii && wi < words.size()) {  // with the word and its line on a bad one
              x = tool_parse_coord(_path, words[wi].first, words[wi].second);
              ++wi;
            } else {
              x = value(pr.type);
              if (!std::isfinite(x)) throw IoError(_path, where(), "non-finite coordinate (NaN or inf)");
            }
            p[k == ix ? 0 : k == iy ? 1 : 2] = x;
          } else {
            (void)value(pr.type);
          }
          continue;
        }
        const double c = value(pr.count_type);
        if (!(c >= 0) || c != std::floor(c) || c > double(items_left(pr.type)))
          throw IoError(_path, where(), "bad list length " + std::to_string(c) + " (more items than the file has left)");
        const std::size_t n = std::size_t(c);
        if (is_face && k == il) {
          if (n < 3) throw IoError(_path, where(), "face with " + std::to_string(n) + " vertices (needs at least 3)");
          std::vector<long> f(n);
          for (std::size_t q = 0; q < n; ++q) {
            const double v = value(pr.type);
            if (!(v >= 0) || v != std::floor(v) || v > 9e15) throw IoError(_path, where(), "bad vertex index " + std::to_string(v));
            f[q] = long(v);
          }
          d.faces.push_back(std::move(f));
        } else {
          for (std::size_t q = 0; q < n; ++q) (void)value(pr.type);
        }
      }
      if (is_vertex) d.vertices.push_back(p);
    }
  }
  if (!have_vertex) throw IoError(_path, "header", "PLY without a vertex element");
  for (const auto& f : d.faces)
    for (long v : f)
      if (std::size_t(v) >= n_vertex)
        throw IoError(_path, "", "face refers to vertex " + std::to_string(v) + " of " + std::to_string(n_vertex));
  return d;
}

} // namespace detail

/// Parses a tool surface held in memory; `_path` names it in errors and its extension gives
/// the format (the fuzz target calls this one). Throws IoError("<file>: <where>: <reason>") on
/// unusable data. STL vertices are merged by OpenMesh (equal coordinates), so the surface is
/// connected. STL stores floats (single precision); OFF, OBJ and ASCII PLY coordinates keep
/// their doubles.
inline ToolMesh read_tool_data(const std::string& _path, const std::string& data, ReadToolInfo* _info = nullptr) {
  detail::register_tool_readers();
  if (data.empty()) throw IoError(_path, "", "empty file");

  const std::string ext = detail::tool_lower_ext(_path);
  std::string fmt;
  if (ext == "stl" || ext == "stla" || ext == "stlb") fmt = "STL";
  else if (ext == "off") fmt = "OFF";
  else if (ext == "obj") fmt = "OBJ";
  else if (ext == "ply") fmt = "PLY";
  else
    throw IoError(_path, "", "unsupported format '." + ext + "' (expected .stl, .off, .obj or .ply)");

  bool binary_stl = false;
  if (fmt == "STL") binary_stl = detail::precheck_stl(_path, data);
  if (fmt != "STL" && data.find_first_not_of(" \t\r\n") == std::string::npos)
    throw IoError(_path, "", "empty file (only white space)");
  // OpenMesh parses OFF/OBJ/PLY coordinates as float: keep the file's doubles (also catches NaN
  // by line number, and junk headers OpenMesh would choke on).
  detail::PolygonSoup own;       // OBJ and ASCII OFF: parsed here, OpenMesh never sees them
  bool own_parse = false;
  if (fmt == "OFF") {
    own = detail::parse_off(_path, data, own_parse);
  } else if (fmt == "OBJ") {
    own = detail::parse_obj(_path, data);
    own_parse = true;
  } else if (fmt == "PLY") {
    own = detail::parse_ply(_path, data);
    own_parse = true;
  }

  ToolMesh mesh;
  detail::ToolImporter importer(mesh);
  OpenMesh::IO::Options opt;
  if (binary_stl) opt += OpenMesh::IO::Options::Binary;
  // Parse from memory with an explicit extension: the file is read once and STL's type is ours.
  std::istringstream is(data);
  bool ok = false;
  // OpenMesh reports problems on its own streams (add_face's "patch re-linking failed", its
  // readers' messages); ours are the IoErrors (one line per run)
  const detail::QuietOpenMesh quiet;
  if (own_parse) {
    // the project's own parse, straight into the importer
    std::vector<OpenMesh::VertexHandle> vh;
    vh.reserve(own.vertices.size());
    for (const Vec3& p : own.vertices) vh.push_back(importer.add_vertex(OpenMesh::Vec3d(p[0], p[1], p[2])));
    for (const auto& f : own.faces) {
      std::vector<OpenMesh::VertexHandle> fv;
      for (long i : f) fv.push_back(vh[std::size_t(i)]);
      importer.add_face(fv);
    }
    ok = true;
  } else try {
    ok = OpenMesh::IO::IOManager().read(is, fmt == "STL" ? "stl" : ext, importer, opt);
  } catch (const std::exception& e) {
    throw IoError(_path, "", "cannot parse as " + fmt + ": " + e.what());
  }
  if (!ok) throw IoError(_path, "", "cannot parse as " + fmt + " (unreadable or corrupt file)");
  if (importer.n_invalid > 0)
    throw IoError(_path, "", std::to_string(importer.n_invalid) + " faces refer to missing vertices");


  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw IoError(_path, "vertex " + std::to_string(v.idx()),
                    "non-finite coordinate (NaN or inf)");
  }
  if (mesh.n_faces() == 0)
    throw IoError(_path, "", "no faces (" + std::to_string(mesh.n_vertices()) +
                                 " vertices, no triangles): not a " + fmt + " surface");

  mesh.update_face_normals();
  if (_info) {
    ReadToolInfo& i = *_info;
    i = ReadToolInfo();
    i.format = fmt;
    i.binary = binary_stl;
    i.n_split_faces = importer.n_split;
    if (fmt == "STL") {
      i.n_file_faces = binary_stl ? std::size_t(detail::tool_le_u32(
                                        reinterpret_cast<const unsigned char*>(data.data()) + 80))
                                  : detail::tool_count_facets(data);
      // OpenMesh's STL reader drops repeated-corner triangles itself: they never reach us.
      i.n_dropped_repeated = i.n_file_faces > importer.n_input ? i.n_file_faces - importer.n_input : 0;
      i.n_dropped_repeated += importer.n_dropped;
    } else {
      i.n_file_faces = importer.n_input;
      i.n_dropped_repeated = importer.n_dropped;
    }
  }
  return mesh;
}

/// Loads a tool surface from a file (see read_tool_data).
inline ToolMesh read_tool(const std::string& _path, ReadToolInfo* _info = nullptr) {
  // refuses FIFOs, devices and links to them, as the mesh reader does (no hang on /dev/zero)
  return read_tool_data(_path, detail::read_whole_file(_path), _info);
}

} // namespace hexcut
