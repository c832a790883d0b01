// Provenance arrays and point data after a cut (Cut/Provenance.hh): what each hex and node is,
// what the cut did to it, and the input's point fields at the nodes it moved or added.
#include <doctest/doctest.h>

#include <hexcut/Core/Generators.hh>
#include <hexcut/hexcut.hh>

#include "../tool_fixtures.hh"

#include <cmath>

using namespace hexcut;

namespace {

hexcut_test::Soup translated(hexcut_test::Soup _s, const Vec3& _d) {
  for (auto& v : _s.v) v += _d;
  return _s;
}

double field(const Vec3& _p) { return 100 * _p.x() + 7 * _p.y() - 3 * _p.z(); }

/// A 24-gon through hole r = 0.23 off the grid lines of the plates below.
ToolMesh hole_tool() { return hexcut_test::to_mesh(translated(hexcut_test::make_prism(24, 0.23, 1.0), Vec3(0.51, 0.47, -0.3))); }

/// Pillowed, so that there are new nodes and hexes.
CutOptions pillowed() {
  CutOptions o;
  o.pillow = PillowMode::Always;
  return o;
}

/// A 14x14x6 plate with a linear field T, its position as a Vec3 field and an integer tag.
HexMesh plate_with_fields() {
  MeshData d = make_grid(14, 14, 6, Vec3(0, 0, 0), Vec3(1, 1, 0.4));
  DataArray T{"T", 1, false, {}}, X{"X", 3, false, {}}, tag{"tag", 1, true, {}};
  for (const Vec3& p : d.points) {
    T.values.push_back(field(p));
    X.values.insert(X.values.end(), {p.x(), p.y(), p.z()});
    tag.values.push_back(7);
  }
  d.point_data = {T, X, tag};
  return to_mesh(d);
}

}  // namespace

TEST_CASE("provenance: origins, changes, entities and interpolated point data after a through hole") {
  const HexMesh input = plate_with_fields();
  HexMesh m = plate_with_fields();
  ToolMesh tool = hole_tool();
  const CutOptions o = pillowed();
  HexCutter<> cutter(DefaultWeights{}, o);
  const CutReport& r = cutter.cut(m, tool);
  REQUIRE(r.valid);

  auto oc = m.find_cell_property<int>("hexcut_origin_cell");
  auto ch = m.find_cell_property<int>("hexcut_changed");
  auto sj = m.find_cell_property<double>("hexcut_sj");
  auto on = m.find_vertex_property<int>("hexcut_origin_node");
  auto en = m.find_vertex_property<int>("hexcut_entity");
  auto T = m.find_vertex_property<double>("T");
  auto X = m.find_vertex_property<Vec3>("X");
  auto tag = m.find_vertex_property<int>("tag");
  REQUIRE((oc.is_valid() && ch.is_valid() && sj.is_valid() && on.is_valid() && en.is_valid()));
  REQUIRE((T.is_valid() && X.is_valid() && tag.is_valid()));

  // nodes: an input node keeps its id; a new one says -1; the linear field is exact everywhere
  std::size_t n_new = 0, n_moved = 0, n_entity[4] = {0, 0, 0, 0};
  double worst_T = 0, worst_X = 0;
  CgalKernel tk(tool);
  for (VertexHandle v : m.vertices()) {
    const int o_id = m.property(on, v);
    REQUIRE(o_id >= -1);
    REQUIRE(o_id < int(input.n_vertices()));
    if (o_id < 0) ++n_new;
    else if (m.point(v) != input.point(VertexHandle(o_id))) ++n_moved;
    worst_T = std::max(worst_T, std::abs(m.property(T, v) - field(m.point(v))));
    worst_X = std::max(worst_X, (m.property(X, v) - m.point(v)).norm());
    CHECK(m.property(tag, v) == 7);  // integers are copied, never interpolated
    const int e = m.property(en, v);
    REQUIRE((e >= 0 && e <= 3));
    ++n_entity[e];
    // a node on a tool face lies on the tool
    if (e == 3) CHECK(std::sqrt(tk.closest(m.point(v)).sq_dist) < 1e-6 * r.h);
  }
  MESSAGE("new nodes " << n_new << ", moved " << n_moved << ", on curves " << n_entity[2] << ", on faces " << n_entity[3]
                       << "; worst |T - field| " << worst_T << ", |X - x| " << worst_X);
  CHECK(n_new > 0);
  CHECK(n_moved > 0);
  CHECK(n_entity[2] > 0);  // the two rim circles
  CHECK(n_entity[3] > 0);
  CHECK(n_entity[1] == 0);  // a through hole has no NAGES point
  CHECK(worst_T < 1e-9 * 100);
  CHECK(worst_X < 1e-9);

  // hexes: a new one is a pillow hex; an unchanged one is its input hex, node for node
  std::size_t n_changed[3] = {0, 0, 0};
  for (CellHandle c : m.cells()) {
    const int k = m.property(ch, c);
    REQUIRE((k >= 0 && k <= 2));
    ++n_changed[k];
    const int from = m.property(oc, c);
    REQUIRE(from >= 0);
    REQUIRE(from < int(input.n_cells()));
    CHECK(m.property(sj, c) == doctest::Approx(ScaledJacobian::evaluate(m.cell_points(c))).epsilon(1e-12));
    if (k == 0) {
      for (int i = 0; i < 8; ++i) {
        const VertexHandle v = m.cell_vertices(c)[i];
        CHECK(m.property(on, v) == input.cell_vertices(CellHandle(from))[i].idx());
        CHECK(m.point(v) == input.point(input.cell_vertices(CellHandle(from))[i]));
      }
    }
  }
  std::size_t layer = 0;
  for (const auto& st : r.stages)
    for (const auto& [key, x] : st.counts)
      if ((st.name == "pillow" || st.name == "pillow_corners") && key == "new_hexes") layer += std::size_t(x);
  CHECK(n_changed[2] == layer);
  CHECK(n_changed[1] > 0);
  CHECK(n_changed[0] > 0);  // far hexes stay the input's own
  MESSAGE("hexes unchanged " << n_changed[0] << ", moved " << n_changed[1] << ", new " << n_changed[2]);

  // without provenance the fields are copied to the moved and new nodes, and so are off
  HexMesh plain = plate_with_fields();
  CutOptions op = o;
  op.provenance = false;
  HexCutter<> c2(DefaultWeights{}, op);
  c2.cut(plain, tool);
  CHECK_FALSE(plain.find_cell_property<int>("hexcut_changed").is_valid());
  auto T2 = plain.find_vertex_property<double>("T");
  double worst_copied = 0;
  for (VertexHandle v : plain.vertices()) worst_copied = std::max(worst_copied, std::abs(plain.property(T2, v) - field(plain.point(v))));
  MESSAGE("copied, not interpolated: worst |T - field| " << worst_copied);
  CHECK(worst_copied > 1.0);  // about a cell of x, times 100
}

TEST_CASE("provenance: a second cut keeps the first cut's origins") {
  const HexMesh input = plate_with_fields();
  HexMesh m = plate_with_fields();
  ToolMesh a = hexcut_test::to_mesh(translated(hexcut_test::make_prism(24, 0.15, 1.0), Vec3(0.3, 0.3, -0.3)));
  ToolMesh b = hexcut_test::to_mesh(translated(hexcut_test::make_prism(24, 0.15, 1.0), Vec3(0.7, 0.68, -0.3)));
  HexCutter<> c1, c2;
  c1.cut(m, a);
  c2.cut(m, b);
  REQUIRE(c2.report().valid);
  auto oc = m.find_cell_property<int>("hexcut_origin_cell");
  auto on = m.find_vertex_property<int>("hexcut_origin_node");
  auto ch = m.find_cell_property<int>("hexcut_changed");
  auto T = m.find_vertex_property<double>("T");
  std::size_t unchanged = 0;
  double worst_T = 0;
  for (CellHandle c : m.cells()) {
    const int from = m.property(oc, c);
    REQUIRE(from >= 0);
    REQUIRE(from < int(input.n_cells()));
    if (m.property(ch, c) != 0) continue;
    ++unchanged;
    // unchanged means unchanged since the input, not since the first cut
    for (int i = 0; i < 8; ++i) CHECK(m.point(m.cell_vertices(c)[i]) == input.point(input.cell_vertices(CellHandle(from))[i]));
  }
  for (VertexHandle v : m.vertices()) {
    CHECK(m.property(on, v) < int(input.n_vertices()));
    worst_T = std::max(worst_T, std::abs(m.property(T, v) - field(m.point(v))));
  }
  CHECK(unchanged > 0);
  CHECK(worst_T < 1e-9 * 100);
}

TEST_CASE("sets: the input's sets survive a cut, and the cut adds cut_surface, cut_face_k, cut_curve_k, pillow_layer") {
  // a 14x14x6 plate with an element set (x < 0.5), a node set and a side set on its bottom
  MeshData d = make_grid(14, 14, 6, Vec3(0, 0, 0), Vec3(1, 1, 0.4));
  ElementSet left{"left", {}};
  NodeSet bottom_nodes{"bottom_nodes", {}};
  SideSet bottom{"bottom", {}};
  for (std::size_t c = 0; c < d.hexes.size(); ++c) {
    Vec3 g = Vec3::Zero();
    for (int i : d.hexes[c]) g += d.points[i] / 8.0;
    if (g.x() < 0.5) left.cells.push_back(int(c));
    if (g.z() < 0.05) bottom.sides.push_back({int(c), 0});  // S1: nodes 0123, the bottom
  }
  for (std::size_t n = 0; n < d.points.size(); ++n) if (d.points[n].z() == 0) bottom_nodes.nodes.push_back(int(n));
  d.element_sets = {left};
  d.node_sets = {bottom_nodes};
  d.side_sets = {bottom};
  HexMesh m = to_mesh(d);
  ToolMesh tool = hole_tool();
  HexCutter<> cutter(DefaultWeights{}, pillowed());
  const CutReport& r = cutter.cut(m, tool);
  REQUIRE(r.valid);
  MeshData out = to_data(m);
  add_cut_sets(out);
  auto set_of = [](const auto& _sets, const std::string& _n) -> const auto* {
    for (const auto& s : _sets) if (s.name == _n) return &s;
    return static_cast<decltype(&_sets[0])>(nullptr);
  };
  // the element set: every surviving hex left of x = 0.5, pillow hexes with their parents
  const ElementSet* l = set_of(out.element_sets, "left");
  REQUIRE(l);
  std::vector<unsigned char> in_left(out.hexes.size(), 0);
  for (int c : l->cells) in_left[c] = 1;
  const DataArray* origin = nullptr;
  for (const auto& a : out.cell_data) if (a.name == "hexcut_origin_cell") origin = &a;
  REQUIRE(origin);
  std::size_t wrong = 0;
  for (std::size_t c = 0; c < out.hexes.size(); ++c) {
    Vec3 g = Vec3::Zero();
    for (int i : d.hexes[std::size_t(origin->values[c])]) g += d.points[i] / 8.0;
    wrong += in_left[c] != (g.x() < 0.5);
  }
  CHECK(wrong == 0);
  // the node set: surviving bottom nodes only, all still at z = 0
  const NodeSet* bn = set_of(out.node_sets, "bottom_nodes");
  REQUIRE(bn);
  for (int n : bn->nodes) CHECK(std::abs(out.points[n].z()) < 1e-12);  // nodes slid on the bottom: 1e-18 off
  CHECK(bn->nodes.size() < bottom_nodes.nodes.size());  // the hole took some
  CHECK(bn->nodes.size() > bottom_nodes.nodes.size() / 2);
  // the side set: boundary sides, all on the bottom
  const SideSet* bs = set_of(out.side_sets, "bottom");
  REQUIRE(bs);
  const auto bsides = boundary_sides(out);
  for (const auto& sd : bs->sides) {
    CHECK(std::binary_search(bsides.begin(), bsides.end(), sd));
    for (int i : hex_side_nodes()[sd[1]]) CHECK(std::abs(out.points[out.hexes[sd[0]][i]].z()) < 1e-12);
  }
  // the cut's sets: cut_surface is exactly the boundary sides on the tool
  const SideSet* cs = set_of(out.side_sets, "cut_surface");
  REQUIRE(cs);
  CgalKernel tk(tool);
  std::size_t on_tool = 0;
  for (const auto& sd : bsides) {
    bool all = true;
    for (int i : hex_side_nodes()[sd[1]]) all = all && std::sqrt(tk.closest(out.points[out.hexes[sd[0]][i]]).sq_dist) < 1e-6 * r.h;
    on_tool += all;
  }
  CHECK(cs->sides.size() == on_tool);
  for (const auto& sd : cs->sides)
    for (int i : hex_side_nodes()[sd[1]]) CHECK(std::sqrt(tk.closest(out.points[out.hexes[sd[0]][i]]).sq_dist) < 1e-6 * r.h);
  // a through hole has one tool face patch (the wall): cut_face_<k> is all of cut_surface
  std::size_t face_sides = 0, face_sets = 0;
  for (const auto& s : out.side_sets) if (s.name.rfind("cut_face_", 0) == 0) { ++face_sets; face_sides += s.sides.size(); }
  CHECK(face_sets == 1);
  CHECK(face_sides == cs->sides.size());
  // two rim curves, each a node set on the mesh boundary
  std::size_t curve_sets = 0;
  for (const auto& s : out.node_sets)
    if (s.name.rfind("cut_curve_", 0) == 0) {
      ++curve_sets;
      CHECK(s.nodes.size() >= 8);
      for (int n : s.nodes) CHECK((std::abs(out.points[n].z()) < 1e-12 || std::abs(out.points[n].z() - 0.4) < 1e-12));
    }
  CHECK(curve_sets == 2);
  const ElementSet* pl = set_of(out.element_sets, "pillow_layer");
  REQUIRE(pl);
  CHECK(pl->cells.size() == cs->sides.size());  // one pillow hex per new boundary quad
  MESSAGE("cut_surface " << cs->sides.size() << " sides, pillow_layer " << pl->cells.size() << ", bottom side set "
                         << bottom.sides.size() << " -> " << bs->sides.size());
}
