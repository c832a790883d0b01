// General configurations of the "valid and exact on any geometry" work, each on a small synthetic
// case of its own: what ResultCheck finds, a tool coplanar with the boundary and lying on grid
// planes, a box in general orientation (the staircase corners that CornerPillowing fixes), two
// tools cut one after the other, two tools in one surface, and a void smaller than a hex (the
// case the cut must refuse). Figures were measured on this code and are asserted exactly where
// the cut is deterministic.
#include <doctest/doctest.h>

#include <hexcut/Core/Generators.hh>
#include <hexcut/hexcut.hh>

#include "../tool_fixtures.hh"
#include "cut_checks.hh"

#include <cmath>

using namespace hexcut;

using hexcut_test::transformed;
using hexcut_test::joined;
using hexcut_test::rot_z;
using hexcut_test::stage_count;
using hexcut_test::Verdict;
using hexcut_test::judge;

TEST_CASE("ResultCheck: finds inverted, flat, inside-the-tool hexes and a non-manifold boundary") {
  ToolMesh far_tool = hexcut_test::to_mesh(hexcut_test::make_cube(Vec3(5, 5, 5), Vec3(6, 6, 6)));
  CgalKernel tk(far_tool);
  {  // a 2x2x2 grid is valid
    HexMesh m = to_mesh(make_grid(2, 2, 2));
    ResultCheck r = check_result(m, tk, {CellHandle(0)});
    CHECK(r.valid());
  }
  {  // one node pushed through the opposite face: inverted
    HexMesh m = to_mesh(make_grid(1, 1, 1));
    m.set_point(VertexHandle(0), Vec3(1.5, 1.5, 1.5));
    ResultCheck r = check_result(m, tk, {CellHandle(0)});
    CHECK(r.inverted.size() == 1);
    CHECK(!r.valid());
  }
  {  // flat: node 4 (above node 0) moved into the bottom plane, so the three edges at node 0
     // are coplanar (SJ 0 there, not negative)
    HexMesh m = to_mesh(make_grid(1, 1, 1));
    m.set_point(VertexHandle(4), Vec3(0.5, 0.5, 0.0));
    ResultCheck r = check_result(m, tk, {CellHandle(0)});
    CHECK(r.inverted.size() == 1);
  }
  {  // two cubes sharing only an edge: the boundary is not a manifold there
    MeshData d;
    d.points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(1, 0, 1), Vec3(1, 1, 1),
                Vec3(0, 1, 1), Vec3(2, 1, 0), Vec3(2, 2, 0), Vec3(1, 2, 0), Vec3(2, 1, 1), Vec3(2, 2, 1), Vec3(1, 2, 1)};
    d.hexes = {{0, 1, 2, 3, 4, 5, 6, 7}, {2, 8, 9, 10, 6, 11, 12, 13}};
    HexMesh m = to_mesh(d);
    ResultCheck r = check_result(m, tk, {});
    CHECK(r.inverted.empty());
    CHECK(r.nonmanifold_edges == 1);
    CHECK(!r.valid());
  }
  {  // a small cube around the centre of one hex of a 3^3 grid
    HexMesh m = to_mesh(make_grid(3, 3, 3));
    ToolMesh t = hexcut_test::to_mesh(hexcut_test::make_cube(Vec3(0.45, 0.45, 0.45), Vec3(0.55, 0.55, 0.55)));
    CgalKernel k(t);
    ResultCheck r = check_result(m, k, {});
    REQUIRE(r.inside_tool.size() == 1);
    CHECK(r.inside_tool[0] == CellHandle(13));  // the middle hex
  }
}

TEST_CASE("general: a tool coplanar with the boundary and on grid planes cuts exactly, with no stray lines") {
  // 8^3 grid of the unit cube; the box spans x in [-0.5, 0.5] (one face on the grid plane
  // x = 0.5), y in [0, 1] (both faces coplanar with the boundary), z in [0.5, 1.5]: it removes
  // the quarter x < 0.5, z > 0.5, and every new face lies on grid faces
  HexMesh m = to_mesh(make_grid(8, 8, 8));
  ToolMesh tool = hexcut_test::to_mesh(hexcut_test::make_cube(Vec3(-0.5, 0.0, 0.5), Vec3(0.5, 1.0, 1.5)));
  HexCutter<> cutter;
  const CutReport& r = cutter.cut(m, tool);
  CHECK(r.valid);
  CHECK(r.relaxed.empty());
  CHECK(m.n_cells() == 8 * 8 * 8 - 4 * 8 * 4);
  // the new lines: on the faces y = 0 and y = 1, x = 0.5 and z = 0.5, each split where the tool
  // face changes (4); x = 0.5 on the top face and z = 0.5 on the face x = 0 (2). The tool's y
  // faces are coplanar, and its edges along the mesh's own edges inside the removed quarter
  // make no lines.
  CHECK(r.nages_il == 6);
  CHECK(r.nages_ge == 1);  // the edge x = 0.5, z = 0.5 across the cube
  Verdict v = judge(m, tool);
  CHECK(v.inverted == 0);
  CHECK(v.inside == 0);
  CHECK(v.open_edges == 0);
  CHECK(v.min_sj > 0.8);
  // nothing is left of the removed quarter, and the new faces lie on the grid planes
  std::size_t left = 0, on_planes = 0;
  for (VertexHandle n : m.vertices()) {
    const Vec3& p = m.point(n);
    left += p.x() < 0.5 - 1e-9 && p.z() > 0.5 + 1e-9;
    on_planes += m.is_boundary(n) && ((std::abs(p.x() - 0.5) < 1e-12 && p.z() >= 0.5) || (std::abs(p.z() - 0.5) < 1e-12 && p.x() <= 0.5));
  }
  CHECK(left == 0);
  CHECK(on_planes == 2 * 9 * 5 - 9);  // the grid nodes of the two new faces, their common line once
}

TEST_CASE("general: a box pocket in general orientation is valid, its staircase corners are pillowed") {
  // plate 16x16x6 of [0,1]^2 x [0,0.4]; a box pocket rotated 23 degrees about z, 0.21 deep
  MeshData grid = make_grid(16, 16, 6, Vec3(0, 0, 0), Vec3(1, 1, 0.4));
  auto box = hexcut_test::make_cube(Vec3(-0.22, -0.16, -0.21), Vec3(0.22, 0.16, 0.3));
  ToolMesh tool = hexcut_test::to_mesh(transformed(box, rot_z(23), Vec3(0.51, 0.49, 0.4)));
  auto run = [&](bool _corners, CutReport& _r, Verdict& _v) {
    HexMesh m = to_mesh(grid);
    CutOptions o;
    o.pillow_corners = _corners;
    o.throw_if_invalid = false;
    HexCutter<> cutter(DefaultWeights{}, o);
    _r = cutter.cut(m, tool);
    _v = judge(m, tool);
  };
  CutReport with, without;
  Verdict vw, vo;
  run(true, with, vw);
  run(false, without, vo);
  // the staircase of a rotated edge has quads with three nodes on the curve; they are found
  const std::size_t shrink = stage_count(with, "pillow_corners", "shrink_hexes");
  CHECK(shrink > 0);
  REQUIRE(with.valid);
  CHECK(vw.inverted == 0);
  CHECK(vw.inside == 0);
  CHECK(vw.open_edges == 0);
  CHECK(vw.min_sj > 0.05);
  // the curves and points stay matched: nothing was given up beyond loosening
  for (const auto& e : with.relaxed) CHECK((e.step == "widen" || e.step == "loosen"));
  // without the corner pillows the same cut has to give more up, or fails
  const bool worse = !without.valid || without.relaxed.size() > with.relaxed.size() || vo.min_sj < vw.min_sj;
  CHECK(worse);
  MESSAGE("rotated pocket: " << with.n_hex_out << " hexes, SJ min " << vw.min_sj << ", relaxed " << with.relaxed.size()
                             << "; without corner pillows: valid " << without.valid << ", relaxed " << without.relaxed.size()
                             << ", SJ min " << vo.min_sj);
}

TEST_CASE("general: a rib 1.4 h thick between two pockets, at an angle to the grid, stays whole") {
  // plate 20x20x6 of [0,1]^2 x [0,0.3] (h = 0.05); two pockets 0.15 deep leave a rib 0.07
  // (1.4 h) thick between them, rotated 3 degrees about z: along the rib, most hex columns
  // have a node more than 0.05 h inside a pocket, so the node rule alone cuts the rib through
  const double h = 0.05;
  MeshData grid = make_grid(20, 20, 6, Vec3(0, 0, 0), Vec3(1, 1, 0.3));
  auto pocket = [&](double x0, double x1) { return hexcut_test::make_cube(Vec3(x0, -0.3, 0.15), Vec3(x1, 0.3, 0.4)); };
  const Eigen::Matrix3d R = rot_z(3);
  const Vec3 c(0.5, 0.5, 0);
  ToolMesh tool = hexcut_test::to_mesh(
      transformed(joined(pocket(-0.3, -0.035), pocket(0.035, 0.3)), R, c));
  auto run = [&](double _thin_wall, CutReport& _r, HexMesh& _m) {
    _m = to_mesh(grid);
    CutOptions o;
    o.thin_wall = _thin_wall;
    o.throw_if_invalid = false;
    // the control isolates the thin-wall rule: the refinement retry (RefineOptions::retry)
    // would rescue the rib too, cutting again with cells a third the size (measured: whole)
    o.refinement.retry = _thin_wall > 0;
    HexCutter<> cutter(DefaultWeights{}, o);
    _r = cutter.cut(_m, tool);
  };
  // points on the rib's mid-plane, half way up: inside the result iff the rib is whole
  auto rib_points_inside = [&](HexMesh& _m) {
    _m.update_topology();
    CgalKernel k(build_boundary_model(_m).surface);
    int n = 0;
    for (int i = 0; i <= 20; ++i) n += k.inside(R * Vec3(0, -0.25 + 0.025 * i, 0.225) + c);
    return n;
  };
  CutReport with, without;
  HexMesh mw, mo;
  run(2.0, with, mw);
  run(0.0, without, mo);
  const std::size_t thin = stage_count(with, "classify", "thin");
  CHECK(thin > 0);
  REQUIRE(with.valid);
  Verdict v = judge(mw, tool);
  CHECK(v.inverted == 0);
  CHECK(v.inside == 0);
  CHECK(v.open_edges == 0);
  CHECK(v.min_sj > 0.15);  // measured 0.165
  CHECK(rib_points_inside(mw) == 21);
  // without the thin-wall rule the rib is cut through, or the cut fails
  const int without_inside = without.valid ? rib_points_inside(mo) : -1;
  CHECK(without_inside < 21);
  MESSAGE("rib: " << thin << " hexes kept as thin wall, SJ min " << v.min_sj << ", relaxed " << with.relaxed.size()
                  << "; without: valid " << without.valid << ", rib points inside " << without_inside << " of 21");
  (void)h;
}

TEST_CASE("general: two holes, one after the other, 2 h apart, and two tools in one surface") {
  MeshData grid = make_grid(16, 16, 4, Vec3(0, 0, 0), Vec3(1, 1, 0.25));
  const double h = 1.0 / 16;
  auto cyl = [&](double x, double y) {
    auto s = hexcut_test::make_prism(48, 0.13, 0.6);
    for (auto& p : s.v) p += Vec3(x, y, -0.2);
    return s;
  };
  // walls of the two holes 2 h apart: centres 0.26 + 2h apart
  const double x1 = 0.33, x2 = x1 + 0.26 + 2 * h;
  {
    HexMesh m = to_mesh(grid);
    ToolMesh t1 = hexcut_test::to_mesh(cyl(x1, 0.5)), t2 = hexcut_test::to_mesh(cyl(x2, 0.5));
    HexCutter<> c1;
    CHECK(c1.cut(m, t1).valid);
    m.update_topology();
    HexCutter<> c2;
    CHECK(c2.cut(m, t2).valid);
    Verdict v1 = judge(m, t1), v2 = judge(m, t2);
    CHECK(v1.inverted == 0);
    CHECK(v1.inside + v2.inside == 0);
    CHECK(v1.open_edges == 0);
  }
  {
    HexMesh m = to_mesh(grid);
    ToolMesh both = hexcut_test::to_mesh(joined(cyl(x1, 0.5), cyl(x2, 0.5)));
    HexCutter<> c;
    const CutReport& r = c.cut(m, both);
    CHECK(r.valid);
    CHECK(r.nages_il == 4);  // two circles on the top face, two on the bottom
    Verdict v = judge(m, both);
    CHECK(v.inverted == 0);
    CHECK(v.inside == 0);
    CHECK(v.open_edges == 0);
  }
}

// the paper's own A* search in place of the default exact-cost one
struct PaperSearch : DefaultCutTraits { template <class W> using PathFinder = AStarPathFinderT<W>; };

TEST_CASE("general: blind slots at an angle to the grid: the floor's concave crease is matched and valid") {
  // plate 24x24x8 of [0,1]^2 x [0,1/3] (h = 1/24); stadium slots 6.4 h wide, 2.5 h between
  // their centres, 4.6 h deep, rotated about z. Their floor loop is a closed concave crease
  // with no NAGES point, curved at the ends. A path turning inside a floor or wall quad there
  // puts three of its nodes on the loop; that hex cannot be opened by smoothing, and its
  // corner pillow inverts against the crease. The default finder never turns inside a quad
  // while a path without such a turn exists. (Measured at 31dc03d, where paths could turn
  // inside a quad wherever the loop bends 0.2 rad: slots at 11 and 32 degrees ended invalid,
  // the one at 49 degrees valid with SJ min 0.147 after unmatching; now all four at 0.37-0.40.)
  const double h = 1.0 / 24;
  MeshData grid = make_grid(24, 24, 8, Vec3(0, 0, 0), Vec3(1, 1, 1.0 / 3));
  auto slot = [&](double _phi) {
    auto s = hexcut_test::make_outline_prism(hexcut_test::stadium_outline(3.2 * h, 2.5 * h), 1.0);
    return hexcut_test::to_mesh(transformed(s, rot_z(_phi), Vec3(0.52, 0.47, 1.0 / 3 - 4.6 * h)));
  };
  int valid_default = 0, valid_paper = 0;
  const double angles[] = {11, 32, 49, 71};
  for (double phi : angles) {
    ToolMesh tool = slot(phi);
    CutOptions o;
    o.throw_if_invalid = false;
    HexMesh m = to_mesh(grid);
    HexCutter<> cutter(DefaultWeights{}, o);
    const CutReport& r = cutter.cut(m, tool);
    const Verdict v = judge(m, tool);
    const bool ok = r.valid && v.inverted == 0 && v.inside == 0 && v.open_edges == 0;
    valid_default += ok;
    CHECK(ok);
    CHECK(v.min_sj > 0.2);
    // the features stay matched: nothing was unmatched
    for (const auto& e : r.relaxed) CHECK((e.step == "widen" || e.step == "loosen"));
    HexMesh mp = to_mesh(grid);
    HexCutterT<HexMesh, PaperSearch> paper(DefaultWeights{}, o);
    const CutReport& rp = paper.cut(mp, tool);
    const Verdict vp = judge(mp, tool);
    valid_paper += rp.valid && vp.inverted == 0 && vp.inside == 0 && vp.open_edges == 0 && vp.min_sj > 0.2;
    MESSAGE("blind slot at " << phi << " deg: default valid " << ok << " SJ min " << v.min_sj << " relaxed " << r.relaxed.size()
                             << "; paper's A*: valid " << rp.valid << " SJ min " << vp.min_sj);
  }
  CHECK(valid_default == 4);
  CHECK(valid_default >= valid_paper);
}

TEST_CASE("general: two overlapping blind holes: the floor arcs whose ends nearly meet get their paths") {
  // plate 24x24x8 of [0,1]^2 x [0,1/3] (h = 1/24); one blind pocket 4.8 h deep over two
  // overlapping discs (r 3.3 h and 2.9 h) that leave a narrow spike of material (27 or 40
  // degrees) between them, rotated about z. Each disc's floor arc runs from one cusp round to
  // the other, and the two cusps lie 1.4-1.9 h apart. Searched in one piece, the nodes near the
  // far cusp were reached first from the near one, the short way, and closed with the wrong
  // arc length: both floor arcs had no path in all six (measured at 370660a), the floor and
  // wall regions merged. Now each is searched again in two legs; curves still without a path
  // are said in the report (`no_path`), as many as match_edges counts.
  const double h = 1.0 / 24;
  MeshData grid = make_grid(24, 24, 8, Vec3(0, 0, 0), Vec3(1, 1, 1.0 / 3));
  std::size_t ge_failed = 0, il_failed = 0;
  for (double alpha : {27.0, 40.0})
    for (double phi : {10.0, 37.0, 64.0}) {
      const double ra = 3.3 * h, rb = 2.9 * h;
      const double d = std::sqrt(ra * ra + rb * rb + 2 * ra * rb * std::cos(alpha * M_PI / 180));
      Vec3 mid;
      auto outline = hexcut_test::two_disc_outline(Vec3(-0.45 * d, 0, 0), ra, Vec3(0.55 * d, 0, 0), rb, 48, &mid);
      auto s = hexcut_test::make_outline_prism(outline, 1.0, &mid);
      ToolMesh tool = hexcut_test::to_mesh(transformed(s, rot_z(phi), Vec3(0.5, 0.5, 1.0 / 3 - 4.8 * h)));
      CutOptions o;
      o.throw_if_invalid = false;
      o.relax.enabled = false;  // matching is under test here, not the narrow spike's validity
      HexMesh m = to_mesh(grid);
      HexCutter<> cutter(DefaultWeights{}, o);
      const CutReport& r = cutter.cut(m, tool);
      REQUIRE(cutter.nages().edges.size() == 6);  // 2 floor arcs, 2 rim arcs, 2 vertical cusp edges
      std::size_t said = 0, ge = 0;
      for (const auto& e : r.relaxed) {
        if (e.step != "no_path") continue;
        ++said;
        REQUIRE(e.id >= 0);
        ge += cutter.nages().edges[std::size_t(e.id)].kind == NagesKind::ge;
      }
      CHECK(said == stage_count(r, "match_edges", "failed"));
      CHECK(ge == 0);
      ge_failed += ge;
      il_failed += said - ge;
      MESSAGE("spike " << alpha << " deg at " << phi << " deg: curves without a path " << said << " (tool edges " << ge
                       << ")");
    }
  CHECK(ge_failed == 0);
  MESSAGE("rim arcs without a path: " << il_failed << " of 12");
}

TEST_CASE("general: a pocket with vertical fillets is valid, its floor loop, bends included, near the mesh") {
  // plate 20^3 of [0,1]^3 (h = 0.05); a pocket 7.8 h x 9 h, 2.6 h deep, rotated 68 degrees,
  // its vertical edges rounded to 2.6 h. The floor loop bends by 90 degrees within 4 h at each
  // corner. The cut must be valid with SJ min > 0.2. Exactness at the bends is not reached yet:
  // a path that may not turn inside a quad spans a bend with few nodes, and the smoother's
  // chord check (no move leaves the edges of a curve node more than 0.08 h off the curve and
  // worse than before) cannot add nodes. Measured: 0.090 h at f48db6f, 0.103 h with the chord
  // check (which gains 7 of 156 family cases); reported by a WARN until it is below 0.1 h.
  const double h = 0.05;
  MeshData grid = make_grid(20, 20, 20);
  const auto outline = hexcut_test::rounded_rectangle_outline(7.8 * h, 9.0 * h, 2.6 * h);
  auto prism = hexcut_test::make_outline_prism(outline, 1.0);
  const Vec3 at(0.53, 0.46, 1.0 - 2.6 * h);
  ToolMesh tool = hexcut_test::to_mesh(transformed(prism, rot_z(68), at));
  HexMesh m = to_mesh(grid);
  CutOptions o;
  o.throw_if_invalid = false;
  HexCutter<> cutter(DefaultWeights{}, o);
  const CutReport& r = cutter.cut(m, tool);
  REQUIRE(r.valid);
  const Verdict v = judge(m, tool);
  CHECK(v.inverted == 0);
  CHECK(v.inside == 0);
  CHECK(v.min_sj > 0.2);
  // the floor loop, sampled every 0.05 h, against the boundary edges
  std::vector<std::pair<Vec3, Vec3>> segs;
  for (EdgeHandle e : m.edges())
    if (m.is_boundary(e)) segs.emplace_back(m.point(m.edge_vertices(e)[0]), m.point(m.edge_vertices(e)[1]));
  double worst = 0;
  std::size_t worst_at = 0;
  const Eigen::Matrix3d R = rot_z(68);
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const Vec3 a = R * outline[i] + at, b = R * outline[(i + 1) % outline.size()] + at;
    const int n = std::max(1, int(std::ceil((b - a).norm() / (0.05 * h))));
    for (int k = 0; k < n; ++k) {
      const Vec3 p = a + (b - a) * (double(k) / n);
      double d = 1e300;
      for (const auto& [s0, s1] : segs) {
        const Vec3 ab = s1 - s0;
        const double t = std::clamp((p - s0).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
        d = std::min(d, (p - (s0 + t * ab)).norm());
      }
      if (d > worst) { worst = d; worst_at = i; }
    }
  }
  CHECK(worst < 0.2 * h);  // the evaluator's d_edges failures on bends were 0.11-0.15 h
  WARN(worst < 0.1 * h);
  MESSAGE("filleted pocket: floor loop within " << worst / h << " h of the boundary edges (worst on outline segment "
                                                << worst_at << " of " << outline.size() << "), SJ min " << v.min_sj
                                                << ", relaxed " << r.relaxed.size());
}

TEST_CASE("general: a ring groove of minor radius 2 h is refined locally, and its surface then follows the torus") {
  // cube 16^3 (h = 1/16); a torus R = 0.3, r = 2 h round the vertical axis through the top
  // face's centre: its lower half is a ring groove. Quads of edge h on curvature 1/(2 h) stray
  // k h^2 / 4 = h / 8 from it along a diagonal; RefineOptions::chord_tol (0.1 h) asks for
  // refinement there, which must bring every cut face's centre and diagonal midpoints within
  // 0.05 h and stay valid. Without it the same cut is 0.1 h off.
  const double h = 1.0 / 16, R = 0.3, r = 2 * h;
  const Vec3 c(0.5, 0.5, 1.0);
  ToolMesh tool = hexcut_test::to_mesh(hexcut_test::make_torus(R, r, 160, 48, c));
  auto off_torus = [&](const Vec3& p) {
    const Vec3 q = p - c;
    return std::abs(std::hypot(std::hypot(q.x(), q.y()) - R, q.z()) - r);
  };
  auto worst_chord = [&](const HexMesh& m) {
    double worst = 0;
    for (FaceHandle f : m.boundary_faces()) {
      std::array<Vec3, 4> x;
      for (int i = 0; i < 4; ++i) x[i] = m.point(m.face_vertices(f)[i]);
      bool on_cube = false;  // a face on the cube's own planes is not the cut's
      for (int d = 0; d < 3 && !on_cube; ++d)
        for (double side : {0.0, 1.0})
          on_cube = on_cube || (std::abs(x[0][d] - side) < 1e-9 && std::abs(x[1][d] - side) < 1e-9 &&
                                std::abs(x[2][d] - side) < 1e-9 && std::abs(x[3][d] - side) < 1e-9);
      if (on_cube) continue;
      for (const Vec3& p : {Vec3(0.25 * (x[0] + x[1] + x[2] + x[3])), Vec3(0.5 * (x[0] + x[2])), Vec3(0.5 * (x[1] + x[3]))})
        worst = std::max(worst, off_torus(p));
    }
    return worst / h;
  };
  double off[2];
  for (int refine = 1; refine >= 0; --refine) {
    HexMesh m = to_mesh(make_grid(16, 16, 16));
    CutOptions o;
    o.throw_if_invalid = false;
    o.refinement.enabled = refine;
    HexCutter<> cutter(DefaultWeights{}, o);
    const CutReport& rep = cutter.cut(m, tool);
    REQUIRE(rep.valid);
    const Verdict v = judge(m, tool);
    CHECK(v.inverted == 0);
    CHECK(v.inside == 0);
    CHECK(v.open_edges == 0);
    CHECK(v.min_sj > 0.2);
    CHECK((rep.refined_hexes > 0) == bool(refine));
    off[refine] = worst_chord(m);
    MESSAGE("ring groove, refinement " << std::string(refine ? "on" : "off") << ": " << rep.refined_hexes << " hexes refined, "
                                       << rep.n_hex_out << " out, cut faces within " << off[refine] << " h, SJ min " << v.min_sj);
  }
  CHECK(off[1] < 0.05);  // measured 0.021 h
  CHECK(off[0] > 0.08);  // measured 0.100 h: the bound above fails without refinement
}

TEST_CASE("general: a cut that lets features go is made again on a refined mesh, and the better one kept") {
  // The narrow spike of the two overlapping blind holes above (27 degrees, three rotations),
  // with the validity fallback on: the unrefined cut has rim arcs without a path or loosened
  // curve nodes. RefineOptions::retry cuts again from the input refined round the whole tool;
  // the kept result is never worse than the first by detail::better_cut (valid, then fewer
  // features given up, then the least scaled Jacobian), and says `refine` when it is the second.
  const double h = 1.0 / 24;
  MeshData grid = make_grid(24, 24, 8, Vec3(0, 0, 0), Vec3(1, 1, 1.0 / 3));
  std::size_t kept_refined = 0, tried = 0;
  for (double phi : {10.0, 37.0, 64.0}) {
    const double ra = 3.3 * h, rb = 2.9 * h, alpha = 27.0;
    const double d = std::sqrt(ra * ra + rb * rb + 2 * ra * rb * std::cos(alpha * M_PI / 180));
    Vec3 mid;
    auto outline = hexcut_test::two_disc_outline(Vec3(-0.45 * d, 0, 0), ra, Vec3(0.55 * d, 0, 0), rb, 48, &mid);
    auto s = hexcut_test::make_outline_prism(outline, 1.0, &mid);
    ToolMesh tool = hexcut_test::to_mesh(transformed(s, rot_z(phi), Vec3(0.5, 0.5, 1.0 / 3 - 4.8 * h)));
    CutReport rep[2];
    for (int retry = 0; retry < 2; ++retry) {
      CutOptions o;
      o.throw_if_invalid = false;
      o.refinement.retry = retry;
      HexMesh m = to_mesh(grid);
      HexCutter<> cutter(DefaultWeights{}, o);
      rep[retry] = cutter.cut(m, tool);
      if (rep[retry].valid) {
        const Verdict v = judge(m, tool);
        CHECK(v.inverted == 0);
        CHECK(v.inside == 0);
        CHECK(v.open_edges == 0);
      }
    }
    const bool second = !rep[1].relaxed.empty() && rep[1].relaxed.front().step == "refine";
    if (detail::gave_up_features(rep[0])) {
      ++tried;
      CHECK(!detail::better_cut(rep[0], rep[1]));
      if (second) {
        ++kept_refined;
        CHECK(rep[1].refined_hexes > 0);
      }
    } else {
      CHECK(!second);
    }
    MESSAGE("spike at " << phi << " deg: first cut " << std::string(rep[0].valid ? "valid" : "invalid") << ", "
                        << rep[0].relaxed.size() << " relaxed; kept " << std::string(second ? "the refined one" : "the first") << ", "
                        << rep[1].relaxed.size() << " relaxed, " << rep[1].refined_hexes << " hexes refined");
  }
  CHECK(tried > 0);
  MESSAGE("refined cut kept in " << kept_refined << " of " << tried);
}

TEST_CASE("general: a void between the nodes of one hex is refused, not ignored") {
  HexMesh m = to_mesh(make_grid(3, 3, 3));
  ToolMesh t = hexcut_test::to_mesh(hexcut_test::make_cube(Vec3(0.45, 0.45, 0.45), Vec3(0.55, 0.55, 0.55)));
  {
    HexCutter<> c;
    CHECK_THROWS_AS(c.cut(m, t), InvalidCutError);
  }
  CutOptions o;
  o.throw_if_invalid = false;
  HexCutter<> c(DefaultWeights{}, o);
  const CutReport& r = c.cut(m, t);
  CHECK(!r.valid);
  CHECK(r.check.inside_tool == 1);
  REQUIRE(r.invalid_cells.size() == 1);
  CHECK(r.invalid_cells[0] == 13);
  CHECK(r.invalid_reason.find("inside the tool") != std::string::npos);
  CHECK(r.invalid_reason.find("between its nodes") != std::string::npos);
  // off the centre of its hex, next to a tool part that does cut: the centroid test alone
  // would pass this cut, with the small box's material still in the mesh
  auto two = hexcut_test::make_cube(Vec3(0.7, 0.7, 0.7), Vec3(1.5, 1.5, 1.5));
  two.append(hexcut_test::make_cube(Vec3(0.05, 0.05, 0.05), Vec3(0.12, 0.12, 0.12)));
  HexMesh m2 = to_mesh(make_grid(3, 3, 3));
  HexCutter<> c2(DefaultWeights{}, o);
  const CutReport& r2 = c2.cut(m2, hexcut_test::to_mesh(two));
  CHECK(!r2.valid);
  CHECK(r2.invalid_reason.find("near (0.05 0.05 0.05) lies inside the mesh between its nodes") != std::string::npos);
}

TEST_CASE("general: cut() checks the tool") {
  HexMesh m = to_mesh(make_grid(4, 4, 4));
  auto open = hexcut_test::make_cube(Vec3(0.6, 0.6, 0.6), Vec3(1.5, 1.5, 1.5));
  open.f.pop_back();  // one triangle missing: an open surface
  HexCutter<> c;
  CHECK_THROWS_AS(c.cut(m, hexcut_test::to_mesh(open)), ToolError);
  auto inward = hexcut_test::make_cube(Vec3(0.6, 0.6, 0.6), Vec3(1.5, 1.5, 1.5));
  for (auto& f : inward.f) std::swap(f[1], f[2]);
  CHECK_THROWS_AS(c.cut(m, hexcut_test::to_mesh(inward)), ToolError);
}

TEST_CASE("general: inverted input hexes are reported") {
  // mirror hex 0 by swapping its bottom and top quads
  MeshData d = make_grid(3, 3, 3);
  std::array<int, 8> h = d.hexes[0];
  d.hexes[0] = {h[4], h[5], h[6], h[7], h[0], h[1], h[2], h[3]};
  HexMesh bad = to_mesh(d);
  ToolMesh far_tool = hexcut_test::to_mesh(hexcut_test::make_cube(Vec3(5, 5, 5), Vec3(6, 6, 6)));
  HexCutter<> c;
  const CutReport& r = c.cut(bad, far_tool);
  CHECK(r.unchanged);
  CHECK(r.quality_in.inverted == 1);
  CHECK(r.notice.find("1 input hexes are inverted") != std::string::npos);
}

TEST_CASE("smoothing: untangle() repairs a tangle that trades between hexes") {
  // a 4x4x4 grid of the unit cube, boundary nodes fixed, the 27 inner nodes free; two
  // neighbouring inner nodes swapped, so every hex around them is inverted or twisted
  HexMesh m = to_mesh(make_grid(4, 4, 4));
  auto bm = build_boundary_model(m);
  ToolMesh far_tool = hexcut_test::to_mesh(hexcut_test::make_cube(Vec3(5, 5, 5), Vec3(6, 6, 6)));
  CgalKernel tk(far_tool), bk(bm.surface);
  Nages none;
  std::vector<NodeConstraint> c(m.n_vertices());
  for (VertexHandle v : m.vertices())
    if (m.is_boundary(v)) c[v.idx()] = NodeConstraint{NodeConstraint::Fixed, -1, 0};
  std::vector<unsigned char> active(m.n_vertices(), 1);
  auto node_at = [&](const Vec3& p) {
    for (VertexHandle v : m.vertices()) if ((m.point(v) - p).norm() < 1e-9) return v;
    return VertexHandle();
  };
  VertexHandle a = node_at(Vec3(0.25, 0.5, 0.5)), b = node_at(Vec3(0.5, 0.5, 0.5));
  REQUIRE(a.is_valid());
  REQUIRE(b.is_valid());
  m.set_point(a, Vec3(0.5, 0.5, 0.5));
  m.set_point(b, Vec3(0.25, 0.5, 0.5));
  auto worst_corner = [&] {
    double w = 1;
    std::array<double, 9> q;
    for (CellHandle h : m.cells()) {
      ScaledJacobian::corner_values(m.cell_points(h), q);
      for (double x : q) w = std::min(w, x > 1e29 ? -1.0 : x);
    }
    return w;
  };
  REQUIRE(worst_corner() < 0);
  ConstrainedSmootherT<HexMesh, CgalKernel, CgalKernel> sm(m, bm, none, tk, bk, c, active);
  SmoothingOptions so;
  const std::size_t moves = sm.untangle(so, 0.2, 100);
  CHECK(moves > 0);
  // every corner of every hex at least the target: the penalty is zero
  CHECK(worst_corner() >= 0.2);
  for (VertexHandle v : m.vertices())
    if (m.is_boundary(v)) CHECK(c[v.idx()].kind == NodeConstraint::Fixed);
}
