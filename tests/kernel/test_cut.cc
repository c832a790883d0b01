// The whole cut (mesh minus tool) on analytic cases: a corner notch, a through hole, a spherical
// pocket and a chamfer. Every output is checked for validity (hexes, no inversion, a quality
// floor), for where its boundary lies (input boundary or tool), for the NAGES points being mesh
// nodes, for nothing left inside the tool, and for far nodes untouched. Figures (hex counts,
// quality floors) were measured on this code and are asserted exactly: the cut is deterministic.
//
// Also: swappable policies (a Dijkstra path finder, other weights) cutting the notch, and the
// two documented edge cases (a tool that misses, a tool that swallows the mesh).
#include <doctest/doctest.h>

#include <hexcut/Core/Generators.hh>
#include <hexcut/hexcut.hh>

#include "../tool_fixtures.hh"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

using namespace hexcut;

namespace {

hexcut_test::Soup translated(hexcut_test::Soup _s, const Vec3& _d) {
  for (auto& p : _s.v) p += _d;
  return _s;
}

/// Rotates (proper rotation: keeps the outward orientation) then translates.
hexcut_test::Soup transformed(hexcut_test::Soup _s, const Eigen::Matrix3d& _R, const Vec3& _t) {
  for (auto& p : _s.v) p = _R * p + _t;
  return _s;
}

struct CaseInput {
  MeshData grid;
  hexcut_test::Soup tool;
};

/// grid 12^3 of the unit cube, box tool off the grid lines over the corner (1,1,1)
CaseInput notch_case() {
  return {make_grid(12, 12, 12), hexcut_test::make_cube(Vec3(0.613, 0.613, 0.613), Vec3(1.5, 1.5, 1.5))};
}
/// plate 16x16x6 of [0,1]^2 x [0,0.4]
MeshData plate() { return make_grid(16, 16, 6, Vec3(0, 0, 0), Vec3(1, 1, 0.4)); }
/// 64-sided cylinder r 0.25, axis z through (0.51, 0.49), z in [-0.1, 0.5]
CaseInput hole_case() {
  return {plate(), translated(hexcut_test::make_prism(64, 0.25, 0.6), Vec3(0.51, 0.49, -0.1))};
}
/// icosphere (3 subdivisions, 1280 triangles) r 0.3 centred 0.02 above the top face
CaseInput pocket_case() { return {plate(), hexcut_test::make_sphere(3, 0.3, Vec3(0.507, 0.493, 0.42))}; }
/// box [0,1.2]x[0,0.8]x[0,0.8] (12x8x8); a box tool whose bottom face is the plane through the
/// edge y = z = 0.8 tilted 45 degrees about x, cutting 0.15 deep (0.212 wide on both faces)
CaseInput chamfer_case() {
  const double a = 1.0 / std::sqrt(2.0), depth = 0.15;
  Eigen::Matrix3d R;
  R.col(0) = Vec3(1, 0, 0);
  R.col(1) = Vec3(0, a, -a);  // along the chamfer face, across the edge
  R.col(2) = Vec3(0, a, a);   // the chamfer normal
  const double c = 0.8 * std::sqrt(2.0) - depth;  // plane n.p = c
  return {make_grid(12, 8, 8, Vec3(0, 0, 0), Vec3(1.2, 0.8, 0.8)),
          transformed(hexcut_test::make_cube(Vec3(-0.5, -0.6, 0.0), Vec3(1.7, 0.6, 0.8)), R, c * R.col(2))};
}

struct Measured {
  std::size_t n_hex = 0;
  double min_sj = 0, avg_sj = 0;
};

/// Cuts and checks everything the brief asks of an output. Returns the figures.
template <class Traits = DefaultCutTraits>
Measured cut_and_check(const std::string& _name, const CaseInput& _in, typename Traits::Weights _w = {},
                        CutOptions _o = {}) {
  INFO("case " << _name);
  HexMesh m = to_mesh(_in.grid);
  const HexMesh input = to_mesh(_in.grid);  // (HexMeshT is not copyable)
  auto orig = m.add_vertex_property<int>("test:orig_id", -1);
  for (VertexHandle v : m.vertices()) m.property(orig, v) = v.idx();
  ToolMesh tool = hexcut_test::to_mesh(_in.tool);
  REQUIRE(!CgalKernel::self_intersection(tool));
  CgalKernel tk(tool);

  HexCutterT<HexMesh, Traits> cutter(_w, _o);
  const CutReport& rep = cutter.cut(m, tool);
  REQUIRE(!rep.unchanged);
  const double h = rep.h;

  // all output cells are valid hexes: 8 distinct live nodes, finite positions
  std::size_t bad = 0;
  for (CellHandle c : m.cells()) {
    std::set<int> ids;
    for (VertexHandle v : m.cell_vertices(c)) {
      ids.insert(v.idx());
      if (v.idx() < 0 || std::size_t(v.idx()) >= m.n_vertices() || !m.point(v).allFinite()) ++bad;
    }
    if (ids.size() != 8) ++bad;
  }
  CHECK(bad == 0);
  CHECK(rep.n_hex_out == m.n_cells());

  // quality, recomputed here
  std::vector<double> sj;
  for (CellHandle c : m.cells()) sj.push_back(ScaledJacobian::evaluate(m.cell_points(c)));
  QualityStats q = quality_stats_from_values(sj);
  CHECK(q.inverted == 0);
  CHECK(rep.quality.inverted == 0);
  CHECK(q.min == rep.quality.min);
  CHECK(q.max <= 1.0 + 1e-12);  // no degenerate (zero-length edge) hex: those read +1e30
  // valid inside too, not only at the nine points: every hex of the changed region proven
  CHECK(rep.validity.checked > 0);
  CHECK(rep.validity.twisted == 0);
  CHECK(rep.validity.undecided == 0);
  CHECK(rep.validity.min_sampled > 0);

  // every output boundary node is on the input boundary or on the tool
  BoundaryModelT<HexMesh> bm_in = build_boundary_model(input);
  CgalKernel bk(bm_in.surface);
  std::size_t stray = 0;
  double worst = 0;
  for (VertexHandle v : m.vertices()) {
    if (!m.is_boundary(v)) continue;
    const Vec3& p = m.point(v);
    double d = std::sqrt(std::min(bk.closest(p).sq_dist, tk.closest(p).sq_dist));
    worst = std::max(worst, d);
    if (d >= 1e-6) {
      ++stray;
      MESSAGE(_name << ": boundary node " << v.idx() << " at " << p.transpose() << " (input node " << m.property(orig, v)
                    << ") is " << std::sqrt(bk.closest(p).sq_dist) << " from the input boundary, "
                    << std::sqrt(tk.closest(p).sq_dist) << " from the tool");
    }
  }
  INFO("worst boundary node distance " << worst);
  CHECK(stray == 0);

  // the NAGES points are mesh nodes
  std::size_t unmatched = 0;
  for (auto& np : cutter.nages().points) {
    double best = std::numeric_limits<double>::infinity();
    for (VertexHandle v : m.vertices()) best = std::min(best, (m.point(v) - np.p).norm());
    if (best >= 1e-9) { ++unmatched; MESSAGE(_name << ": NAGES point " << np.p.transpose() << " is " << best << " from the nearest node"); }
  }
  CHECK(unmatched == 0);

  // no hex centroid inside the tool
  std::size_t inside = 0;
  for (CellHandle c : m.cells()) {
    Vec3 g(0, 0, 0);
    for (VertexHandle v : m.cell_vertices(c)) g += m.point(v) / 8.0;
    inside += tk.inside(g);
  }
  CHECK(inside == 0);

  // nodes farther than 4h from the tool (and outside it) are kept, bit-identical
  std::vector<unsigned char> far(input.n_vertices(), 0);
  std::size_t n_far = 0;
  for (VertexHandle v : input.vertices()) {
    const Vec3& p = input.point(v);
    far[v.idx()] = !tk.inside(p) && tk.closest(p).sq_dist > 16 * h * h;
    n_far += far[v.idx()];
  }
  std::size_t kept_far = 0, moved_far = 0;
  for (VertexHandle v : m.vertices()) {
    int o = m.property(orig, v);
    if (o < 0 || !far[o]) continue;
    ++kept_far;
    const Vec3& a = m.point(v);
    const Vec3& b = input.point(VertexHandle(o));
    moved_far += !(a.x() == b.x() && a.y() == b.y() && a.z() == b.z());
  }
  CHECK(n_far > 0);
  CHECK(kept_far == n_far);
  CHECK(moved_far == 0);

  MESSAGE(_name << ": " << rep.n_hex_in << " -> " << rep.n_hex_out << " hexes, SJ min " << q.min << " avg " << q.avg
                << ", nages gp/ip/ge/il/f " << rep.nages_gp << "/" << rep.nages_ip << "/" << rep.nages_ge << "/"
                << rep.nages_il << "/" << rep.nages_f << ", " << rep.seconds_total << " s");
  return {m.n_cells(), q.min, q.avg};
}

}  // namespace

// Measured on this code (Release, x86-64, commit 6e2fbf7); the quality floor is the measured
// min - 0.02:
//   notch   1728 -> 1603 hexes, SJ min 0.78734 avg 0.99811 (125 deleted; not pillowed: matching
//           alone leaves the kept hexes above CutOptions::pillow_skip_min)
//           1728 -> 1678 with PillowMode::Always, SJ min 0.57735 avg 0.99430 (75 pillowed)
//   hole    1536 -> 1356 hexes, SJ min 0.66567 avg 0.97282 (0.70357 / 0.97330 at e73af0b)
//   pocket  1536 -> 1486 hexes, SJ min 0.60367 avg 0.93595
//   chamfer  768 ->  768 hexes, SJ min 0.70554 avg 0.97128 (72 deleted, 72 pillowed)
TEST_CASE("cut: corner notch") {
  auto r = cut_and_check("notch", notch_case());
  CHECK(r.n_hex == 1603);
  CHECK(r.min_sj >= 0.7873 - 0.02);
}

TEST_CASE("cut: corner notch, pillowed on request") {
  CutOptions o;
  o.pillow = PillowMode::Always;
  auto r = cut_and_check("notch/always", notch_case(), {}, o);
  CHECK(r.n_hex == 1678);
  CHECK(r.min_sj >= 0.5773 - 0.02);
}

TEST_CASE("cut: through hole") {
  auto r = cut_and_check("hole", hole_case());
  CHECK(r.n_hex == 1356);
  CHECK(r.min_sj >= 0.6656 - 0.02);
}

TEST_CASE("cut: spherical pocket") {
  auto r = cut_and_check("pocket", pocket_case());
  CHECK(r.n_hex == 1486);
  CHECK(r.min_sj >= 0.6036 - 0.02);
}

TEST_CASE("cut: chamfer") {
  auto r = cut_and_check("chamfer", chamfer_case());
  CHECK(r.n_hex == 768);
  CHECK(r.min_sj >= 0.7055 - 0.02);
}

TEST_CASE("cut: a tool that misses leaves the mesh unchanged") {
  HexMesh m = to_mesh(make_grid(6, 6, 6));
  const auto before = m.points();
  HexCutter<> cutter;
  const CutReport& rep = cutter.cut(m, hexcut_test::to_mesh(hexcut_test::make_cube(Vec3(1.3, 0.2, 0.2), Vec3(1.9, 0.8, 0.8))));
  CHECK(rep.unchanged);
  CHECK(rep.notice == "the tool misses the mesh; the mesh is unchanged");
  CHECK(cutter.nages().empty());
  CHECK(m.n_cells() == 216);
  CHECK(rep.n_hex_out == 216);
  CHECK(m.points() == before);
}

TEST_CASE("cut: a tool that swallows the mesh throws") {
  HexMesh m = to_mesh(make_grid(4, 4, 4));
  HexCutter<> cutter;
  ToolMesh big = hexcut_test::to_mesh(hexcut_test::make_cube(Vec3(-1, -1, -1), Vec3(2, 2, 2)));
  CHECK_THROWS_AS(cutter.cut(m, big), hexcut::Error);
  // also when the mesh boundary touches the tool from inside
  HexMesh m2 = to_mesh(make_grid(4, 4, 4));
  CHECK_THROWS_AS(cutter.cut(m2, hexcut_test::to_mesh(hexcut_test::make_cube(Vec3(0, 0, 0), Vec3(1, 1, 1)))), hexcut::Error);
}

// ---- swappable policies: override one member of the bundle, the core is untouched ----------

namespace {
struct PlainDijkstra : hexcut::DefaultCutTraits {
  template <class W> using PathFinder = hexcut::DijkstraPathFinder_for<W>;
};
struct Heavy : hexcut::DefaultCutTraits {
  using Weights = hexcut::FixedWeightsT<5, 2>;
};
static_assert(std::is_same_v<HexCutterT<HexMesh, PlainDijkstra>::PathFinder, DijkstraPathFinder_for<DefaultWeights>>);
static_assert(std::is_same_v<HexCutterT<HexMesh, Heavy>::PathFinder, CostAStarPathFinderT<FixedWeightsT<5, 2>>>);
static_assert(std::is_same_v<HexCutterT<HexMesh, Heavy>::FaceMatcher, RegionFaceMatcherT<FixedWeightsT<5, 2>>>);
static_assert(HexCutterT<HexMesh, Heavy>::Weights::lambda() == 5.0 && HexCutterT<HexMesh, Heavy>::Weights::a() == 2.0);
}  // namespace

TEST_CASE("cut: policies: a Dijkstra path finder cuts the notch") {
  auto r = cut_and_check<PlainDijkstra>("notch/PlainDijkstra", notch_case());
  CHECK(r.n_hex == 1603);
  CHECK(r.min_sj >= 0.7873 - 0.02);
}

TEST_CASE("cut: policies: weights lambda 5, a 2 cut the notch") {
  auto r = cut_and_check<Heavy>("notch/Heavy", notch_case());
  CHECK(r.n_hex == 1603);
  CHECK(r.min_sj >= 0.7873 - 0.02);
}

TEST_CASE("cut: policies: run-time weights equal to the defaults give the default cut") {
  auto a = cut_and_check("notch/default", notch_case());
  struct Runtime : DefaultCutTraits { using Weights = RuntimeWeights; };
  auto b = cut_and_check<Runtime>("notch/RuntimeWeights{3,3}", notch_case(), RuntimeWeights{3.0, 3.0});
  CHECK(a.n_hex == b.n_hex);
  CHECK(a.min_sj == b.min_sj);
  CHECK(a.avg_sj == b.avg_sj);
}
// The overrides are really called: a path finder and weights that count their uses.
namespace {
int g_find_calls = 0, g_lambda_calls = 0, g_a_calls = 0;
struct CountingWeights {
  double lambda() const { ++g_lambda_calls; return 3.0; }
  double a() const { ++g_a_calls; return 3.0; }
};
template <class W>
struct CountingFinder : AStarPathFinderT<W> {
  CountingFinder() = default;
  explicit CountingFinder(const W& _w) : AStarPathFinderT<W>(_w) {}
  std::vector<int> find(const PathGraph& _g, const PathRequest& _r) const {
    ++g_find_calls;
    return AStarPathFinderT<W>::find(_g, _r);
  }
};
struct Counting : DefaultCutTraits {
  using Weights = CountingWeights;
  template <class W> using PathFinder = CountingFinder<W>;
};
}  // namespace

TEST_CASE("cut: policies: the overridden members are the ones called") {
  g_find_calls = g_lambda_calls = g_a_calls = 0;
  auto a = cut_and_check("notch/default", notch_case());
  auto b = cut_and_check<Counting>("notch/Counting", notch_case());
  MESSAGE("Counting: " << g_find_calls << " path searches, " << g_lambda_calls << " lambda() and " << g_a_calls
                       << " a() calls");
  CHECK(g_find_calls > 0);    // edge matching searched with our finder
  CHECK(g_lambda_calls > 0);  // A* read lambda from our weights
  CHECK(g_a_calls > 0);       // face matching read a from our weights
  // same values as the defaults, so the same mesh
  CHECK(a.n_hex == b.n_hex);
  CHECK(a.min_sj == b.min_sj);
  CHECK(a.avg_sj == b.avg_sj);
}

// ---- degenerate configurations, decided by exact predicates and carried through to a valid mesh ----
namespace {
CaseInput grid10_with_box(const Vec3& lo, const Vec3& hi) { return {make_grid(10, 10, 10), hexcut_test::make_cube(lo, hi)}; }
const Nages& nages_of(const CaseInput& in, HexCutterT<HexMesh, DefaultCutTraits>& cutter) {
  HexMesh m = to_mesh(in.grid);
  ToolMesh tool = hexcut_test::to_mesh(in.tool);
  cutter.options().stop_after_nages = true;
  cutter.cut(m, tool);
  return cutter.nages();
}
/// A box over one corner of the block: 1 gp, 6 ip, 3 ge, 6 il, 3 f.
void check_box_corner_nages(const Nages& N) {
  CHECK(N.count(NagesKind::gp) == 1);
  CHECK(N.count(NagesKind::ip) == 6);
  CHECK(N.count(NagesKind::ge) == 3);
  CHECK(N.count(NagesKind::il) == 6);
  CHECK(N.count(NagesKind::f) == 3);
}
}  // namespace

TEST_CASE("degenerate: tool corner on a mesh node, tool faces on grid planes, tool edges along mesh edges") {
  CaseInput in = grid10_with_box(Vec3(0.6, 0.6, 0.6), Vec3(1.5, 1.5, 1.5));
  HexCutterT<HexMesh, DefaultCutTraits> cutter;
  const Nages& N = nages_of(in, cutter);
  check_box_corner_nages(N);
  bool corner = false;
  for (auto& p : N.points) corner |= p.kind == NagesKind::gp && (p.p - Vec3(0.6, 0.6, 0.6)).norm() < 1e-12;
  CHECK(corner);
  Measured r = cut_and_check("on-grid notch", in);
  CHECK(r.min_sj >= 0.5);
}

TEST_CASE("degenerate: tool corner on a mesh edge, and on a mesh face") {
  for (Vec3 lo : {Vec3(0.65, 0.6, 0.6), Vec3(0.65, 0.65, 0.6)}) {
    CaseInput in = grid10_with_box(lo, Vec3(1.5, 1.5, 1.5));
    HexCutterT<HexMesh, DefaultCutTraits> cutter;
    const Nages& N = nages_of(in, cutter);
    check_box_corner_nages(N);
    Measured r = cut_and_check("corner on an edge/face", in);
    CHECK(r.min_sj >= 0.3);
  }
}

TEST_CASE("degenerate: a tool face coplanar with the mesh boundary is excluded from the NAGES") {
  // a pocket whose top face lies in the mesh's top face z = 1
  CaseInput in = grid10_with_box(Vec3(0.33, 0.27, 0.55), Vec3(0.71, 0.68, 1.0));
  HexCutterT<HexMesh, DefaultCutTraits> cutter;
  const Nages& N = nages_of(in, cutter);
  CHECK(N.excluded_patches.size() == 1);
  CHECK(N.count(NagesKind::f) == 5);  // four walls and the floor
  CHECK(N.count(NagesKind::gp) == 4); // the floor corners
  std::size_t top = 0;
  for (auto& p : N.points) top += std::abs(p.p.z() - 1.0) < 1e-12;
  CHECK(top == 4);                    // the mouth corners, on the top face
  Measured r = cut_and_check("coplanar pocket", in);
  CHECK(r.min_sj >= 0.3);
}
