#pragma once
/// \file MeshData.hh
/// The file-format-neutral content of a hex mesh file: what every reader produces and every
/// writer consumes. HexMeshT is built from it (see HexMeshIO.hh), so readers know nothing of
/// the topology and the mesh knows nothing of file formats.
#include <hexcut/Core/Types.hh>
#include <array>
#include <string>
#include <vector>

namespace hexcut {

/// A named point or cell data array: n_components values per entity, row after row.
struct DataArray {
  std::string name;
  int n_components = 1;
  bool integral = false;       ///< integer-valued (ids, tags): written back as int
  std::vector<double> values;  ///< size = n_entities * n_components
};

/// A name given to a group tag of one dimension (gmsh's $PhysicalNames: "dim tag name").
struct GroupName {
  int dim = 3;
  int tag = 0;
  std::string name;
};

/// Named sets of an FE deck (Abaqus *NSET / *ELSET / *SURFACE): 0-based node or cell indices;
/// a side is (cell, local face) with the faces in Abaqus's C3D8 order S1..S6: 0 = nodes 0123,
/// 1 = 4765, 2 = 0451, 3 = 1562, 4 = 2673, 5 = 3740.
struct NodeSet {
  std::string name;
  std::vector<int> nodes;
};
struct ElementSet {
  std::string name;
  std::vector<int> cells;
};
struct SideSet {
  std::string name;
  std::vector<std::array<int, 2>> sides;
};

/// Local faces of a hex in Abaqus's C3D8 order S1..S6 (VTK node order), outward.
inline const std::array<std::array<int, 4>, 6>& hex_side_nodes() {
  static const std::array<std::array<int, 4>, 6> f = {{{0, 1, 2, 3}, {4, 7, 6, 5}, {0, 4, 5, 1}, {1, 5, 6, 2}, {2, 6, 7, 3}, {3, 7, 4, 0}}};
  return f;
}

/// Hex node order is VTK's VTK_HEXAHEDRON (type 12): nodes 0-3 the bottom quad counter-clockwise
/// seen from above (from +w), 4-7 the top quad above them (node i+4 above node i).
struct MeshData {
  std::vector<Vec3> points;
  std::vector<std::array<int, 8>> hexes;
  std::vector<DataArray> point_data;
  std::vector<DataArray> cell_data;
  std::vector<GroupName> group_names;  ///< names of "gmsh:physical" tags (dim 3) and of other groups
  std::vector<NodeSet> node_sets;
  std::vector<ElementSet> element_sets;
  std::vector<SideSet> side_sets;
  std::string element_type;  ///< the deck's hex type (C3D8, C3D8R, ...); empty: C3D8
};

} // namespace hexcut
