// What is refused before a cut, besides the files themselves (issue 27): hexes that overlap
// others (a node number edited), a crack (duplicated nodes) that the tool crosses, and a
// non-manifold boundary edge the tool never reaches. Each passed every earlier check and then
// kept the smoothing busy for minutes. Core suite: the Eigen kernel answers the tool queries.
#include <doctest/doctest.h>

#include <hexcut/Core/Generators.hh>
#include <hexcut/Core/HexMeshIO.hh>
#include <hexcut/Cut/internal/InputStage.hh>
#include <hexcut/Kernel/Eigen/EigenKernelT.hh>
#include <hexcut/Quality/InputHexes.hh>
#include <hexcut/Tool/ToolGenerators.hh>

#include <random>
#include <string>

using namespace hexcut;

namespace {
/// The message of the Error `_f` throws ("" when it throws none).
template <class F>
std::string error_of(F&& _f) {
  try {
    _f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

/// One 2 x 2 x 1 grid on [0, 2] x [0, 1] x [0, 0.5] whose hex at x > 1, y < 0.5 has its own
/// copies of the two nodes at x = 1, y = 0: the face it shared with its neighbour at x < 1
/// becomes two boundary faces on the same points, a crack inside one body (its tip at y = 0.5).
MeshData cracked_body() {
  MeshData m = make_grid(2, 2, 1, Vec3(0, 0, 0), Vec3(2, 1, 0.5));
  for (auto& h : m.hexes) {
    Vec3 c = Vec3::Zero();
    for (int v : h) c += m.points[std::size_t(v)] / 8.0;
    if (!(c.x() > 1 && c.y() < 0.5)) continue;
    for (int& v : h) {
      const Vec3 p = m.points[std::size_t(v)];
      if (p.x() == 1.0 && p.y() == 0.0) {
        m.points.push_back(p);
        v = int(m.points.size()) - 1;
      }
    }
  }
  return m;
}

/// Two 2 x 2 x 1 blocks side by side on [0, 2] x [0, 1] x [0, 0.5], each with its own nodes:
/// the faces at x = 1 are a block interface (two bodies), not a crack.
MeshData two_blocks() {
  MeshData a = make_grid(2, 2, 1, Vec3(0, 0, 0), Vec3(1, 1, 0.5)), b = make_grid(2, 2, 1, Vec3(1, 0, 0), Vec3(2, 1, 0.5));
  const int n = int(a.points.size());
  a.points.insert(a.points.end(), b.points.begin(), b.points.end());
  for (auto h : b.hexes) {
    for (int& v : h) v += n;
    a.hexes.push_back(h);
  }
  return a;
}
}  // namespace

TEST_CASE("input: a hex with another hex's node inside it is unusable, named with the node") {
  MeshData m = make_grid(4, 4, 4);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jitter(-0.02, 0.02);  // of a 0.25 cell: valid, not a grid
  for (Vec3& p : m.points) p += Vec3(jitter(rng), jitter(rng), jitter(rng));
  CHECK(!check_input_hexes(m).unusable);
  CHECK(!first_overlapping_hex(m));
  // hex 21's node 6 (its top far corner) renumbered to the mesh's far corner, pulled out a little
  // (an edited node number): every scaled Jacobian of it stays positive, but it lies across
  // the hexes between
  const int far = int(m.points.size()) - 1;
  m.hexes[21][6] = far;
  m.points[std::size_t(far)] = Vec3(1.3, 1.3, 1.3);
  const auto o = first_overlapping_hex(m);
  REQUIRE(o);
  CHECK(o->cell == 21);
  const InputHexCheck r = check_input_hexes(m);
  REQUIRE(r.unusable);
  CHECK(r.unusable->cell == 21);
  CHECK(r.unusable->what == "overlaps other hexes (node " + std::to_string(o->node) + " lies inside it)");
  // mirrored hexes (reoriented later) are not overlaps
  MeshData g = make_grid(3, 3, 3);
  for (std::size_t c : {std::size_t(0), std::size_t(13)}) reorient_hexes(g, {c});
  const InputHexCheck mirrored = check_input_hexes(g);
  CHECK(mirrored.mirrored.size() == 2);
  CHECK(!mirrored.unusable);
}

TEST_CASE("input: a tool across a crack of duplicated nodes is refused; one away from it is not") {
  const HexMesh m = to_mesh(cracked_body());
  const ToolMesh across = make_box_tool(Vec3(0.7, 0.3, -0.1), Vec3(1.3, 0.7, 0.6));
  CHECK(error_of([&] { internal::check_mesh_boundary<EigenKernel>(m, across); }) ==
        "the tool crosses a crack in the mesh: 2 boundary faces lie on the same points as other boundary faces (duplicated nodes; "
        "the first near 1 0.25 0.25); merge the nodes there, or keep the tool away from them");
  const ToolMesh away = make_box_tool(Vec3(0.1, 0.6, -0.1), Vec3(0.4, 0.9, 0.6));
  CHECK(error_of([&] { internal::check_mesh_boundary<EigenKernel>(m, away); }) == "");
  // the same faces between two bodies are a block interface: cut body by body, not refused
  const HexMesh blocks = to_mesh(two_blocks());
  CHECK(error_of([&] { internal::check_mesh_boundary<EigenKernel>(blocks, across); }) == "");
}

TEST_CASE("input: a non-manifold boundary edge the tool never reaches is refused; one it reaches is not") {
  // two hexes that share one edge only: its boundary quads are four
  MeshData d;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) d.points.emplace_back(i, j, k);
  auto id = [](int i, int j, int k) { return i + 3 * j + 9 * k; };
  d.hexes.push_back({id(0, 0, 0), id(1, 0, 0), id(1, 1, 0), id(0, 1, 0), id(0, 0, 1), id(1, 0, 1), id(1, 1, 1), id(0, 1, 1)});
  d.hexes.push_back({id(1, 1, 0), id(2, 1, 0), id(2, 2, 0), id(1, 2, 0), id(1, 1, 1), id(2, 1, 1), id(2, 2, 1), id(1, 2, 1)});
  const HexMesh m = to_mesh(d);
  const ToolMesh far = make_box_tool(Vec3(10, 10, 10), Vec3(11, 11, 11));
  CHECK(error_of([&] { internal::check_mesh_boundary<EigenKernel>(m, far); }) ==
        "the mesh's boundary is not a manifold: 1 edge lies on more than two boundary faces away from the tool (the first near 1 1 0.5), "
        "so no cut can give a valid mesh; repair the mesh there");
  const ToolMesh near = make_box_tool(Vec3(0.5, 0.5, -0.5), Vec3(1.5, 1.5, 1.5));
  CHECK(error_of([&] { internal::check_mesh_boundary<EigenKernel>(m, near); }) == "");
}
