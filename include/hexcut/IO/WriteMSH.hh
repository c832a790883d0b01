#pragma once
/// \file WriteMSH.hh
/// gmsh MSH 4.1 ASCII writer.
///
///   hexcut::write_msh("out.msh", mesh_data);
///
/// Cells go into volume entities: one per "gmsh:geometrical" tag when that array exists and is
/// consistent with "gmsh:physical", else one per "gmsh:physical" tag, else a single one. Node
/// tags are the 1-based indices; element tags number the elements in file order (block by
/// block), so a round trip through the file groups the cells by entity. Other data arrays become $NodeData/$ElementData.
/// MeshData::group_names of the volume physical tags in use become $PhysicalNames. Each side
/// set becomes a physical surface of its name: a discrete surface entity of quadrangles (gmsh
/// type 3), which read_msh() turns back into the side set; a volume entity without a physical
/// tag then gets the next free one (gmsh keeps only elements of physical groups).
/// Coordinates are written in shortest round-trip form; the file appears only when complete.
#include <hexcut/IO/IOCommon.hh>
#include <hexcut/IO/MeshData.hh>

#include <map>

namespace hexcut {
namespace detail {

inline const DataArray* find_tag_array(const MeshData& _m, const char* _name) {
  for (const auto& a : _m.cell_data)
    if (a.name == _name && a.n_components == 1 && all_integers(a.values, 2147483647.0)) return &a;
  return nullptr;
}

/// `_order` (elements only): the cell written k-th, whose tag is k + 1.
inline void write_msh_data(AtomicFile& _f, const DataArray& _a, size_t _k, bool _node, size_t _n,
                           const std::vector<size_t>* _order = nullptr) {
  std::string& out = _f.buf();
  std::string name = _a.name.empty() ? "array_" + std::to_string(_k) : _a.name;
  std::replace(name.begin(), name.end(), '"', '\'');
  std::replace(name.begin(), name.end(), '\n', ' ');
  out += _node ? "$NodeData\n" : "$ElementData\n";
  out += "1\n\"" + name + "\"\n1\n0\n3\n0\n";
  append_int(out, _a.n_components);
  out += '\n';
  append_int(out, static_cast<long long>(_n));
  out += '\n';
  const bool as_int = _a.integral && all_integers(_a.values, 9.0e15);
  const size_t nc = size_t(_a.n_components);
  for (size_t i = 0; i < _n; ++i) {
    append_int(out, static_cast<long long>(i + 1));
    const size_t at = _order ? (*_order)[i] : i;
    for (size_t k = 0; k < nc; ++k) {
      out += ' ';
      double v = _a.values[at * nc + k];
      if (as_int) append_int(out, static_cast<long long>(v));
      else append_real(out, v);
    }
    out += '\n';
    _f.maybe_flush();
  }
  out += _node ? "$EndNodeData\n" : "$EndElementData\n";
}

} // namespace detail

/// Writes `_m` as gmsh MSH 4.1 ASCII. Throws IoError if the data is inconsistent or the write
/// fails; nothing is then left at `_path`.
inline void write_msh(const std::string& _path, const MeshData& _m) {
  using namespace detail;
  check_for_write(_path, _m);
  const size_t np = _m.points.size(), nc = _m.hexes.size();
  const DataArray* phys = find_tag_array(_m, "gmsh:physical");
  const DataArray* geo = find_tag_array(_m, "gmsh:geometrical");

  // Volume entity of each cell, and the physical tag of each entity (0: none).
  std::vector<int> ent(nc, 1);
  std::map<int, int> ent_phys;
  bool use_geo = geo != nullptr;
  if (use_geo) {
    for (size_t i = 0; i < nc && use_geo; ++i) {
      int g = int(geo->values[i]), p = phys ? int(phys->values[i]) : 0;
      if (g <= 0) use_geo = false;
      else {
        auto it = ent_phys.emplace(g, p).first;
        if (it->second != p) use_geo = false;  // one entity, two physical tags: cannot keep both
      }
    }
    if (use_geo)
      for (size_t i = 0; i < nc; ++i) ent[i] = int(geo->values[i]);
    else ent_phys.clear();
  }
  if (!use_geo && phys) {
    std::map<int, int> rank;
    for (size_t i = 0; i < nc; ++i) rank.emplace(int(phys->values[i]), 0);
    int k = 0;
    for (auto& [p, r] : rank) {
      r = ++k;
      ent_phys[r] = p;
    }
    for (size_t i = 0; i < nc; ++i) ent[i] = rank[int(phys->values[i])];
  }
  if (ent_phys.empty()) ent_phys[1] = 0;

  // Bounding box of each entity.
  std::map<int, std::pair<Vec3, Vec3>> box;
  for (size_t i = 0; i < nc; ++i) {
    auto it = box.find(ent[i]);
    if (it == box.end())
      it = box.emplace(ent[i], std::make_pair(_m.points[size_t(_m.hexes[i][0])], _m.points[size_t(_m.hexes[i][0])])).first;
    for (int v : _m.hexes[i]) {
      it->second.first = it->second.first.cwiseMin(_m.points[size_t(v)]);
      it->second.second = it->second.second.cwiseMax(_m.points[size_t(v)]);
    }
  }

  // Side sets as physical surfaces: one discrete surface entity (tag k + 1) per set, holding a
  // quadrangle per side; its physical tag is the input's dimension-2 tag of that name, else the
  // next free one.
  const auto& side_nodes = hex_side_nodes();
  std::vector<int> surf_phys;
  std::vector<GroupName> surf_names;
  {
    int next = 0;
    for (const auto& g : _m.group_names)
      if (g.dim == 2) next = std::max(next, g.tag);
    for (const auto& ss : _m.side_sets) {
      int tag = 0;
      for (const auto& g : _m.group_names)
        if (g.dim == 2 && g.name == ss.name) tag = g.tag;
      if (tag == 0) tag = ++next;
      surf_phys.push_back(tag);
      surf_names.push_back({2, tag, ss.name});
    }
  }
  std::size_t n_sides = 0;
  for (const auto& ss : _m.side_sets) n_sides += ss.sides.size();
  // With physical surfaces, every volume entity needs a physical tag too: gmsh saves only the
  // elements of physical groups, and meshio cannot read a file whose volumes lack the tag
  // its surfaces have. Untagged volumes get the next free volume tag.
  if (!_m.side_sets.empty()) {
    int free_tag = 0;
    for (const auto& [e, p] : ent_phys) free_tag = std::max(free_tag, p);
    for (const auto& g : _m.group_names)
      if (g.dim == 3) free_tag = std::max(free_tag, g.tag);
    ++free_tag;
    for (auto& [e, p] : ent_phys)
      if (p == 0) p = free_tag;
  }

  AtomicFile f(_path);
  std::string& out = f.buf();
  out += "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  // Names of the volume physical groups the file uses (gmsh reads $PhysicalNames before $Entities).
  std::vector<const GroupName*> names;
  for (const auto& g : _m.group_names) {
    bool used = false;
    for (const auto& [tag, p] : ent_phys) used = used || (g.dim == 3 && p == g.tag && p != 0);
    if (used) names.push_back(&g);
  }
  for (const auto& g : surf_names) names.push_back(&g);
  if (!names.empty()) {
    out += "$PhysicalNames\n";
    append_int(out, static_cast<long long>(names.size()));
    out += '\n';
    for (const GroupName* g : names) {
      std::string name = g->name;
      std::replace(name.begin(), name.end(), '"', '\'');
      std::replace(name.begin(), name.end(), '\n', ' ');
      append_int(out, g->dim);
      out += ' ';
      append_int(out, g->tag);
      out += " \"" + name + "\"\n";
    }
    out += "$EndPhysicalNames\n";
  }
  out += "$Entities\n0 0 ";
  append_int(out, static_cast<long long>(_m.side_sets.size()));
  out += ' ';
  append_int(out, static_cast<long long>(ent_phys.size()));
  out += '\n';
  for (std::size_t k = 0; k < _m.side_sets.size(); ++k) {
    Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
    bool first = true;
    for (const auto& sd : _m.side_sets[k].sides)
      for (int i = 0; i < 4; ++i) {
        const Vec3& x = _m.points[size_t(_m.hexes[size_t(sd[0])][size_t(side_nodes[size_t(sd[1])][size_t(i)])])];
        lo = first ? x : Vec3(lo.cwiseMin(x));
        hi = first ? x : Vec3(hi.cwiseMax(x));
        first = false;
      }
    append_int(out, static_cast<long long>(k + 1));
    for (const Vec3* b : {&lo, &hi})
      for (int d = 0; d < 3; ++d) {
        out += ' ';
        append_real(out, (*b)[d]);
      }
    out += " 1 ";
    append_int(out, surf_phys[k]);
    out += " 0\n";
  }
  for (const auto& [tag, p] : ent_phys) {
    append_int(out, tag);
    auto b = box.count(tag) ? box[tag] : std::make_pair(Vec3(Vec3::Zero()), Vec3(Vec3::Zero()));
    for (int k = 0; k < 3; ++k) {
      out += ' ';
      append_real(out, b.first[k]);
    }
    for (int k = 0; k < 3; ++k) {
      out += ' ';
      append_real(out, b.second[k]);
    }
    if (p != 0) {
      out += " 1 ";
      append_int(out, p);
    } else out += " 0";
    out += " 0\n";
  }
  out += "$EndEntities\n$Nodes\n";
  // All nodes in one block, on the first volume entity (discrete entities own their nodes).
  if (np == 0) out += "0 0 0 0\n";
  else {
    out += "1 ";
    append_int(out, static_cast<long long>(np));
    out += " 1 ";
    append_int(out, static_cast<long long>(np));
    out += "\n3 ";
    append_int(out, ent_phys.begin()->first);
    out += " 0 ";
    append_int(out, static_cast<long long>(np));
    out += '\n';
    for (size_t i = 0; i < np; ++i) {
      append_int(out, static_cast<long long>(i + 1));
      out += '\n';
      f.maybe_flush();
    }
    for (const Vec3& x : _m.points) {
      append_real(out, x[0]);
      out += ' ';
      append_real(out, x[1]);
      out += ' ';
      append_real(out, x[2]);
      out += '\n';
      f.maybe_flush();
    }
  }
  out += "$EndNodes\n$Elements\n";
  std::map<int, std::vector<size_t>> blocks;
  for (size_t i = 0; i < nc; ++i) blocks[ent[i]].push_back(i);
  append_int(out, static_cast<long long>(blocks.size() + _m.side_sets.size()));
  out += ' ';
  append_int(out, static_cast<long long>(nc + n_sides));
  out += nc + n_sides ? " 1 " : " 0 ";
  append_int(out, static_cast<long long>(nc + n_sides));
  out += '\n';
  // Tags follow the file order (the k-th element written is tag k): readers that take elements
  // in file order and data by tag (meshio) then agree with those that go by tag (gmsh).
  std::vector<size_t> order;
  order.reserve(nc);
  for (const auto& [tag, cells] : blocks) {
    out += "3 ";
    append_int(out, tag);
    out += " 5 ";
    append_int(out, static_cast<long long>(cells.size()));
    out += '\n';
    for (size_t i : cells) {
      order.push_back(i);
      append_int(out, static_cast<long long>(order.size()));
      for (int v : _m.hexes[i]) {
        out += ' ';
        append_int(out, v + 1);
      }
      out += '\n';
      f.maybe_flush();
    }
  }
  // the side quadrangles after the hexes, tags nc + 1 on
  std::size_t tag = nc;
  for (std::size_t k = 0; k < _m.side_sets.size(); ++k) {
    out += "2 ";
    append_int(out, static_cast<long long>(k + 1));
    out += " 3 ";
    append_int(out, static_cast<long long>(_m.side_sets[k].sides.size()));
    out += '\n';
    for (const auto& sd : _m.side_sets[k].sides) {
      order.push_back(size_t(sd[0]));  // its $ElementData: those of its hex (meshio wants a value per element)
      append_int(out, static_cast<long long>(++tag));
      for (int i = 0; i < 4; ++i) {
        out += ' ';
        append_int(out, _m.hexes[size_t(sd[0])][size_t(side_nodes[size_t(sd[1])][size_t(i)])] + 1);
      }
      out += '\n';
      f.maybe_flush();
    }
  }
  out += "$EndElements\n";
  for (size_t k = 0; k < _m.point_data.size(); ++k)
    write_msh_data(f, _m.point_data[k], k, true, np);
  for (size_t k = 0; k < _m.cell_data.size(); ++k) {
    const DataArray* a = &_m.cell_data[k];
    if (a == phys || (a == geo && use_geo)) continue;  // carried by the entities
    write_msh_data(f, *a, k, false, nc + n_sides, &order);
  }
  f.commit();
}

} // namespace hexcut
