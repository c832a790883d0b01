#pragma once
/// \file CutReport.hh
/// What a cut did, stage by stage: counts, times and quality, and its JSON form (--report).
#include <hexcut/Core/Types.hh>
#include <hexcut/Quality/QualityStats.hh>
#include <cstdio>
#include <string>
#include <vector>

namespace hexcut {

/// One place where the cut gave up exactness for validity.
struct RelaxedEntity {
  std::string step;    ///< widen, loosen, unmatch_curve, unmatch_face
  std::string entity;  ///< point, curve, face, boundary or region
  int id = -1;         ///< NAGES point / edge id, tool or boundary patch id, or -1
  Vec3 at = Vec3::Zero();
  std::string reason;  ///< inverted hex, twisted hex
};

struct StageReport {
  std::string name;
  double seconds = 0;
  std::vector<std::pair<std::string, double>> counts;
  bool has_quality = false;
  QualityStats quality;
  std::string quality_of;     ///< which hexes `quality` covers (the stage's region, not the whole mesh)
  double peak_rss_mb = 0;     ///< the process's peak resident memory at the end of the stage
};

struct CutReport {
  std::size_t n_hex_in = 0, n_hex_out = 0, n_nodes_in = 0, n_nodes_out = 0;
  std::size_t refined_hexes = 0;  ///< input hexes the local refinement split (LocalRefinement.hh)
  double h = 0;
  bool unchanged = false;  ///< the tool missed the mesh
  std::string notice;
  std::size_t nages_gp = 0, nages_ip = 0, nages_ge = 0, nages_il = 0, nages_f = 0;
  QualityStats quality_in, quality;
  std::vector<double> worst_values;
  std::vector<int> worst_cells;
  std::vector<Vec3> worst_centres;  ///< centroid of each worst hex
  std::vector<std::size_t> histogram;
  /// det J > 0 everywhere inside each hex of the changed region (Validity.hh), not only at the
  /// scaled Jacobian's nine points: twisted = proven to fold somewhere.
  struct Validity {
    std::size_t checked = 0, twisted = 0, undecided = 0;
    double min_sampled = 1.0;  ///< least det J / (|x_u||x_v||x_w|) over the 27+ sampled points
  } validity;
  /// The verdict of ResultCheck.hh on the output: valid = none of the counts below.
  bool valid = true;
  struct Check {
    std::size_t inverted = 0, twisted = 0, inside_tool = 0, nonmanifold_edges = 0, overfull_faces = 0;
  } check;
  std::vector<int> invalid_cells;       ///< output cell ids that break validity (empty when valid)
  std::string invalid_reason;           ///< one line: what and where, when not valid
  bool out_of_work = false;             ///< invalid when CutOptions::work_per_node ran out
  std::vector<RelaxedEntity> relaxed;   ///< where exactness was given up for validity, and why
  std::vector<StageReport> stages;
  double seconds_total = 0;
  /// Filled by programs around the cut (the CLI: reading, checks, topology, writing), if any.
  std::vector<std::pair<std::string, double>> io_seconds;

  StageReport& stage(const std::string& _name) {
    for (auto& s : stages) if (s.name == _name) return s;
    stages.push_back(StageReport{_name});
    return stages.back();
  }
};

namespace detail {
inline std::string jnum(double _v) {
  std::string s;
  json_number(s, _v);
  return s;
}
inline std::string jstr(const std::string& _s) {
  std::string o = "\"";
  for (char c : _s) {
    if (c == '"' || c == '\\') { o += '\\'; o += c; }
    else if (c == '\n') o += "\\n";
    else if (static_cast<unsigned char>(c) < 0x20) { char b[8]; std::snprintf(b, sizeof b, "\\u%04x", c); o += b; }
    else o += c;
  }
  return o + "\"";
}
}  // namespace detail

inline std::string to_json(const CutReport& _r) {
  using detail::jnum;
  std::string s = "{\n";
  s += "  \"n_hex_in\": " + std::to_string(_r.n_hex_in) + ",\n";
  s += "  \"n_hex_out\": " + std::to_string(_r.n_hex_out) + ",\n";
  s += "  \"n_nodes_in\": " + std::to_string(_r.n_nodes_in) + ",\n";
  s += "  \"n_nodes_out\": " + std::to_string(_r.n_nodes_out) + ",\n";
  s += "  \"refined_hexes\": " + std::to_string(_r.refined_hexes) + ",\n";
  s += "  \"h\": " + jnum(_r.h) + ",\n";
  s += "  \"unchanged\": " + std::string(_r.unchanged ? "true" : "false") + ",\n";
  if (!_r.notice.empty()) s += "  \"notice\": " + detail::jstr(_r.notice) + ",\n";
  s += "  \"nages\": {\"gp\": " + std::to_string(_r.nages_gp) + ", \"ip\": " + std::to_string(_r.nages_ip) +
       ", \"ge\": " + std::to_string(_r.nages_ge) + ", \"il\": " + std::to_string(_r.nages_il) +
       ", \"f\": " + std::to_string(_r.nages_f) + "},\n";
  s += "  \"sj_in\": " + to_json(_r.quality_in) + ",\n";
  s += "  \"sj\": " + to_json(_r.quality) + ",\n";
  s += "  \"validity\": {\"checked\": " + std::to_string(_r.validity.checked) + ", \"twisted\": " +
       std::to_string(_r.validity.twisted) + ", \"undecided\": " + std::to_string(_r.validity.undecided) +
       ", \"min_sampled_sj\": " + jnum(_r.validity.min_sampled) + "},\n";
  s += "  \"valid\": " + std::string(_r.valid ? "true" : "false") + ",\n";
  s += "  \"check\": {\"inverted\": " + std::to_string(_r.check.inverted) + ", \"twisted\": " +
       std::to_string(_r.check.twisted) + ", \"inside_tool\": " + std::to_string(_r.check.inside_tool) +
       ", \"nonmanifold_edges\": " + std::to_string(_r.check.nonmanifold_edges) +
       ", \"overfull_faces\": " + std::to_string(_r.check.overfull_faces) + "},\n";
  if (!_r.valid) s += "  \"invalid_reason\": " + detail::jstr(_r.invalid_reason) + ",\n";
  if (_r.out_of_work) s += "  \"out_of_work\": true,\n";
  s += "  \"relaxed\": [";
  for (std::size_t i = 0; i < _r.relaxed.size(); ++i) {
    const auto& e = _r.relaxed[i];
    s += std::string(i ? ", " : "") + "{\"step\": " + detail::jstr(e.step) + ", \"entity\": " + detail::jstr(e.entity) +
         ", \"id\": " + std::to_string(e.id) + ", \"at\": [" + jnum(e.at.x()) + ", " + jnum(e.at.y()) + ", " +
         jnum(e.at.z()) + "], \"reason\": " + detail::jstr(e.reason) + "}";
  }
  s += "],\n";
  s += "  \"sj_histogram\": {\"lo\": -1, \"hi\": 1, \"counts\": [";
  for (std::size_t i = 0; i < _r.histogram.size(); ++i) s += (i ? ", " : "") + std::to_string(_r.histogram[i]);
  s += "]},\n  \"worst_hexes\": [";
  for (std::size_t i = 0; i < _r.worst_cells.size(); ++i) {
    s += std::string(i ? ", " : "") + "{\"id\": " + std::to_string(_r.worst_cells[i]) + ", \"sj\": " + jnum(_r.worst_values[i]);
    if (i < _r.worst_centres.size())
      s += ", \"at\": [" + jnum(_r.worst_centres[i].x()) + ", " + jnum(_r.worst_centres[i].y()) + ", " + jnum(_r.worst_centres[i].z()) + "]";
    s += "}";
  }
  s += "],\n  \"stages\": [\n";
  for (std::size_t i = 0; i < _r.stages.size(); ++i) {
    const auto& st = _r.stages[i];
    s += "    {\"name\": " + detail::jstr(st.name) + ", \"seconds\": " + jnum(st.seconds);
    for (auto& [k, v] : st.counts) s += ", " + detail::jstr(k) + ": " + jnum(v);
    if (st.has_quality) s += ", \"sj_of\": " + detail::jstr(st.quality_of) + ", \"sj\": " + to_json(st.quality);
    if (st.peak_rss_mb > 0) s += ", \"peak_rss_mb\": " + jnum(st.peak_rss_mb);
    s += "}" + std::string(i + 1 < _r.stages.size() ? "," : "") + "\n";
  }
  s += "  ],\n";
  if (!_r.io_seconds.empty()) {
    s += "  \"io_seconds\": {";
    for (std::size_t i = 0; i < _r.io_seconds.size(); ++i)
      s += (i ? ", " : "") + detail::jstr(_r.io_seconds[i].first) + ": " + jnum(_r.io_seconds[i].second);
    s += "},\n";
  }
  s += "  \"seconds_total\": " + jnum(_r.seconds_total) + "\n}\n";
  return s;
}

}  // namespace hexcut
