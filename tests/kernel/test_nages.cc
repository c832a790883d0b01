// Stage 1 (NAGES) on analytic cases: exact counts and coordinates of the new geometry entities
// (gp/ip points, ge/il edges, f faces) for tools whose intersection with a structured grid is
// known in closed form.
#include <doctest/doctest.h>

#include <hexcut/Core/Generators.hh>
#include <hexcut/hexcut.hh>

#include "../tool_fixtures.hh"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

using namespace hexcut;

namespace {

hexcut_test::Soup translated(hexcut_test::Soup _s, const Vec3& _d) {
  for (auto& p : _s.v) p += _d;
  return _s;
}

/// compute_nages as the cutter calls it: boundary model, tool feature graph, the two kernels.
struct NagesRun {
  HexMesh mesh;
  ToolMesh tool;
  FeatureGraph fg;
  BoundaryModelT<HexMesh> bm;
  Nages N;
};

NagesRun run_nages(const MeshData& _grid, const hexcut_test::Soup& _tool, double _angle = 30.0) {
  NagesRun r;
  r.mesh = to_mesh(_grid);
  r.tool = hexcut_test::to_mesh(_tool);
  r.fg = build_feature_graph(r.tool, _angle);
  CgalKernel tk(r.tool);
  tk.set_patches(r.fg.face_patch, r.fg.n_patches);
  r.bm = build_boundary_model(r.mesh, _angle);
  CgalKernel bk(r.bm.surface);
  bk.set_patches(r.bm.surface_face_patch, r.bm.n_patches);
  r.N = compute_nages(r.mesh, r.bm, r.tool, r.fg, tk, bk);
  return r;
}

/// Distance from _p to the nearest NAGES point of kind _k (infinity if none).
double nearest_point(const Nages& _N, NagesKind _k, const Vec3& _p, int* _index = nullptr) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < _N.points.size(); ++i) {
    if (_N.points[i].kind != _k) continue;
    double d = (_N.points[i].p - _p).norm();
    if (d < best) { best = d; if (_index) *_index = int(i); }
  }
  return best;
}

std::vector<const NagesEdge*> edges_of(const Nages& _N, NagesKind _k) {
  std::vector<const NagesEdge*> r;
  for (auto& e : _N.edges) if (e.kind == _k) r.push_back(&e);
  return r;
}

/// Largest distance of a curve sample from the segment [a, b].
double off_segment(const Curve& _c, const Vec3& _a, const Vec3& _b) {
  double m = 0;
  for (auto& p : _c.points()) {
    Vec3 d = _b - _a;
    double t = std::clamp((p - _a).dot(d) / d.squaredNorm(), 0.0, 1.0);
    m = std::max(m, (_a + t * d - p).norm());
  }
  return m;
}

bool same_ends(const Curve& _c, const Vec3& _a, const Vec3& _b, double _tol) {
  return ((_c.front() - _a).norm() < _tol && (_c.back() - _b).norm() < _tol) ||
         ((_c.front() - _b).norm() < _tol && (_c.back() - _a).norm() < _tol);
}

constexpr double kTol = 1e-9;

}  // namespace

TEST_CASE("nages: a box tool cutting a cube corner") {
  // unit cube, 10^3 hexes; the tool box [0.63,1.5]x[0.57,1.5]x[0.52,1.5] (off the grid lines)
  const Vec3 c(0.63, 0.57, 0.52);
  auto r = run_nages(make_grid(10, 10, 10), hexcut_test::make_cube(c, Vec3(1.5, 1.5, 1.5)));
  const Nages& N = r.N;
  REQUIRE(r.fg.n_patches == 6);
  REQUIRE(r.fg.corners.size() == 8);

  CHECK(N.count(NagesKind::gp) == 1);
  CHECK(N.count(NagesKind::ip) == 6);
  CHECK(N.points.size() == 7);
  CHECK(N.count(NagesKind::ge) == 3);
  CHECK(N.count(NagesKind::il) == 6);
  CHECK(N.count(NagesKind::f) == 3);
  CHECK(N.excluded_patches.empty());

  // the one tool corner inside the mesh
  int gp = -1;
  CHECK(nearest_point(N, NagesKind::gp, c, &gp) < kTol);
  if (gp >= 0) CHECK(N.points[gp].tool_vertex >= 0);
  // where the 3 tool edges through c leave the cube
  const Vec3 exits[3] = {{1, 0.57, 0.52}, {0.63, 1, 0.52}, {0.63, 0.57, 1}};
  // where the 3 cube edges x=y=1, x=z=1, y=z=1 cross the tool faces z=0.52, y=0.57, x=0.63
  const Vec3 crossings[3] = {{1, 1, 0.52}, {1, 0.57, 1}, {0.63, 1, 1}};
  for (auto& p : exits) { INFO("exit " << p.transpose()); CHECK(nearest_point(N, NagesKind::ip, p) < kTol); }
  for (auto& p : crossings) { INFO("crossing " << p.transpose()); CHECK(nearest_point(N, NagesKind::ip, p) < kTol); }

  // ge: the three tool edges from c to their exits, straight
  auto ge = edges_of(N, NagesKind::ge);
  for (auto& p : exits) {
    int n = 0;
    for (auto* e : ge)
      if (same_ends(e->curve, c, p, kTol)) {
        ++n;
        CHECK(!e->curve.closed());
        CHECK(off_segment(e->curve, c, p) < kTol);
        CHECK(e->curve.length() == doctest::Approx((p - c).norm()).epsilon(1e-12));
        CHECK(e->side_patches[0] >= 0);
        CHECK(e->side_patches[1] >= 0);
        CHECK(e->side_patches[0] != e->side_patches[1]);
      }
    INFO("ge to " << p.transpose());
    CHECK(n == 1);
  }

  // il: on each cube face x=1, y=1, z=1 two segments, exit -> crossing and crossing -> exit
  const std::pair<Vec3, Vec3> il_expected[6] = {
      {exits[0], crossings[0]}, {exits[0], crossings[1]},   // face x = 1
      {exits[1], crossings[0]}, {exits[1], crossings[2]},   // face y = 1
      {exits[2], crossings[1]}, {exits[2], crossings[2]}};  // face z = 1
  auto il = edges_of(N, NagesKind::il);
  for (auto& [a, b] : il_expected) {
    int n = 0;
    for (auto* e : il)
      if (same_ends(e->curve, a, b, kTol)) {
        ++n;
        CHECK(!e->curve.closed());
        CHECK(off_segment(e->curve, a, b) < kTol);
        CHECK(e->p0 >= 0);
        CHECK(e->p1 >= 0);
        CHECK(e->tool_patch >= 0);
        CHECK(e->mesh_patch >= 0);
      }
    INFO("il " << a.transpose() << " -> " << b.transpose());
    CHECK(n == 1);
  }
  // every NAGES point coordinate is one of the 7 expected ones
  for (auto& p : N.points) {
    double d = (p.p - c).norm();
    for (auto& q : exits) d = std::min(d, (p.p - q).norm());
    for (auto& q : crossings) d = std::min(d, (p.p - q).norm());
    CHECK(d < kTol);
  }
  // f: the tool patches of the faces x=0.63, y=0.57, z=0.52
  std::vector<int> fp;
  for (auto& f : N.faces) fp.push_back(f.tool_patch);
  std::sort(fp.begin(), fp.end());
  CHECK(std::unique(fp.begin(), fp.end()) == fp.end());
  // each patch lies in one of those planes: its faces have a vertex with that coordinate
  // and a normal along that axis
  std::vector<int> planes;
  for (auto& f : N.faces) {
    int plane = -1;
    for (auto fh : r.tool.faces()) {
      if (r.fg.face_patch[fh.idx()] != f.tool_patch) continue;
      auto n = r.tool.normal(fh);
      auto p = r.tool.point(*r.tool.cfv_begin(fh));
      for (int k = 0; k < 3; ++k)
        if (std::abs(std::abs(n[k]) - 1) < 1e-12 && std::abs(p[k] - c[k]) < kTol) plane = k;
      break;
    }
    planes.push_back(plane);
  }
  std::sort(planes.begin(), planes.end());
  CHECK(planes == std::vector<int>{0, 1, 2});
}

TEST_CASE("nages: a 64-sided cylinder through a plate") {
  // plate [0,1]^2 x [0,0.4], 10 x 10 x 4 hexes; prism r = 0.2 around (0.51, 0.48), z in [-0.1, 0.5]
  const double R = 0.2, cx = 0.51, cy = 0.48;
  auto r = run_nages(make_grid(10, 10, 4, Vec3(0, 0, 0), Vec3(1, 1, 0.4)),
                     translated(hexcut_test::make_prism(64, R, 0.6), Vec3(cx, cy, -0.1)));
  const Nages& N = r.N;
  REQUIRE(r.fg.n_patches == 3);    // side, two caps
  REQUIRE(r.fg.corners.empty());   // the rims turn by 5.6 degrees per vertex
  REQUIRE(r.fg.curves.size() == 2);

  CHECK(N.count(NagesKind::gp) == 0);
  CHECK(N.count(NagesKind::ip) == 0);
  CHECK(N.points.empty());
  CHECK(N.count(NagesKind::ge) == 0);
  CHECK(N.count(NagesKind::il) == 2);
  CHECK(N.count(NagesKind::f) == 1);
  if (N.faces.size() == 1) CHECK(!N.faces[0].tool_faces.empty());

  // the side patch
  const int side = r.fg.face_patch[0];  // make_prism's first face is a side face
  const double r_min = R * std::cos(M_PI / 64);  // chordal tolerance of the 64-gon
  int on_bottom = 0, on_top = 0;
  for (auto* e : edges_of(N, NagesKind::il)) {
    CHECK(e->curve.closed());
    CHECK(e->p0 == -1);
    CHECK(e->p1 == -1);
    CHECK(e->tool_patch == side);
    const double z = e->curve.front().z();
    (std::abs(z) < kTol ? on_bottom : on_top)++;
    double lo = 1e300, hi = 0;
    for (auto& p : e->curve.points()) {
      CHECK(std::abs(p.z() - z) < kTol);
      double rr = std::hypot(p.x() - cx, p.y() - cy);
      lo = std::min(lo, rr);
      hi = std::max(hi, rr);
    }
    CHECK(lo >= r_min - kTol);
    CHECK(hi <= R + kTol);
    // the polygon's perimeter
    CHECK(e->curve.length() == doctest::Approx(64 * 2 * R * std::sin(M_PI / 64)).epsilon(1e-9));
  }
  CHECK(on_bottom == 1);
  CHECK(on_top == 1);
}

TEST_CASE("nages: a tool that only touches the surface") {
  // A box sharing part of the face z = 1 from outside: no volume in common.
  // What the pipeline does (the documented outcome, HexCutterT::cut): NAGES sees the touching
  // face -- its corners and edges lie on the mesh boundary, which counts as inside the mesh for
  // gp/ge (side <= 0) -- and excludes the touching patch; no hex goes, the cut surface is empty,
  // and the cut reports unchanged with the notice "the tool only touches the mesh". Every NAGES
  // entity found lies on the plane z = 1, inside the touching rectangle: nothing reaches into
  // the mesh.
  MeshData grid = make_grid(6, 6, 6);
  const Vec3 lo(0.23, 0.31, 1.0), hi(0.71, 0.77, 1.4);
  hexcut_test::Soup box = hexcut_test::make_cube(lo, hi);
  auto r = run_nages(grid, box);
  MESSAGE("touching box: " << r.N.count(NagesKind::gp) << " gp, " << r.N.count(NagesKind::ip) << " ip, "
          << r.N.count(NagesKind::ge) << " ge, " << r.N.count(NagesKind::il) << " il, " << r.N.faces.size()
          << " f, " << r.N.excluded_patches.size() << " excluded patches");
  auto on_touch = [&](const Vec3& p) {
    return std::abs(p.z() - 1.0) < kTol && p.x() > lo.x() - kTol && p.x() < hi.x() + kTol && p.y() > lo.y() - kTol &&
           p.y() < hi.y() + kTol;
  };
  for (auto& p : r.N.points) CHECK(on_touch(p.p));
  for (auto& e : r.N.edges)
    for (auto& p : e.curve.points()) CHECK(on_touch(p));
  for (auto& f : r.N.faces) CHECK(f.tool_faces.empty());  // no tool triangle centroid in the mesh
  CHECK(r.N.excluded_patches.size() == 1);                 // the touching face z = 1

  HexMesh m = to_mesh(grid);
  const auto before = m.points();
  HexCutter<> cutter;
  const CutReport* rep = nullptr;
  CHECK_NOTHROW(rep = &cutter.cut(m, hexcut_test::to_mesh(box)));
  REQUIRE(rep != nullptr);
  CHECK(rep->unchanged);
  CHECK((rep->notice == "the tool only touches the mesh; the mesh is unchanged" ||
         rep->notice == "the tool misses the mesh; the mesh is unchanged"));
  CHECK(m.n_cells() == 216);
  CHECK(m.points() == before);
  MESSAGE("touching box notice: " << rep->notice);
}

TEST_CASE("nages: a box inside the mesh") {
  const Vec3 lo(0.31, 0.33, 0.35), hi(0.64, 0.66, 0.68);
  auto r = run_nages(make_grid(10, 10, 10), hexcut_test::make_cube(lo, hi));
  const Nages& N = r.N;
  CHECK(N.count(NagesKind::gp) == 8);
  CHECK(N.count(NagesKind::ip) == 0);
  CHECK(N.points.size() == 8);
  CHECK(N.count(NagesKind::ge) == 12);
  CHECK(N.count(NagesKind::il) == 0);
  CHECK(N.count(NagesKind::f) == 6);
  for (int i = 0; i < 8; ++i) {
    Vec3 p(i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2]);
    INFO("corner " << p.transpose());
    CHECK(nearest_point(N, NagesKind::gp, p) < kTol);
  }
  for (auto* e : edges_of(N, NagesKind::ge)) {
    CHECK(!e->curve.closed());
    REQUIRE(e->p0 >= 0);
    REQUIRE(e->p1 >= 0);
    const Vec3 a = N.points[e->p0].p, b = N.points[e->p1].p;
    // an edge of the box: the two corners differ in exactly one coordinate
    int differ = 0;
    for (int k = 0; k < 3; ++k) differ += std::abs(a[k] - b[k]) > kTol;
    CHECK(differ == 1);
    CHECK(same_ends(e->curve, a, b, kTol));
    CHECK(off_segment(e->curve, a, b) < kTol);
  }
  for (auto& f : N.faces) CHECK(f.tool_faces.size() == 2);
}

TEST_CASE("nages: a tool that misses") {
  auto r = run_nages(make_grid(5, 5, 5), hexcut_test::make_cube(Vec3(1.2, 0.2, 0.2), Vec3(1.7, 0.8, 0.8)));
  CHECK(r.N.empty());
  CHECK(r.N.excluded_patches.empty());

  // and through the cutter, stopping after stage 1
  HexMesh m = to_mesh(make_grid(5, 5, 5));
  CutOptions o;
  o.stop_after_nages = true;
  HexCutter<> cutter({}, o);
  cutter.cut(m, hexcut_test::to_mesh(hexcut_test::make_cube(Vec3(1.2, 0.2, 0.2), Vec3(1.7, 0.8, 0.8))));
  CHECK(cutter.nages().empty());
  CHECK(cutter.report().nages_gp + cutter.report().nages_ip + cutter.report().nages_ge + cutter.report().nages_il +
            cutter.report().nages_f == 0);
  CHECK(m.n_cells() == 125);
}

TEST_CASE("nages: a short spur hanging off an intersection line is pruned, a loop and a long spur are not") {
  // a unit square loop 0-1-2-3, a spur 1-4-5 of length 0.3 and a spur 2-6 of length 2
  std::vector<Vec3> pts = {Vec3(0, 0, 0), Vec3(1, 0, 0),   Vec3(1, 1, 0),  Vec3(0, 1, 0),
                           Vec3(1.1, -0.1, 0), Vec3(1.2, -0.25, 0), Vec3(3, 1, 0)};
  std::vector<std::array<int, 2>> ends = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {1, 4}, {4, 5}, {2, 6}};
  auto adjacency = [&] {
    std::vector<std::vector<int>> adj(pts.size());
    for (std::size_t s = 0; s < ends.size(); ++s) { adj[ends[s][0]].push_back(int(s)); adj[ends[s][1]].push_back(int(s)); }
    return adj;
  };
  auto adj = adjacency();
  std::size_t n = 0;
  auto dead = detail::prune_spurs(pts, ends, adj, 0.5, &n);
  CHECK(n == 1);
  CHECK(dead == std::vector<unsigned char>{0, 0, 0, 0, 1, 1, 0});
  CHECK(adj[1].size() == 2);  // no longer a junction
  CHECK(adj[2].size() == 3);  // the long spur stays: a gap the mesh can resolve is not an artefact
  // a closed loop alone has nothing to prune
  ends.resize(4);
  adj = adjacency();
  n = 0;
  dead = detail::prune_spurs(pts, ends, adj, 10.0, &n);
  CHECK(n == 0);
  CHECK(std::count(dead.begin(), dead.end(), 1) == 0);
}

TEST_CASE("nages: two points found for one place are merged, the exact one and the edges' ends stay") {
  // an il junction (point 0) found 0.006 apart from where a tool edge (ge) pierces the
  // boundary (point 1), with a stub edge between them; point 2 is 0.2 away and stays
  Nages N;
  auto pt = [&](const Vec3& p) { NagesPoint q; q.p = p; q.kind = NagesKind::ip; N.points.push_back(q); };
  pt(Vec3(0.5, 0.5, 0.0));
  pt(Vec3(0.506, 0.5, 0.0));
  pt(Vec3(0.7, 0.5, 0.0));
  auto edge = [&](NagesKind k, int a, int b, std::vector<Vec3> poly) {
    NagesEdge e;
    e.kind = k;
    e.p0 = a;
    e.p1 = b;
    e.curve = Curve(std::move(poly), false);
    N.edges.push_back(std::move(e));
  };
  edge(NagesKind::il, 0, 2, {Vec3(0.5, 0.5, 0), Vec3(0.7, 0.5, 0)});
  edge(NagesKind::il, 2, 0, {Vec3(0.7, 0.5, 0), Vec3(0.6, 0.8, 0), Vec3(0.5, 0.5, 0)});
  edge(NagesKind::ge, 1, -1, {Vec3(0.506, 0.5, 0), Vec3(0.5, 0.5, 0.3)});
  edge(NagesKind::il, 0, 1, {Vec3(0.5, 0.5, 0), Vec3(0.506, 0.5, 0)});  // the stub
  detail::merge_near_points(N, 0.05);
  REQUIRE(N.points.size() == 2);
  CHECK(N.points_merged == 1);
  CHECK(N.points[0].p.x() == doctest::Approx(0.506));  // the ge's end: the exact crossing
  CHECK(N.points[1].p.x() == doctest::Approx(0.7));
  REQUIRE(N.edges.size() == 3);  // the stub is gone
  CHECK(N.edges[0].p0 == 0);
  CHECK(N.edges[0].p1 == 1);
  CHECK(N.edges[1].p1 == 0);
  CHECK(N.edges[2].p0 == 0);
  // nothing within the distance: nothing changes
  detail::merge_near_points(N, 0.05);
  CHECK(N.points.size() == 2);
  CHECK(N.edges.size() == 3);
}
