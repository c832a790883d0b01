// What real inputs need (issues 25 and 27), on inputs built here: a mesh of several bodies is
// cut body by body; a cut's own output re-cut by the same tool is unchanged; tool faces
// narrower than the cells are let go and said so; a tool spike thinner than the cells, passing
// between the nodes of a hex, takes that hex with it.
#include <doctest/doctest.h>

#include <hexcut/Core/Generators.hh>
#include <hexcut/Core/MeshParts.hh>
#include <hexcut/hexcut.hh>

#include "../own_cases.hh"
#include "../tool_fixtures.hh"

#include <cmath>
#include <string>

using namespace hexcut;

namespace {

/// Two grids side by side, [0,1]^3 and [1,2]x[0,1]^2, 8^3 hexes each, with their own nodes on
/// the plane x = 1 (a block interface, as multi-block exporters write it).
MeshData two_blocks() {
  MeshData a = make_grid(8, 8, 8), b = make_grid(8, 8, 8, Vec3(1, 0, 0), Vec3(2, 1, 1));
  const int off = int(a.points.size());
  a.points.insert(a.points.end(), b.points.begin(), b.points.end());
  for (auto h : b.hexes) {
    for (int& v : h) v += off;
    a.hexes.push_back(h);
  }
  return a;
}

bool all_valid(const HexMesh& _m) {
  for (CellHandle c : _m.cells())
    if (!(ScaledJacobian::evaluate(_m.cell_points(c)) > 0)) return false;
  return true;
}

std::size_t count_bodies(const HexMesh& _m) {
  int n = 0;
  cell_bodies(_m, n);
  return std::size_t(n);
}

}  // namespace

TEST_CASE("bodies: a tool across a block interface cuts each block alone, and the interface keeps its two sides") {
  // a box notch across the interface plane x = 1, off the grid lines
  const hexcut_test::Soup tool = hexcut_test::make_cube(Vec3(0.71, 0.63, 0.58), Vec3(1.33, 1.4, 1.4));
  HexMesh both = to_mesh(two_blocks());
  REQUIRE(count_bodies(both) == 2);
  HexCutter<> cutter;
  const CutReport r = cutter.cut(both, hexcut_test::to_mesh(tool));
  CHECK(r.valid);
  CHECK(all_valid(both));
  CHECK(count_bodies(both) == 2);  // no hex joins the two sides
  // each block alone gives the same hexes
  std::size_t alone = 0;
  for (int k = 0; k < 2; ++k) {
    MeshData d = make_grid(8, 8, 8, Vec3(k, 0, 0), Vec3(k + 1, 1, 1));
    HexMesh m = to_mesh(d);
    HexCutter<> c;
    CHECK(c.cut(m, hexcut_test::to_mesh(tool)).valid);
    alone += m.n_cells();
  }
  CHECK(both.n_cells() == alone);
  // the interface: as many nodes on x = 1 from each side, pairwise at the same places
  std::size_t on_plane = 0;
  for (VertexHandle v : both.vertices()) on_plane += std::abs(both.point(v).x() - 1.0) < 1e-12;
  CHECK(on_plane % 2 == 0);
  CHECK(on_plane >= 2 * 81 - 2 * 30);  // the notch takes at most a corner of the 9 x 9 interface nodes
  MESSAGE("two blocks: " << r.n_hex_in << " -> " << r.n_hex_out << " hexes, SJ min " << r.quality.min << ", " << on_plane
                         << " interface nodes");
}

TEST_CASE("bodies: a tool that swallows one block removes it, with a notice, and cuts the other") {
  // the box holds the second block whole and cuts a slab off the first
  const hexcut_test::Soup tool = hexcut_test::make_cube(Vec3(0.77, -0.5, -0.5), Vec3(2.5, 1.5, 1.5));
  HexMesh both = to_mesh(two_blocks());
  HexCutter<> cutter;
  const CutReport r = cutter.cut(both, hexcut_test::to_mesh(tool));
  CHECK(r.valid);
  CHECK(count_bodies(both) == 1);
  CHECK(r.notice.find("swallows 1 of the 2 bodies whole") != std::string::npos);
  for (VertexHandle v : both.vertices()) CHECK(both.point(v).x() <= 0.77 + 1e-9);
}

TEST_CASE("re-cut: a cut's own output, cut again by the same tool, is unchanged") {
  for (const auto& oc : hexcut_test::own_cases()) {
    CAPTURE(oc.name);
    HexMesh m = to_mesh(oc.mesh);
    const ToolMesh tool = hexcut_test::to_mesh(oc.tool);
    HexCutter<> first;
    REQUIRE(first.cut(m, tool).valid);
    const std::vector<Vec3> once = m.points();
    const std::size_t n = m.n_cells();
    HexCutter<> again;
    const CutReport r = again.cut(m, tool);
    CHECK(r.valid);
    CHECK(r.unchanged);
    CHECK(m.n_cells() == n);
    REQUIRE(m.n_vertices() == once.size());
    std::size_t moved = 0;
    for (VertexHandle v : m.vertices()) moved += !(m.point(v) == once[std::size_t(v.idx())]);
    CHECK(moved == 0);
  }
}

TEST_CASE("defeature: a tool face narrower than half a cell is let go and listed; the cut stays valid") {
  // a box notch at the corner of a 10^3 grid of the unit cube whose vertical edge carries a
  // 45-degree chamfer 0.03 wide (0.3 h): a face of its own between two creases
  const double c = 0.03 / std::sqrt(2.0);
  const double x0 = 0.64, y0 = 0.57;
  const std::vector<Vec3> outline = {Vec3(x0 + c, y0, 0), Vec3(1.4, y0, 0), Vec3(1.4, 1.4, 0), Vec3(x0, 1.4, 0), Vec3(x0, y0 + c, 0)};
  hexcut_test::Soup tool = hexcut_test::make_outline_prism(outline, 0.9);
  for (auto& p : tool.v) p.z() += 0.53;
  MeshData grid = make_grid(10, 10, 10);
  HexMesh m = to_mesh(grid);
  HexCutter<> cutter;
  const CutReport r = cutter.cut(m, hexcut_test::to_mesh(tool));
  CHECK(r.valid);
  std::size_t let_go = 0;
  for (const auto& e : r.relaxed)
    if (e.step == "let_go") {
      ++let_go;
      CHECK(e.entity == "face");
      CHECK(e.reason.find("0.29 h wide") != std::string::npos);
    }
  CHECK(let_go == 1);
  CHECK(r.notice.find("1 tool faces narrower than 0.5 h let go") != std::string::npos);
  // kept, the chamfer's two creases 0.3 h apart are both matched
  HexMesh k = to_mesh(grid);
  HexCutter<> keep;
  keep.options().min_feature = 0.0;
  keep.options().throw_if_invalid = false;
  const CutReport rk = keep.cut(k, hexcut_test::to_mesh(tool));
  std::size_t kept_let_go = 0;
  for (const auto& e : rk.relaxed) kept_let_go += e.step == "let_go";
  CHECK(kept_let_go == 0);
  MESSAGE("chamfer 0.3 h: let go SJ min " << r.quality.min << "; kept SJ min " << rk.quality.min << (rk.valid ? "" : " (invalid)"));
}

TEST_CASE("classification: a hex whose centre a thin spike of the tool reaches goes, though no node is inside") {
  // a needle 0.2 h thick pokes into the top of a 6^3 grid down to the middle of a cell: it
  // passes between the nodes of the hexes it enters
  const double h = 1.0 / 6.0;
  hexcut_test::Soup needle = hexcut_test::make_prism(8, 0.1 * h, 1.0);
  for (auto& p : needle.v) p += Vec3(0.5 * h + 2 * h, 0.5 * h + 2 * h, 1.0 - 0.6 * h);
  HexMesh m = to_mesh(make_grid(6, 6, 6));
  HexCutter<> cutter;
  cutter.options().throw_if_invalid = false;
  cutter.options().min_feature = 0.0;
  const CutReport r = cutter.cut(m, hexcut_test::to_mesh(needle));
  double centre_inside = 0;
  for (const auto& st : r.stages)
    if (st.name == "classify")
      for (const auto& [k, x] : st.counts) if (k == "centre_inside") centre_inside = x;
  CHECK(centre_inside == 1);  // the top hex it reaches into; the one below holds no centre
  // a needle a fifth of a cell thick is below what the cells resolve (min_feature 0 keeps it):
  // the cut may fail, but never silently with a hex left inside
  if (r.valid) CHECK(r.check.inside_tool == 0);
  else CHECK(r.invalid_reason.find(" inside ") != std::string::npos);
  MESSAGE("needle: valid " << r.valid << ", " << r.n_hex_out << " hexes, SJ min " << r.quality.min);
}

TEST_CASE("classification: a tool that holds every hex but leaves a layer thinner than a cell is refused by place, not called swallowing") {
  // the box ends 0.02 below the top of the unit cube (8^3 cells, h = 0.125): a 0.16 h layer
  const hexcut_test::Soup tool = hexcut_test::make_cube(Vec3(-0.5, -0.5, -0.5), Vec3(1.5, 1.5, 0.98));
  HexMesh m = to_mesh(make_grid(8, 8, 8));
  HexCutter<> cutter;
  cutter.options().throw_if_invalid = false;
  const CutReport r = cutter.cut(m, hexcut_test::to_mesh(tool));
  CHECK_FALSE(r.valid);
  CHECK(r.unchanged);
  CHECK(m.n_cells() == 512);
  CHECK(r.invalid_reason.find("up to 0.16 h thick") != std::string::npos);
  CHECK(r.invalid_reason.find("cannot resolve") != std::string::npos);
  CHECK(r.invalid_reason.find("swallows") == std::string::npos);
}
