#pragma once
/// \file ReadTool.hh
/// read_tool(): load a tool surface (STL ascii/binary, OFF, OBJ, PLY) through OpenMesh::IO.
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

  // Recorded in file order, so that double-precision coordinates can be put back afterwards.
  VHandle add_vertex(const OpenMesh::Vec3f& _p) override { return record(Base::add_vertex(_p)); }
  VHandle add_vertex(const OpenMesh::Vec3d& _p) override { return record(Base::add_vertex(_p)); }
  VHandle add_vertex() override { return record(Base::add_vertex()); }  // PLY: then set_point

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
  std::vector<VHandle> file_vertices;                ///< vertices in file order
  std::vector<std::pair<VHandle, VHandle>> copies;   ///< (copy, original) made for split faces

  /// Replaces the (float) coordinates OpenMesh parsed by the file's full-precision ones.
  void set_precise_points(const std::vector<Vec3>& _p) {
    if (_p.size() != file_vertices.size()) return;  // the parsers disagree: keep OpenMesh's
    for (std::size_t i = 0; i < _p.size(); ++i)
      m_.set_point(file_vertices[i], ToolMesh::Point(_p[i][0], _p[i][1], _p[i][2]));
    for (auto& c : copies) m_.set_point(c.first, m_.point(c.second));
  }

private:
  VHandle record(VHandle _v) {
    file_vertices.push_back(_v);
    return _v;
  }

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
    copies.emplace_back(a, _a);
    copies.emplace_back(b, _b);
    copies.emplace_back(c, _c);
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

/// OFF vertices in double precision; validates the header (OpenMesh may allocate wildly on junk).
inline std::vector<Vec3> parse_off_vertices(const std::string& _path, const std::string& _data,
                                            bool& _precise) {
  auto lines = tool_token_lines(_data, true);
  _precise = false;
  if (lines.empty()) throw IoError(_path, "", "empty file (only comments or white space)");
  const std::string& head = lines[0].second[0];
  if (head.size() < 3 || head.compare(head.size() - 3, 3, "OFF") != 0)
    throw IoError(_path, "line " + std::to_string(lines[0].first),
                  "not an OFF file (header '" + head + "')");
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
  std::vector<Vec3> p;
  p.reserve(std::size_t(nv));
  for (long i = 0; i < nv; ++i) {
    const auto& l = lines[li + std::size_t(i)];
    if (l.second.size() < 3)
      throw IoError(_path, "line " + std::to_string(l.first), "vertex needs 3 coordinates");
    p.emplace_back(tool_parse_coord(_path, l.first, l.second[0]), tool_parse_coord(_path, l.first, l.second[1]),
                   tool_parse_coord(_path, l.first, l.second[2]));
  }
  // Homogeneous/n-dimensional variants: OpenMesh converts them, we do not second-guess.
  _precise = head.find('4') == std::string::npos && head.find('n') == std::string::npos;
  return p;
}

inline std::vector<Vec3> parse_obj_vertices(const std::string& _path, const std::string& _data) {
  std::vector<Vec3> p;
  for (auto& l : tool_token_lines(_data, true)) {
    if (l.second[0] != "v") continue;
    if (l.second.size() < 4)
      throw IoError(_path, "line " + std::to_string(l.first), "vertex needs 3 coordinates");
    p.emplace_back(tool_parse_coord(_path, l.first, l.second[1]), tool_parse_coord(_path, l.first, l.second[2]),
                   tool_parse_coord(_path, l.first, l.second[3]));
  }
  return p;
}

/// ASCII PLY vertices (first element "vertex" with scalar properties only); else empty, and
/// OpenMesh's single-precision values stay. Also refuses a header without end_header.
inline std::vector<Vec3> parse_ply_vertices(const std::string& _path, const std::string& _data) {
  auto lines = tool_token_lines(_data, false);
  if (lines.empty() || lines[0].second[0] != "ply")
    throw IoError(_path, "line 1", "not a PLY file (no 'ply' magic)");
  std::size_t i = 1, end_header = 0;
  bool ascii = false;
  struct Elem { std::string name; long n; std::vector<std::string> props; bool scalar = true; };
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
      throw IoError(_path, "line " + std::to_string(lines[i].first), "bad PLY header line '" + l + "': " + _why);
    };
    if (t[0] == "end_header") { end_header = i; break; }
    if (t[0] == "comment" || t[0] == "obj_info") continue;
    if (t[0] == "format") {
      if (have_format || i != 1) bad("the format line comes once, right after 'ply'");
      if (t.size() != 3 || t[2] != "1.0" || (t[1] != "ascii" && t[1] != "binary_little_endian" && t[1] != "binary_big_endian"))
        bad("expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
      have_format = true;
      ascii = t[1] == "ascii";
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
        elems.back().scalar = false;
      } else if (t.size() != 3 || !is_type(t[1])) {
        bad("expected 'property TYPE NAME' or 'property list TYPE TYPE NAME'");
      }
      elems.back().props.push_back(t.back());
    } else {
      bad("unknown keyword '" + t[0] + "'");
    }
  }
  if (!have_format && end_header != 0) throw IoError(_path, "line 2", "PLY header without a format line");
  if (end_header == 0) throw IoError(_path, "header", "truncated PLY: no end_header");
  if (!ascii || elems.empty() || elems[0].name != "vertex" || !elems[0].scalar) return {};
  int ix = -1, iy = -1, iz = -1;
  for (int k = 0; k < int(elems[0].props.size()); ++k) {
    if (elems[0].props[k] == "x") ix = k;
    if (elems[0].props[k] == "y") iy = k;
    if (elems[0].props[k] == "z") iz = k;
  }
  if (ix < 0 || iy < 0 || iz < 0) return {};
  if (lines.size() < end_header + 1 + std::size_t(elems[0].n))
    throw IoError(_path, "line " + std::to_string(lines.back().first),
                  "truncated PLY: fewer than " + std::to_string(elems[0].n) + " vertex lines");
  std::vector<Vec3> p;
  for (long k = 0; k < elems[0].n; ++k) {
    const auto& l = lines[end_header + 1 + std::size_t(k)];
    const int need = std::max(ix, std::max(iy, iz));
    if (int(l.second.size()) <= need)
      throw IoError(_path, "line " + std::to_string(l.first), "vertex line too short");
    p.emplace_back(tool_parse_coord(_path, l.first, l.second[ix]), tool_parse_coord(_path, l.first, l.second[iy]),
                   tool_parse_coord(_path, l.first, l.second[iz]));
  }
  return p;
}

} // namespace detail

/// Loads a tool surface. Throws IoError("<file>: <where>: <reason>") on unusable files.
/// STL vertices are merged by OpenMesh (equal coordinates), so the surface is connected.
/// STL stores floats (single precision); OFF, OBJ and ASCII PLY coordinates keep their doubles.
inline ToolMesh read_tool(const std::string& _path, ReadToolInfo* _info = nullptr) {
  detail::register_tool_readers();

  // refuses FIFOs, devices and links to them, as the mesh reader does (no hang on /dev/zero)
  std::string data = detail::read_whole_file(_path);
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
  std::vector<Vec3> precise;
  if (fmt == "OFF") {
    bool usable = false;
    precise = detail::parse_off_vertices(_path, data, usable);
    if (!usable) precise.clear();
  } else if (fmt == "OBJ") {
    precise = detail::parse_obj_vertices(_path, data);
  } else if (fmt == "PLY") {
    precise = detail::parse_ply_vertices(_path, data);
  }

  ToolMesh mesh;
  detail::ToolImporter importer(mesh);
  OpenMesh::IO::Options opt;
  if (binary_stl) opt += OpenMesh::IO::Options::Binary;
  // Parse from memory with an explicit extension: the file is read once and STL's type is ours.
  std::istringstream is(data);
  bool ok = false;
  try {
    // OpenMesh reports problems on its own streams; ours are the IoErrors (one line per run)
    struct Quiet {
      Quiet() { omerr().disable(); omout().disable(); omlog().disable(); }
      ~Quiet() { omerr().enable(); omout().enable(); omlog().enable(); }
    } quiet;
    ok = OpenMesh::IO::IOManager().read(is, fmt == "STL" ? "stl" : ext, importer, opt);
  } catch (const std::exception& e) {
    throw IoError(_path, "", "cannot parse as " + fmt + ": " + e.what());
  }
  if (!ok) throw IoError(_path, "", "cannot parse as " + fmt + " (unreadable or corrupt file)");
  if (importer.n_invalid > 0)
    throw IoError(_path, "", std::to_string(importer.n_invalid) + " faces refer to missing vertices");

  if (!precise.empty()) importer.set_precise_points(precise);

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

} // namespace hexcut
