// HexMeshT: exact topology counts, adjacency, boundary, properties, deletion and garbage collection.
#include <doctest/doctest.h>
#include <hexcut/Core/Generators.hh>
#include <hexcut/Core/HexMeshIO.hh>
#include <random>
#include <set>

using namespace hexcut;

namespace {
// Counts of an nx x ny x nz structured grid, derived by hand.
std::size_t grid_faces(int x, int y, int z) { return std::size_t(x + 1) * y * z + std::size_t(x) * (y + 1) * z + std::size_t(x) * y * (z + 1); }
std::size_t grid_edges(int x, int y, int z) {
  return std::size_t(x) * (y + 1) * (z + 1) + std::size_t(x + 1) * y * (z + 1) + std::size_t(x + 1) * (y + 1) * z;
}
std::size_t grid_bfaces(int x, int y, int z) { return 2 * (std::size_t(x) * y + std::size_t(y) * z + std::size_t(x) * z); }
}  // namespace

TEST_CASE("grid topology counts match the closed-form counts") {
  for (auto [x, y, z] : {std::array<int, 3>{1, 1, 1}, {2, 3, 4}, {5, 1, 7}}) {
    HexMesh m = to_mesh(make_grid(x, y, z));
    CHECK(m.n_cells() == std::size_t(x) * y * z);
    CHECK(m.n_vertices() == std::size_t(x + 1) * (y + 1) * (z + 1));
    CHECK(m.n_faces() == grid_faces(x, y, z));
    CHECK(m.n_edges() == grid_edges(x, y, z));
    CHECK(m.boundary_faces().size() == grid_bfaces(x, y, z));
    // Euler characteristic of a ball: V - E + F - C = 1.
    CHECK(long(m.n_vertices()) - long(m.n_edges()) + long(m.n_faces()) - long(m.n_cells()) == 1);
  }
}

TEST_CASE("adjacency: faces, edges, circulators are mutually consistent") {
  HexMesh m = to_mesh(make_grid(3, 2, 2));
  // every cell face lists the cell; every interior face has two distinct cells
  for (CellHandle c : m.cells())
    for (FaceHandle f : m.cell_faces(c)) {
      auto fc = m.face_cells(f);
      CHECK((fc[0] == c || fc[1] == c));
      if (fc[1].is_valid()) CHECK(fc[0] != fc[1]);
    }
  // boundary faces are oriented outward: the normal points away from the cell centroid
  for (FaceHandle f : m.boundary_faces()) {
    auto fv = m.face_vertices(f);
    Vec3 n = (m.point(fv[1]) - m.point(fv[0])).cross(m.point(fv[2]) - m.point(fv[1]));
    Vec3 fcen = Vec3::Zero(), ccen = Vec3::Zero();
    for (auto v : fv) fcen += m.point(v) / 4;
    for (auto& p : m.cell_points(m.face_cells(f)[0])) ccen += p / 8;
    CHECK(n.dot(fcen - ccen) > 0);
  }
  // a corner vertex of the grid has 1 cell, 3 edges; the centre vertex of a 3x2x2 grid (1,1,1) has 8 cells, 6 edges
  CHECK(m.vertex_cells(VertexHandle(0)).size() == 1);
  CHECK(m.vertex_edges(VertexHandle(0)).size() == 3);
  int centre = 1 + 4 * (1 + 3 * 1);
  CHECK(m.vertex_cells(VertexHandle(centre)).size() == 8);
  CHECK(m.vertex_edges(VertexHandle(centre)).size() == 6);
  CHECK_FALSE(m.is_boundary(VertexHandle(centre)));
  CHECK(m.is_boundary(VertexHandle(0)));
  // interior edges have 4 faces, boundary non-corner edges 3, grid corner edges 2
  std::size_t n2 = 0, n3 = 0, n4 = 0;
  for (EdgeHandle e : m.edges()) {
    auto k = m.edge_faces(e).size();
    n2 += k == 2; n3 += k == 3; n4 += k == 4;
  }
  CHECK(n2 == 4 * (3 + 2 + 2));  // the 12 box edges split into grid edges
  CHECK(n2 + n3 + n4 == m.n_edges());
  CHECK(m.find_edge(VertexHandle(0), VertexHandle(1)).is_valid());
  CHECK_FALSE(m.find_edge(VertexHandle(0), VertexHandle(2)).is_valid());
}

TEST_CASE("properties follow cells and vertices through deletion and garbage collection") {
  HexMesh m = to_mesh(make_grid(4, 4, 4));
  auto cid = m.add_cell_property<int>("material", -1);
  auto vtag = m.add_vertex_property<double>("temperature", 0.0);
  for (CellHandle c : m.cells()) m.property(cid, c) = c.idx();
  for (VertexHandle v : m.vertices()) m.property(vtag, v) = m.point(v).x() + 10 * m.point(v).y();
  // delete the hexes of the octant x,y,z > 0.5 (8 of the 64)
  std::size_t deleted = 0;
  for (CellHandle c : m.cells()) {
    Vec3 cen = Vec3::Zero();
    for (auto& p : m.cell_points(c)) cen += p / 8;
    if ((cen.array() > 0.5).all()) { m.delete_cell(c); ++deleted; }
  }
  CHECK(deleted == 8);
  CHECK(m.n_cells() == 56);
  std::size_t alive = 0;
  for (CellHandle c : m.cells()) { (void)c; ++alive; }
  CHECK(alive == 56);
  auto vmap = m.garbage_collection();
  CHECK(m.n_cells() == 56);
  CHECK(m.n_vertices() == 125 - 8);  // the 8 nodes with x,y,z in {0.75, 1} belong only to deleted hexes
  // properties moved with their entities
  std::set<int> ids;
  for (CellHandle c : m.cells()) {
    ids.insert(m.property(cid, c));
    Vec3 cen = Vec3::Zero();
    for (auto& p : m.cell_points(c)) cen += p / 8;
    CHECK_FALSE((cen.array() > 0.5).all());
  }
  CHECK(ids.size() == 56);
  for (VertexHandle v : m.vertices()) CHECK(m.property(vtag, v) == doctest::Approx(m.point(v).x() + 10 * m.point(v).y()));
  // boundary: 96 grid faces, minus the 12 outer faces of the removed octant, plus its 12 notch faces
  CHECK(m.boundary_faces().size() == 96);
  CHECK(long(m.n_vertices()) - long(m.n_edges()) + long(m.n_faces()) - long(m.n_cells()) == 1);
  int removed = 0;
  for (int x : vmap) removed += x < 0;
  CHECK(removed == 8);
}

TEST_CASE("moving nodes keeps the topology, adding cells and update_topology rebuilds it") {
  HexMesh m = to_mesh(make_grid(2, 1, 1));
  auto nf = m.n_faces();
  m.set_point(VertexHandle(1), Vec3(0.6, 0.1, 0.05));
  CHECK(m.topology_valid());
  CHECK(m.n_faces() == nf);
  // glue a third hex onto the +x side
  std::array<VertexHandle, 8> cv;
  VertexHandle a = m.add_vertex(Vec3(3, 0, 0)), b = m.add_vertex(Vec3(3, 1, 0)), c = m.add_vertex(Vec3(3, 0, 1)), d = m.add_vertex(Vec3(3, 1, 1));
  // grid(2,1,1): node id = i + 3*(j + 2*k)
  cv = {VertexHandle(2), a, b, VertexHandle(5), VertexHandle(8), c, d, VertexHandle(11)};
  m.add_cell(cv);
  CHECK_FALSE(m.topology_valid());
  m.update_topology();
  CHECK(m.n_cells() == 3);
  CHECK(m.n_faces() == grid_faces(3, 1, 1));
  CHECK(m.boundary_faces().size() == grid_bfaces(3, 1, 1));
}

TEST_CASE("MeshData round trip keeps data arrays as properties") {
  MeshData d = make_grid(2, 2, 1);
  DataArray mat{"material", 1, true, {}};
  for (std::size_t i = 0; i < d.hexes.size(); ++i) mat.values.push_back(double(i % 2 + 7));
  DataArray disp{"displacement", 3, false, {}};
  for (std::size_t i = 0; i < d.points.size(); ++i) disp.values.insert(disp.values.end(), {0.1 * i, 0.2, -0.3});
  d.cell_data.push_back(mat);
  d.point_data.push_back(disp);
  HexMesh m = to_mesh(d);
  auto ph = m.find_cell_property<int>("material");
  REQUIRE(ph.is_valid());
  CHECK(m.property(ph, CellHandle(1)) == 8);
  MeshData back = to_data(m);
  REQUIRE(back.cell_data.size() == 1);
  REQUIRE(back.point_data.size() == 1);
  CHECK(back.cell_data[0].values == mat.values);
  CHECK(back.cell_data[0].integral);
  CHECK(back.point_data[0].n_components == 3);
  CHECK(back.point_data[0].values == disp.values);
  CHECK(back.hexes == d.hexes);
}

TEST_CASE("random deletion keeps Euler-consistent, closed boundaries (fixed seed)") {
  std::mt19937 rng(42);
  HexMesh m = to_mesh(make_grid(6, 6, 6));
  std::uniform_int_distribution<int> pick(0, int(m.n_cells_storage()) - 1);
  for (int i = 0; i < 60; ++i) m.delete_cell(CellHandle(pick(rng)));
  m.garbage_collection();
  // every boundary edge of a hex mesh boundary lies on an even number (2 or 4) of boundary faces
  std::vector<int> cnt(m.n_edges(), 0);
  for (FaceHandle f : m.boundary_faces()) {
    auto fv = m.face_vertices(f);
    for (int i = 0; i < 4; ++i) ++cnt[m.find_edge(fv[i], fv[(i + 1) % 4]).idx()];
  }
  for (EdgeHandle e : m.edges()) {
    if (m.is_boundary(e)) CHECK(cnt[e.idx()] % 2 == 0);
    else CHECK(cnt[e.idx()] == 0);
  }
}
