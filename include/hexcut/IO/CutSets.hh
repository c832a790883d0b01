#pragma once
/// \file CutSets.hh
/// The sets an FE analyst needs to load or constrain the new boundary, derived from a cut's
/// provenance arrays (Cut/Provenance.hh) in file content:
///  - side set and node set `cut_surface`: the boundary faces whose four nodes all lie on the
///    tool (hexcut_entity >= 1), and their nodes;
///  - side set `cut_face_<k>` per tool face patch k (the patch most of a face's face nodes
///    lie on);
///  - node set `cut_curve_<k>` per matched NAGES curve k;
///  - element set `pillow_layer`: the new pillow hexes (hexcut_changed == 2).
/// Sets of the same names already there are replaced. Without the arrays nothing is added.
#include <hexcut/IO/MeshData.hh>
#include <algorithm>
#include <map>
#include <string>

namespace hexcut {

/// (cell, local face) of every boundary face: used by exactly one hex.
inline std::vector<std::array<int, 2>> boundary_sides(const MeshData& _m) {
  std::map<std::array<int, 4>, std::pair<int, std::array<int, 2>>> seen;
  for (size_t c = 0; c < _m.hexes.size(); ++c)
    for (int f = 0; f < 6; ++f) {
      std::array<int, 4> k;
      for (int i = 0; i < 4; ++i) k[i] = _m.hexes[c][hex_side_nodes()[f][i]];
      std::sort(k.begin(), k.end());
      auto& e = seen[k];
      ++e.first;
      e.second = {int(c), f};
    }
  std::vector<std::array<int, 2>> out;
  for (const auto& [k, e] : seen) if (e.first == 1) out.push_back(e.second);
  std::sort(out.begin(), out.end());
  return out;
}

inline void add_cut_sets(MeshData& _m) {
  auto find = [](const std::vector<DataArray>& _a, const char* _n) -> const DataArray* {
    for (const auto& a : _a) if (a.name == _n && a.n_components == 1) return &a;
    return nullptr;
  };
  const DataArray* ent = find(_m.point_data, "hexcut_entity");
  const DataArray* eid = find(_m.point_data, "hexcut_entity_id");
  const DataArray* chg = find(_m.cell_data, "hexcut_changed");
  if (!ent || !eid || ent->values.size() != _m.points.size() || eid->values.size() != _m.points.size()) return;
  auto drop = [](auto& _sets, const std::string& _prefix, bool _exact) {
    _sets.erase(std::remove_if(_sets.begin(), _sets.end(),
                               [&](const auto& s) { return _exact ? s.name == _prefix : s.name.rfind(_prefix, 0) == 0; }),
                _sets.end());
  };
  drop(_m.side_sets, "cut_surface", true);
  drop(_m.side_sets, "cut_face_", false);
  drop(_m.node_sets, "cut_surface", true);
  drop(_m.node_sets, "cut_curve_", false);
  drop(_m.element_sets, "pillow_layer", true);

  SideSet surface{"cut_surface", {}};
  std::map<int, SideSet> by_patch;
  std::vector<unsigned char> on_surface(_m.points.size(), 0);
  for (const auto& sd : boundary_sides(_m)) {
    bool all = true;
    std::map<int, int> votes;
    for (int i : hex_side_nodes()[sd[1]]) {
      const int n = _m.hexes[sd[0]][i];
      const int e = int(ent->values[n]);
      all = all && e >= 1;
      if (e == 3 && eid->values[n] >= 0) ++votes[int(eid->values[n])];
    }
    if (!all) continue;
    surface.sides.push_back(sd);
    for (int i : hex_side_nodes()[sd[1]]) on_surface[_m.hexes[sd[0]][i]] = 1;
    if (!votes.empty()) {
      const int k = std::max_element(votes.begin(), votes.end(), [](auto& a, auto& b) { return a.second < b.second; })->first;
      auto& s = by_patch[k];
      s.name = "cut_face_" + std::to_string(k);
      s.sides.push_back(sd);
    }
  }
  if (surface.sides.empty()) return;
  _m.side_sets.push_back(surface);
  for (auto& [k, s] : by_patch) _m.side_sets.push_back(std::move(s));
  NodeSet nodes{"cut_surface", {}};
  std::map<int, NodeSet> by_curve;
  for (size_t n = 0; n < _m.points.size(); ++n) {
    if (on_surface[n]) nodes.nodes.push_back(int(n));
    if (int(ent->values[n]) == 2 && eid->values[n] >= 0) {
      auto& s = by_curve[int(eid->values[n])];
      s.name = "cut_curve_" + std::to_string(int(eid->values[n]));
      s.nodes.push_back(int(n));
    }
  }
  _m.node_sets.push_back(std::move(nodes));
  for (auto& [k, s] : by_curve) _m.node_sets.push_back(std::move(s));
  if (chg && chg->values.size() == _m.hexes.size()) {
    ElementSet layer{"pillow_layer", {}};
    for (size_t c = 0; c < _m.hexes.size(); ++c) if (int(chg->values[c]) == 2) layer.cells.push_back(int(c));
    if (!layer.cells.empty()) _m.element_sets.push_back(std::move(layer));
  }
}

}  // namespace hexcut
