#pragma once
/// \file ReadINP.hh
/// Abaqus / CalculiX input deck reader, the mesh part: *NODE, *ELEMENT of the C3D8 family
/// (C3D8, C3D8R, C3D8I, C3D8H, ...; the first type is kept in MeshData::element_type), *NSET and
/// *ELSET (listed or GENERATE), *SURFACE of TYPE=ELEMENT (element or element set, face S1..S6).
/// Other keywords (materials, steps, ...) are skipped; any other element type is refused.
/// Node and element ids may be any positive integers; they become 0-based indices in file order.
///
///   MeshData m = hexcut::read_inp("part.inp");
#include <hexcut/IO/IOCommon.hh>
#include <hexcut/IO/MeshData.hh>
#include <cctype>
#include <map>
#include <unordered_map>

namespace hexcut {
namespace detail {

inline std::string inp_trim(std::string_view _s) {
  size_t a = 0, b = _s.size();
  while (a < b && is_space(_s[a])) ++a;
  while (b > a && is_space(_s[b - 1])) --b;
  return std::string(_s.substr(a, b - a));
}

inline std::string inp_upper(std::string _s) {
  for (char& c : _s) if (c >= 'a' && c <= 'z') c = char(c - 'a' + 'A');
  return _s;
}

/// The comma-separated fields of one data line.
inline std::vector<std::string> inp_fields(std::string_view _line) {
  std::vector<std::string> out;
  size_t a = 0;
  for (size_t i = 0; i <= _line.size(); ++i)
    if (i == _line.size() || _line[i] == ',') { out.push_back(inp_trim(_line.substr(a, i - a))); a = i + 1; }
  while (!out.empty() && out.back().empty()) out.pop_back();  // a trailing comma
  return out;
}

/// A keyword line's parameter (NAME=value, case-insensitive name), "" if absent.
inline std::string inp_param(const std::vector<std::string>& _kw, const std::string& _name) {
  for (size_t i = 1; i < _kw.size(); ++i) {
    const auto eq = _kw[i].find('=');
    if (eq != std::string::npos && inp_upper(inp_trim(std::string_view(_kw[i]).substr(0, eq))) == _name)
      return inp_trim(std::string_view(_kw[i]).substr(eq + 1));
  }
  return "";
}
inline bool inp_flag(const std::vector<std::string>& _kw, const std::string& _name) {
  for (size_t i = 1; i < _kw.size(); ++i) if (inp_upper(_kw[i]) == _name) return true;
  return false;
}

}  // namespace detail

/// Parses a deck held in memory; `_path` names it in errors.
inline MeshData read_inp_data(const std::string& _path, const std::string& buf) {
  MeshData m;
  std::unordered_map<long long, int> node_of, cell_of;
  std::map<std::string, size_t> nset_at, elset_at;
  size_t line_no = 0, pos = 0;
  auto fail = [&](const std::string& _why) -> void { throw IoError(_path, "line " + std::to_string(line_no), _why); };
  auto to_id = [&](const std::string& _s) {
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(_s.c_str(), &end, 10);
    if (_s.empty() || *end != '\0' || errno != 0 || v <= 0) fail("expected a positive integer id, got '" + _s + "'");
    return v;
  };
  auto to_real = [&](const std::string& _s) {
    char* end = nullptr;
    const double v = std::strtod(_s.c_str(), &end);
    if (_s.empty() || *end != '\0') fail("expected a number, got '" + _s + "'");
    if (!std::isfinite(v)) fail("non-finite coordinate '" + _s + "'");
    return v;
  };
  enum class Block { None, Node, Element, Nset, Elset, Surface, Other } block = Block::None;
  std::string set_name;
  bool generate = false;
  std::vector<long long> pending;  // an element's ids, which may continue on the next line
  long long pending_id = 0;
  std::vector<std::string> pending_sets;  // ELSET= of the current *ELEMENT block
  auto set_index = [&](std::map<std::string, size_t>& _at, auto& _sets, const std::string& _n) {
    auto it = _at.find(_n);
    if (it != _at.end()) return it->second;
    _sets.push_back({_n, {}});
    return _at[_n] = _sets.size() - 1;
  };
  while (pos < buf.size()) {
    size_t e = buf.find('\n', pos);
    if (e == std::string::npos) e = buf.size();
    std::string_view line(buf.data() + pos, e - pos);
    pos = e + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::string t = detail::inp_trim(line);
    if (t.empty() || t.rfind("**", 0) == 0) continue;
    if (t[0] == '*') {
      if (!pending.empty()) fail("element " + std::to_string(pending_id) + " has " + std::to_string(pending.size()) + " nodes, not 8");
      const auto kw = detail::inp_fields(t);
      const std::string key = detail::inp_upper(kw[0]);
      generate = detail::inp_flag(kw, "GENERATE");
      if (key == "*NODE") {
        block = Block::Node;
        set_name = detail::inp_param(kw, "NSET");  // *NODE, NSET=name puts the nodes in a set
        if (!set_name.empty()) set_index(nset_at, m.node_sets, set_name);
      }
      else if (key == "*ELEMENT") {
        const std::string type = detail::inp_upper(detail::inp_param(kw, "TYPE"));
        if (type.rfind("C3D8", 0) != 0 || type.size() > 5)
          fail("element type '" + (type.empty() ? std::string("(none)") : type) + "' is not a hexahedron (C3D8, C3D8R, C3D8I, C3D8H)");
        if (m.element_type.empty()) m.element_type = type;
        block = Block::Element;
        pending_sets.clear();
        const std::string es = detail::inp_param(kw, "ELSET");
        if (!es.empty()) pending_sets.push_back(es);
      } else if (key == "*NSET") {
        set_name = detail::inp_param(kw, "NSET");
        if (set_name.empty()) fail("*NSET without NSET=");
        set_index(nset_at, m.node_sets, set_name);
        block = Block::Nset;
      } else if (key == "*ELSET") {
        set_name = detail::inp_param(kw, "ELSET");
        if (set_name.empty()) fail("*ELSET without ELSET=");
        set_index(elset_at, m.element_sets, set_name);
        block = Block::Elset;
      } else if (key == "*SURFACE") {
        set_name = detail::inp_param(kw, "NAME");
        const std::string type = detail::inp_upper(detail::inp_param(kw, "TYPE"));
        if (set_name.empty()) fail("*SURFACE without NAME=");
        if (!type.empty() && type != "ELEMENT") { block = Block::Other; continue; }  // node surfaces: not sides
        m.side_sets.push_back({set_name, {}});
        block = Block::Surface;
      } else block = Block::Other;
      continue;
    }
    const auto f = detail::inp_fields(t);
    switch (block) {
      case Block::Node: {
        if (f.size() < 3 || f.size() > 4) fail("a node line is 'id, x, y[, z]'");
        const long long id = to_id(f[0]);
        if (node_of.count(id)) fail("node " + std::to_string(id) + " defined twice");
        node_of[id] = int(m.points.size());
        if (!set_name.empty()) m.node_sets[nset_at[set_name]].nodes.push_back(int(m.points.size()));
        m.points.emplace_back(to_real(f[1]), to_real(f[2]), f.size() > 3 ? to_real(f[3]) : 0.0);
        break;
      }
      case Block::Element: {
        size_t k = 0;
        if (pending.empty()) {
          if (f.empty()) fail("an element line is 'id, node, node, ...'");
          pending_id = to_id(f[0]);
          k = 1;
        }
        for (; k < f.size(); ++k) pending.push_back(to_id(f[k]));
        if (pending.size() > 8) fail("element " + std::to_string(pending_id) + " has more than 8 nodes");
        if (pending.size() < 8) break;  // continues on the next line
        if (cell_of.count(pending_id)) fail("element " + std::to_string(pending_id) + " defined twice");
        std::array<int, 8> h;
        for (int i = 0; i < 8; ++i) {
          auto it = node_of.find(pending[i]);
          if (it == node_of.end()) fail("element " + std::to_string(pending_id) + ": node " + std::to_string(pending[i]) + " is not defined");
          h[i] = it->second;
        }
        cell_of[pending_id] = int(m.hexes.size());
        for (const auto& s : pending_sets) m.element_sets[set_index(elset_at, m.element_sets, s)].cells.push_back(int(m.hexes.size()));
        m.hexes.push_back(h);
        pending.clear();
        break;
      }
      case Block::Nset:
      case Block::Elset: {
        const bool nodes = block == Block::Nset;
        auto add = [&](long long _id) {
          auto& idx = nodes ? node_of : cell_of;
          auto it = idx.find(_id);
          if (it == idx.end()) fail(std::string(nodes ? "node " : "element ") + std::to_string(_id) + " in set '" + set_name + "' is not defined");
          if (nodes) m.node_sets[nset_at[set_name]].nodes.push_back(it->second);
          else m.element_sets[elset_at[set_name]].cells.push_back(it->second);
        };
        if (generate) {
          if (f.size() < 2 || f.size() > 3) fail("a GENERATE line is 'first, last[, step]'");
          const long long a = to_id(f[0]), b = to_id(f[1]), st = f.size() > 2 ? to_id(f[2]) : 1;
          if (b < a || (b - a) / st > 100000000) fail("bad GENERATE range");
          for (long long i = a; i <= b; i += st) add(i);
        } else {
          for (const auto& x : f) {
            if (x.empty()) continue;
            // a set may list other sets, never itself, and never grow past what the deck could
            // hold (sets of sets doubling each other would otherwise grow without bound)
            if (x == set_name) fail("set '" + set_name + "' lists itself");
            const size_t size = nodes ? m.node_sets[nset_at[set_name]].nodes.size() : m.element_sets[elset_at[set_name]].cells.size();
            if (size > 16 * (m.points.size() + m.hexes.size()) + 1000000) fail("set '" + set_name + "' grows too large");
            if (!nodes && elset_at.count(x) && !std::isdigit(static_cast<unsigned char>(x[0]))) {
              const auto src = m.element_sets[elset_at[x]].cells;  // a set of sets
              auto& dst = m.element_sets[elset_at[set_name]].cells;
              dst.insert(dst.end(), src.begin(), src.end());
            } else if (nodes && nset_at.count(x) && !std::isdigit(static_cast<unsigned char>(x[0]))) {
              const auto src = m.node_sets[nset_at[x]].nodes;
              auto& dst = m.node_sets[nset_at[set_name]].nodes;
              dst.insert(dst.end(), src.begin(), src.end());
            } else add(to_id(x));
          }
        }
        break;
      }
      case Block::Surface: {
        if (f.size() != 2) fail("a surface line is 'element or element set, S1..S6'");
        const std::string face = detail::inp_upper(f[1]);
        if (face.size() != 2 || face[0] != 'S' || face[1] < '1' || face[1] > '6') fail("face '" + f[1] + "' is not S1..S6");
        const int lf = face[1] - '1';
        auto& sides = m.side_sets.back().sides;
        if (!f[0].empty() && std::isdigit(static_cast<unsigned char>(f[0][0]))) {
          auto it = cell_of.find(to_id(f[0]));
          if (it == cell_of.end()) fail("element " + f[0] + " in surface '" + set_name + "' is not defined");
          sides.push_back({it->second, lf});
        } else {
          auto it = elset_at.find(f[0]);
          if (it == elset_at.end()) fail("element set '" + f[0] + "' in surface '" + set_name + "' is not defined");
          for (int c : m.element_sets[it->second].cells) sides.push_back({c, lf});
        }
        break;
      }
      case Block::None: fail("data before the first keyword");
      case Block::Other: break;
    }
  }
  if (!pending.empty()) fail("element " + std::to_string(pending_id) + " has " + std::to_string(pending.size()) + " nodes, not 8");
  if (m.hexes.empty()) throw IoError(_path, "end of file", "no C3D8 elements");
  detail::check_hexes(_path, m, [](size_t c) { return "element " + std::to_string(c + 1); });
  return m;
}

inline MeshData read_inp(const std::string& _path) { return read_inp_data(_path, detail::read_whole_file(_path)); }

}  // namespace hexcut
