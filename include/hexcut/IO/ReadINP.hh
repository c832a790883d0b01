#pragma once
/// \file ReadINP.hh
/// Abaqus / CalculiX input deck reader, the mesh part: *NODE, *ELEMENT of the 8-node hexahedra
/// (C3D8, C3D8R, C3D8H, C3D8RH, C3D8I, C3D8IH; the first type is kept in
/// MeshData::element_type), *NSET and *ELSET (listed or GENERATE), *SURFACE of TYPE=ELEMENT
/// (element or element set, face S1..S6), and *INCLUDE (read in place, from the deck's folder
/// and never outside it). Other keywords (materials, steps, ...) are skipped; any other
/// element type is refused.
/// Node and element ids may be any positive integers; they become 0-based indices in file order.
///
///   MeshData m = hexcut::read_inp("part.inp");
#include <hexcut/IO/IOCommon.hh>
#include <hexcut/IO/MeshData.hh>
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <functional>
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

/// A file a deck's *INCLUDE names: its text, and the name it is reported by (the
/// resolved path: also what tells an include cycle).
struct InpInclude {
  std::string name;
  std::string text;
};
/// Reads the file an *INCLUDE names (`_input`: as written after INPUT=), or throws IoError
/// to refuse it.
using InpIncludeReader = std::function<InpInclude(const std::string& _input)>;

namespace detail {

/// The *INCLUDE reader of a deck on disk: a name is resolved in the deck's folder (nested
/// includes too, as a solver run in that folder would), and refused unless the file it leads
/// to, after every link, lies inside that folder. Throws IoError with the reason.
inline InpInclude inp_include_from_folder(const std::filesystem::path& _deck_folder, const std::string& _input) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path folder = fs::canonical(_deck_folder, ec);
  if (ec) throw IoError(_input, "", "cannot resolve the deck's folder: " + ec.message());
  const fs::path real = fs::weakly_canonical(fs::path(_input).is_absolute() ? fs::path(_input) : folder / _input, ec);
  auto inside = [&](const fs::path& _f) {
    auto f = _f.begin();
    for (auto d = folder.begin(); d != folder.end(); ++d, ++f)
      if (f == _f.end() || *f != *d) return false;
    return f != _f.end();
  };
  if (ec || !inside(real))
    throw IoError(_input, "", "resolves to " + real.string() + ", outside the deck's folder " + folder.string() + "; refused");
  return {real.string(), read_whole_file(real.string())};
}

/// The deck parser: one keyword state across the deck and the files it includes (an
/// *INCLUDE is read where it stands, as if its lines were there).
class InpParser {
public:
  explicit InpParser(InpIncludeReader _include) : include_(std::move(_include)) {}

  /// Parses the lines of `_buf`, named `_path` in errors; `_depth` counts the *INCLUDEs
  /// around it.
  void parse(const std::string& _path, const std::string& _buf, int _depth);
  /// The mesh, once the whole deck is read (the checks that need all of it).
  MeshData finish();

private:
  enum class Block { None, Node, Element, Nset, Elset, Surface, Other };
  static constexpr int max_depth = 8;         ///< *INCLUDEs within *INCLUDEs
  static constexpr int max_includes = 1000;  ///< *INCLUDE lines in all

  [[noreturn]] void fail(const std::string& _why) const { throw IoError(*path_, "line " + std::to_string(line_no_), _why); }
  long long to_id(const std::string& _s) const;
  double to_real(const std::string& _s) const;
  std::size_t set_index(std::map<std::string, std::size_t>& _at, std::vector<NodeSet>& _sets, const std::string& _n);
  std::size_t set_index(std::map<std::string, std::size_t>& _at, std::vector<ElementSet>& _sets, const std::string& _n);
  void charge_set_entries(std::size_t _n);
  void keyword(const std::string& _t, int _depth);
  void include(const std::vector<std::string>& _kw, int _depth);
  void data(const std::vector<std::string>& _f);
  void node_line(const std::vector<std::string>& _f);
  void element_line(const std::vector<std::string>& _f);
  void set_line(const std::vector<std::string>& _f);
  void surface_line(const std::vector<std::string>& _f);

  InpIncludeReader include_;
  MeshData m_;
  std::unordered_map<long long, int> node_of_, cell_of_;
  std::map<std::string, std::size_t> nset_at_, elset_at_;
  const std::string* path_ = nullptr;  ///< the file being read
  std::size_t line_no_ = 0;
  std::vector<std::string> open_;      ///< the files being read, outermost first (cycles)
  int n_includes_ = 0;
  std::size_t set_entries_ = 0;        ///< entries of every set and surface so far
  Block block_ = Block::None;
  std::string set_name_;
  bool generate_ = false;
  std::vector<long long> pending_;     ///< an element's ids, which may continue on the next line
  long long pending_id_ = 0;
  std::vector<std::string> pending_sets_;  ///< ELSET= of the current *ELEMENT block
};

inline long long InpParser::to_id(const std::string& _s) const {
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(_s.c_str(), &end, 10);
  if (_s.empty() || *end != '\0' || errno != 0 || v <= 0) fail("expected a positive integer id, got '" + _s + "'");
  return v;
}

inline double InpParser::to_real(const std::string& _s) const {
  char* end = nullptr;
  const double v = std::strtod(_s.c_str(), &end);
  if (_s.empty() || *end != '\0') fail("expected a number, got '" + _s + "'");
  if (!std::isfinite(v)) fail("non-finite coordinate '" + _s + "'");
  return v;
}

inline std::size_t InpParser::set_index(std::map<std::string, std::size_t>& _at, std::vector<NodeSet>& _sets, const std::string& _n) {
  auto it = _at.find(_n);
  if (it != _at.end()) return it->second;
  _sets.push_back({_n, {}});
  return _at[_n] = _sets.size() - 1;
}
inline std::size_t InpParser::set_index(std::map<std::string, std::size_t>& _at, std::vector<ElementSet>& _sets,
                                        const std::string& _n) {
  auto it = _at.find(_n);
  if (it != _at.end()) return it->second;
  _sets.push_back({_n, {}});
  return _at[_n] = _sets.size() - 1;
}

/// Sets may list sets, and a surface a whole element set, so a short line can add many
/// entries: all of them together may be at most 64 per node and element (and a million
/// besides), so memory stays in proportion to the deck, however its lines repeat.
inline void InpParser::charge_set_entries(std::size_t _n) {
  const std::size_t limit = 64 * (m_.points.size() + m_.hexes.size()) + (std::size_t(1) << 20);
  set_entries_ += _n;
  if (set_entries_ > limit)
    fail("the deck's sets and surfaces grow too large: more than " + std::to_string(limit) + " entries for " +
         std::to_string(m_.points.size()) + " nodes and " + std::to_string(m_.hexes.size()) + " elements");
}

inline void InpParser::parse(const std::string& _path, const std::string& _buf, int _depth) {
  const std::string* outer_path = path_;
  const std::size_t outer_line = line_no_;
  path_ = &_path;
  line_no_ = 0;
  open_.push_back(_path);
  std::size_t pos = 0;
  while (pos < _buf.size()) {
    std::size_t e = _buf.find('\n', pos);
    if (e == std::string::npos) e = _buf.size();
    std::string_view line(_buf.data() + pos, e - pos);
    pos = e + 1;
    ++line_no_;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::string t = inp_trim(line);
    if (t.empty() || t.rfind("**", 0) == 0) continue;
    if (t[0] == '*') keyword(t, _depth);
    else data(inp_fields(t));
  }
  open_.pop_back();
  if (_depth == 0) return;  // finish() reports at the deck's last line
  path_ = outer_path;
  line_no_ = outer_line;
}

inline void InpParser::keyword(const std::string& _t, int _depth) {
  if (!pending_.empty()) fail("element " + std::to_string(pending_id_) + " has " + std::to_string(pending_.size()) + " nodes, not 8");
  const auto kw = inp_fields(_t);
  const std::string key = inp_upper(kw[0]);
  generate_ = inp_flag(kw, "GENERATE");
  if (key == "*INCLUDE") {
    include(kw, _depth);
  } else if (key == "*NODE") {
    block_ = Block::Node;
    set_name_ = inp_param(kw, "NSET");  // *NODE, NSET=name puts the nodes in a set
    if (!set_name_.empty()) set_index(nset_at_, m_.node_sets, set_name_);
  } else if (key == "*ELEMENT") {
    // the 8-node hexahedra: full or reduced integration, hybrid, incompatible modes
    static const char* const hexes[] = {"C3D8", "C3D8R", "C3D8H", "C3D8RH", "C3D8I", "C3D8IH"};
    const std::string type = inp_upper(inp_param(kw, "TYPE"));
    if (std::find(std::begin(hexes), std::end(hexes), type) == std::end(hexes))
      fail("element type '" + (type.empty() ? std::string("(none)") : type) +
           "' is not a hexahedron (C3D8, C3D8R, C3D8H, C3D8RH, C3D8I, C3D8IH)");
    if (m_.element_type.empty()) m_.element_type = type;
    block_ = Block::Element;
    pending_sets_.clear();
    const std::string es = inp_param(kw, "ELSET");
    if (!es.empty()) pending_sets_.push_back(es);
  } else if (key == "*NSET") {
    set_name_ = inp_param(kw, "NSET");
    if (set_name_.empty()) fail("*NSET without NSET=");
    set_index(nset_at_, m_.node_sets, set_name_);
    block_ = Block::Nset;
  } else if (key == "*ELSET") {
    set_name_ = inp_param(kw, "ELSET");
    if (set_name_.empty()) fail("*ELSET without ELSET=");
    set_index(elset_at_, m_.element_sets, set_name_);
    block_ = Block::Elset;
  } else if (key == "*SURFACE") {
    set_name_ = inp_param(kw, "NAME");
    const std::string type = inp_upper(inp_param(kw, "TYPE"));
    if (set_name_.empty()) fail("*SURFACE without NAME=");
    if (!type.empty() && type != "ELEMENT") { block_ = Block::Other; return; }  // node surfaces: not sides
    m_.side_sets.push_back({set_name_, {}});
    block_ = Block::Surface;
  } else {
    block_ = Block::Other;
  }
}

/// *INCLUDE, INPUT=name: the file's lines are read here, through the include reader; bounded
/// in depth and number, and never a file that is already being read (a cycle).
inline void InpParser::include(const std::vector<std::string>& _kw, int _depth) {
  std::string input = inp_param(_kw, "INPUT");
  if (input.size() >= 2 && (input.front() == '"' || input.front() == '\'') && input.back() == input.front())
    input = input.substr(1, input.size() - 2);
  if (input.empty()) fail("*INCLUDE without INPUT=");
  if (!include_) fail("*INCLUDE, INPUT=" + input + ": a deck read from memory has no folder to include from");
  if (_depth >= max_depth) fail("*INCLUDE, INPUT=" + input + ": includes nested more than " + std::to_string(max_depth) + " deep");
  if (++n_includes_ > max_includes) fail("*INCLUDE, INPUT=" + input + ": more than " + std::to_string(max_includes) + " includes");
  InpInclude f;
  try {
    f = include_(input);
  } catch (const IoError& e) {  // one line, naming this line: the reader's refusal is the reason
    fail("*INCLUDE, INPUT=" + input + ": " + e.reason());
  }
  if (std::find(open_.begin(), open_.end(), f.name) != open_.end())
    fail("*INCLUDE, INPUT=" + input + ": includes " + f.name + ", which is already being read (a cycle)");
  parse(f.name, f.text, _depth + 1);
}

inline void InpParser::data(const std::vector<std::string>& _f) {
  switch (block_) {
    case Block::Node: node_line(_f); break;
    case Block::Element: element_line(_f); break;
    case Block::Nset:
    case Block::Elset: set_line(_f); break;
    case Block::Surface: surface_line(_f); break;
    case Block::None: fail("data before the first keyword");
    case Block::Other: break;
  }
}

inline void InpParser::node_line(const std::vector<std::string>& _f) {
  if (_f.size() < 3 || _f.size() > 4) fail("a node line is 'id, x, y[, z]'");
  const long long id = to_id(_f[0]);
  if (node_of_.count(id)) fail("node " + std::to_string(id) + " defined twice");
  node_of_[id] = int(m_.points.size());
  if (!set_name_.empty()) {
    charge_set_entries(1);
    m_.node_sets[nset_at_[set_name_]].nodes.push_back(int(m_.points.size()));
  }
  m_.points.emplace_back(to_real(_f[1]), to_real(_f[2]), _f.size() > 3 ? to_real(_f[3]) : 0.0);
}

inline void InpParser::element_line(const std::vector<std::string>& _f) {
  std::size_t k = 0;
  if (pending_.empty()) {
    if (_f.empty()) fail("an element line is 'id, node, node, ...'");
    pending_id_ = to_id(_f[0]);
    k = 1;
  }
  for (; k < _f.size(); ++k) {
    if (pending_.size() == 8) fail("element " + std::to_string(pending_id_) + " has more than 8 nodes");
    pending_.push_back(to_id(_f[k]));
  }
  if (pending_.size() < 8) return;  // continues on the next line
  if (cell_of_.count(pending_id_)) fail("element " + std::to_string(pending_id_) + " defined twice");
  std::array<int, 8> h;
  for (int i = 0; i < 8; ++i) {
    auto it = node_of_.find(pending_[std::size_t(i)]);
    if (it == node_of_.end())
      fail("element " + std::to_string(pending_id_) + ": node " + std::to_string(pending_[std::size_t(i)]) + " is not defined");
    h[std::size_t(i)] = it->second;
  }
  cell_of_[pending_id_] = int(m_.hexes.size());
  charge_set_entries(pending_sets_.size());
  for (const auto& s : pending_sets_) m_.element_sets[set_index(elset_at_, m_.element_sets, s)].cells.push_back(int(m_.hexes.size()));
  m_.hexes.push_back(h);
  pending_.clear();
}

inline void InpParser::set_line(const std::vector<std::string>& _f) {
  const bool nodes = block_ == Block::Nset;
  auto add = [&](long long _id) {
    auto& idx = nodes ? node_of_ : cell_of_;
    auto it = idx.find(_id);
    if (it == idx.end()) fail(std::string(nodes ? "node " : "element ") + std::to_string(_id) + " in set '" + set_name_ + "' is not defined");
    charge_set_entries(1);
    if (nodes) m_.node_sets[nset_at_[set_name_]].nodes.push_back(it->second);
    else m_.element_sets[elset_at_[set_name_]].cells.push_back(it->second);
  };
  if (generate_) {
    if (_f.size() < 2 || _f.size() > 3) fail("a GENERATE line is 'first, last[, step]'");
    const long long a = to_id(_f[0]), b = to_id(_f[1]), st = _f.size() > 2 ? to_id(_f[2]) : 1;
    if (b < a || (b - a) / st > 100000000) fail("bad GENERATE range");
    for (long long i = a; i <= b; i += st) add(i);
    return;
  }
  for (const auto& x : _f) {
    if (x.empty()) continue;
    // a set may list other sets, never itself
    if (x == set_name_) fail("set '" + set_name_ + "' lists itself");
    if (!nodes && elset_at_.count(x) && !std::isdigit(static_cast<unsigned char>(x[0]))) {
      const auto src = m_.element_sets[elset_at_[x]].cells;  // a set of sets
      charge_set_entries(src.size());
      auto& dst = m_.element_sets[elset_at_[set_name_]].cells;
      dst.insert(dst.end(), src.begin(), src.end());
    } else if (nodes && nset_at_.count(x) && !std::isdigit(static_cast<unsigned char>(x[0]))) {
      const auto src = m_.node_sets[nset_at_[x]].nodes;
      charge_set_entries(src.size());
      auto& dst = m_.node_sets[nset_at_[set_name_]].nodes;
      dst.insert(dst.end(), src.begin(), src.end());
    } else {
      add(to_id(x));
    }
  }
}

inline void InpParser::surface_line(const std::vector<std::string>& _f) {
  if (_f.size() != 2) fail("a surface line is 'element or element set, S1..S6'");
  const std::string face = inp_upper(_f[1]);
  if (face.size() != 2 || face[0] != 'S' || face[1] < '1' || face[1] > '6') fail("face '" + _f[1] + "' is not S1..S6");
  const int lf = face[1] - '1';
  auto& sides = m_.side_sets.back().sides;
  if (!_f[0].empty() && std::isdigit(static_cast<unsigned char>(_f[0][0]))) {
    auto it = cell_of_.find(to_id(_f[0]));
    if (it == cell_of_.end()) fail("element " + _f[0] + " in surface '" + set_name_ + "' is not defined");
    charge_set_entries(1);
    sides.push_back({it->second, lf});
  } else {
    auto it = elset_at_.find(_f[0]);
    if (it == elset_at_.end()) fail("element set '" + _f[0] + "' in surface '" + set_name_ + "' is not defined");
    charge_set_entries(m_.element_sets[it->second].cells.size());
    for (int c : m_.element_sets[it->second].cells) sides.push_back({c, lf});
  }
}

inline MeshData InpParser::finish() {
  if (!pending_.empty()) fail("element " + std::to_string(pending_id_) + " has " + std::to_string(pending_.size()) + " nodes, not 8");
  return std::move(m_);
}

}  // namespace detail

/// Parses a deck held in memory; `_path` names it in errors. `_include` reads the files its
/// *INCLUDE lines name; without one an *INCLUDE is refused.
inline MeshData read_inp_data(const std::string& _path, const std::string& _buf, const InpIncludeReader& _include = {}) {
  detail::InpParser p(_include);
  p.parse(_path, _buf, 0);
  MeshData m = p.finish();
  if (m.hexes.empty()) throw IoError(_path, "end of file", "no hexahedra in the mesh (no C3D8 elements)");
  detail::check_hexes(_path, m, [](size_t c) { return "element " + std::to_string(c + 1); });
  return m;
}

/// Reads a deck and the files it includes: each *INCLUDE is resolved in the deck's folder and
/// must stay inside it, links followed (detail::inp_include_from_folder).
inline MeshData read_inp(const std::string& _path) {
  const std::string text = detail::read_whole_file(_path);
  const std::filesystem::path folder = std::filesystem::absolute(std::filesystem::path(_path)).parent_path();
  return read_inp_data(_path, text, [&](const std::string& _input) { return detail::inp_include_from_folder(folder, _input); });
}

}  // namespace hexcut
