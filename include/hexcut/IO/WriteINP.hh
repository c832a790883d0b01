#pragma once
/// \file WriteINP.hh
/// Abaqus / CalculiX input deck writer, the mesh part: *NODE, one *ELEMENT block of
/// MeshData::element_type (C3D8 when empty) in element set EALL, an *ELSET per named volume
/// group ("gmsh:physical" with a name) and per element set, an *NSET per node set and a
/// *SURFACE (TYPE=ELEMENT, faces S1..S6) per side set. Ids are 1-based in index order.
/// Point and cell data arrays have no place in a deck and are not written.
///
///   hexcut::write_inp("part.inp", mesh_data);
#include <hexcut/IO/IOCommon.hh>
#include <hexcut/IO/MeshData.hh>
#include <cctype>

namespace hexcut {
namespace detail {

/// Abaqus names: letters, digits, '_' (others become '_'), starting with a letter.
inline std::string inp_name(const std::string& _s) {
  std::string o;
  for (char c : _s) o += (std::isalnum(static_cast<unsigned char>(c)) || c == '_') ? c : '_';
  if (o.empty() || !std::isalpha(static_cast<unsigned char>(o[0]))) o = "S_" + o;
  return o;
}

/// A real in at most 20 characters: CalculiX reads each field of a card into 20 characters and
/// refuses a longer one (-1.734723475976807e-18 is 22). The shortest round-trip form when it
/// fits, else scientific with as many digits as fit (13 significant at worst: -d.dddddddddddde+308).
inline void append_inp_real(std::string& _out, double _v) {
  char buf[40];
  auto r = std::to_chars(buf, buf + sizeof buf, _v);
  for (int p = 16; r.ptr - buf > 20 && p > 0; --p) r = std::to_chars(buf, buf + sizeof buf, _v, std::chars_format::scientific, p);
  _out.append(buf, r.ptr);
}

inline void inp_id_lines(std::string& _out, const std::vector<int>& _ids) {
  for (size_t i = 0; i < _ids.size(); ++i) {
    append_int(_out, _ids[i] + 1);
    _out += (i % 16 == 15 || i + 1 == _ids.size()) ? "\n" : ", ";
  }
}

}  // namespace detail

inline void write_inp(const std::string& _path, const MeshData& _m) {
  detail::check_for_write(_path, _m);
  detail::AtomicFile f(_path);
  std::string& out = f.buf();
  out += "*HEADING\nhexcut\n*NODE\n";
  for (size_t i = 0; i < _m.points.size(); ++i) {
    detail::append_int(out, static_cast<long long>(i + 1));
    for (int k = 0; k < 3; ++k) { out += ", "; detail::append_inp_real(out, _m.points[i][k]); }
    out += '\n';
  }
  const std::string type = _m.element_type.empty() ? "C3D8" : _m.element_type;
  out += "*ELEMENT, TYPE=" + type + ", ELSET=EALL\n";
  for (size_t c = 0; c < _m.hexes.size(); ++c) {
    detail::append_int(out, static_cast<long long>(c + 1));
    for (int i = 0; i < 8; ++i) { out += ", "; detail::append_int(out, _m.hexes[c][i] + 1); }
    out += '\n';
  }
  // named volume groups
  for (const auto& a : _m.cell_data) {
    if (a.name != "gmsh:physical" || a.n_components != 1) continue;
    for (const auto& g : _m.group_names) {
      if (g.dim != 3) continue;
      std::vector<int> ids;
      for (size_t c = 0; c < a.values.size(); ++c) if (int(a.values[c]) == g.tag) ids.push_back(int(c));
      if (ids.empty()) continue;
      out += "*ELSET, ELSET=" + detail::inp_name(g.name) + "\n";
      detail::inp_id_lines(out, ids);
    }
  }
  for (const auto& s : _m.element_sets) {
    if (s.cells.empty()) continue;
    out += "*ELSET, ELSET=" + detail::inp_name(s.name) + "\n";
    detail::inp_id_lines(out, s.cells);
  }
  for (const auto& s : _m.node_sets) {
    if (s.nodes.empty()) continue;
    out += "*NSET, NSET=" + detail::inp_name(s.name) + "\n";
    detail::inp_id_lines(out, s.nodes);
  }
  for (const auto& s : _m.side_sets) {
    if (s.sides.empty()) continue;
    out += "*SURFACE, NAME=" + detail::inp_name(s.name) + ", TYPE=ELEMENT\n";
    for (const auto& sd : s.sides) {
      if (sd[0] < 0 || size_t(sd[0]) >= _m.hexes.size() || sd[1] < 0 || sd[1] > 5)
        throw IoError(_path, "side set '" + s.name + "'", "side out of range, not written");
      detail::append_int(out, sd[0] + 1);
      out += ", S";
      detail::append_int(out, sd[1] + 1);
      out += '\n';
    }
  }
  f.commit();
}

}  // namespace hexcut
