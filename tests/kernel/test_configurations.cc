// More general configurations of issue 10, each on a small synthetic case of its own: a
// countersink (a cone meeting a cylinder in a closed tool edge that carries no NAGES point), a
// narrow wedge of material, and input meshes that are not grids (an O-grid shaft, jittered,
// graded and mapped blocks). Every cut is judged independently of its report (cut_checks.hh),
// and the curves it had to match are sampled against the mesh's boundary edges.
#include <doctest/doctest.h>

#include <hexcut/Core/Generators.hh>
#include <hexcut/hexcut.hh>

#include "../tool_fixtures.hh"
#include "cut_checks.hh"

#include <cmath>
#include <map>
#include <random>

using namespace hexcut;
using hexcut_test::judge;
using hexcut_test::off_boundary_edges;
using hexcut_test::Verdict;

namespace {

/// Points every 0.05 h on the circle of radius _r round the z axis through _c.
std::vector<Vec3> circle_z(const Vec3& _c, double _r, double _h) {
  std::vector<Vec3> p;
  const int n = int(std::ceil(2 * M_PI * _r / (0.05 * _h)));
  for (int i = 0; i < n; ++i) p.push_back(_c + _r * Vec3(std::cos(2 * M_PI * i / n), std::sin(2 * M_PI * i / n), 0));
  return p;
}

/// Points every 0.05 h on the segment a-b.
std::vector<Vec3> segment(const Vec3& _a, const Vec3& _b, double _h) {
  std::vector<Vec3> p;
  const int n = std::max(1, int(std::ceil((_b - _a).norm() / (0.05 * _h))));
  for (int i = 0; i <= n; ++i) p.push_back(_a + (_b - _a) * (double(i) / n));
  return p;
}

struct Cut {
  HexMesh mesh;
  CutReport report;
  Verdict verdict;
};
Cut cut(const MeshData& _d, const ToolMesh& _tool, CutOptions _o = {}) {
  Cut r;
  r.mesh = to_mesh(_d);
  _o.throw_if_invalid = false;
  HexCutter<> cutter(DefaultWeights{}, _o);
  r.report = cutter.cut(r.mesh, _tool);
  r.verdict = judge(r.mesh, _tool);
  return r;
}

void check_valid(const Cut& _c, double _min_sj) {
  CHECK(_c.report.valid);
  CHECK(_c.verdict.inverted == 0);
  CHECK(_c.verdict.inside == 0);
  CHECK(_c.verdict.open_edges == 0);
  CHECK(_c.verdict.min_sj > _min_sj);
}

/// An O-grid (butterfly) disc of radius _R round the z axis, extruded over [0, _H]: an inner
/// square of _n x _n cells (half-width 0.45 _R) and four blocks of _n x _m cells out to the
/// circle; the nodes where the blocks meet the square's corners have valence 3 in the plane.
MeshData ogrid_shaft(int _n, int _m, int _nz, double _R, double _H) {
  MeshData d;
  std::map<std::pair<long long, long long>, int> id_of;
  std::vector<Vec3> plane;
  auto node = [&](double x, double y) {
    const auto key = std::make_pair(std::llround(x * 1e9), std::llround(y * 1e9));
    auto it = id_of.find(key);
    if (it != id_of.end()) return it->second;
    plane.emplace_back(x, y, 0);
    return id_of[key] = int(plane.size()) - 1;
  };
  std::vector<std::array<int, 4>> quads;
  auto quad = [&](int a, int b, int c, int e) {
    const Vec3 &pa = plane[a], &pb = plane[b], &pc = plane[c], &pe = plane[e];
    const double area = (pb - pa).cross(pc - pa).z() + (pc - pa).cross(pe - pa).z();
    if (area > 0) quads.push_back({a, b, c, e});
    else quads.push_back({a, e, c, b});
  };
  const double a = 0.45 * _R;
  auto square = [&](double s, double t) { return Vec3(-a + 2 * a * s, -a + 2 * a * t, 0); };
  for (int i = 0; i < _n; ++i)
    for (int j = 0; j < _n; ++j) {
      auto p = [&](int u, int v) { Vec3 q = square(double(u) / _n, double(v) / _n); return node(q.x(), q.y()); };
      quad(p(i, j), p(i + 1, j), p(i + 1, j + 1), p(i, j + 1));
    }
  // four blocks: side k of the square (corners c0 -> c1, counter-clockwise) to the arc between
  // the same corners' directions on the circle
  const Vec3 corner[4] = {Vec3(-a, -a, 0), Vec3(a, -a, 0), Vec3(a, a, 0), Vec3(-a, a, 0)};
  for (int k = 0; k < 4; ++k) {
    const Vec3 c0 = corner[k], c1 = corner[(k + 1) % 4];
    const double a0 = std::atan2(c0.y(), c0.x());
    auto at = [&](int t, int r) {
      const double s = double(t) / _n;
      const Vec3 in = c0 + (c1 - c0) * s;
      const double ang = a0 + 0.5 * M_PI * s;
      const Vec3 out(_R * std::cos(ang), _R * std::sin(ang), 0);
      const Vec3 q = in + (out - in) * (double(r) / _m);
      return node(q.x(), q.y());
    };
    for (int t = 0; t < _n; ++t)
      for (int r = 0; r < _m; ++r) quad(at(t, r), at(t + 1, r), at(t + 1, r + 1), at(t, r + 1));
  }
  const int np = int(plane.size());
  for (int l = 0; l <= _nz; ++l)
    for (const Vec3& p : plane) d.points.emplace_back(p.x(), p.y(), _H * l / _nz);
  for (int l = 0; l < _nz; ++l)
    for (const auto& q : quads)
      d.hexes.push_back({q[0] + l * np, q[1] + l * np, q[2] + l * np, q[3] + l * np, q[0] + (l + 1) * np,
                         q[1] + (l + 1) * np, q[2] + (l + 1) * np, q[3] + (l + 1) * np});
  return d;
}

}  // namespace

TEST_CASE("configurations: a countersink, whose cone meets the cylinder in a closed edge with no NAGES point") {
  // plate 16 x 16 x 6 of [0,1]^2 x [0,0.4] (h = 1/16 across); a hole of radius 0.15 (2.4 h)
  // up to z = 0.2, then a 45 degree cone out to radius 0.35 at the top face. The cone-cylinder
  // edge is a tool edge inside the mesh, a circle with no point on it; the cut must match it and
  // both rim circles within 0.1 h, and stay valid.
  const double h = 1.0 / 16;
  const Vec3 c(0.503, 0.497, 0);
  const auto tool = hexcut_test::to_mesh(hexcut_test::make_revolved(
      {{0, -0.1}, {0.15, -0.1}, {0.15, 0.2}, {0.4, 0.45}, {0, 0.45}}, 96, c));
  Cut r = cut(make_grid(16, 16, 6, Vec3(0, 0, 0), Vec3(1, 1, 0.4)), tool);
  check_valid(r, 0.2);
  const double junction = off_boundary_edges(r.mesh, circle_z(c + Vec3(0, 0, 0.2), 0.15, h));
  const double top = off_boundary_edges(r.mesh, circle_z(c + Vec3(0, 0, 0.4), 0.35, h));
  const double bottom = off_boundary_edges(r.mesh, circle_z(c, 0.15, h));
  MESSAGE("countersink: " << r.report.n_hex_out << " hexes, SJ min " << r.verdict.min_sj << ", relaxed " << r.report.relaxed.size()
                          << "; curves off by " << junction / h << " h (cone-cylinder), " << top / h << " h (top rim), "
                          << bottom / h << " h (bottom rim)");
  CHECK(r.verdict.min_sj > 0.40);  // measured 0.447
  CHECK(junction < 0.1 * h);
  CHECK(top < 0.1 * h);
  CHECK(bottom < 0.1 * h);
}

TEST_CASE("configurations: a narrow wedge of material, 25 degrees at its edge") {
  // block 12^3 of the unit cube; a box tool tilted 25 degrees about y takes everything below
  // the plane through the line x = 0.4 of the top face, so what is left is a wedge of 25 degrees
  // whose edge lies on the top face (its hexes can be no better than sin 25 = 0.42 there).
  const double h = 1.0 / 12, deg = 25;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(deg * M_PI / 180.0, Vec3::UnitY()).toRotationMatrix();
  // the box [-3, 3] x [-0.5, 1.5] x [-3, 0] rotated about the line (0.4, *, 1): its top face is
  // that plane, falling towards +x
  auto box = hexcut_test::make_cube(Vec3(-3, -0.5, -3), Vec3(3, 1.5, 0));
  for (auto& p : box.v) p = R * (p - Vec3(0, 0.5, 0)) + Vec3(0.4, 0.5, 1.0);
  Cut r = cut(make_grid(12, 12, 12), hexcut_test::to_mesh(box));
  check_valid(r, 0.2);
  // the wedge's edge on the top face, and the lines where the plane leaves the side faces
  const double fall = std::tan(deg * M_PI / 180.0) * 0.6;
  const double edge = off_boundary_edges(r.mesh, segment(Vec3(0.4, 0, 1), Vec3(0.4, 1, 1), h));
  const double front = off_boundary_edges(r.mesh, segment(Vec3(0.4, 0, 1), Vec3(1, 0, 1 - fall), h));
  const double end = off_boundary_edges(r.mesh, segment(Vec3(1, 0, 1 - fall), Vec3(1, 1, 1 - fall), h));
  MESSAGE("wedge: " << r.report.n_hex_out << " hexes, SJ min " << r.verdict.min_sj << ", relaxed " << r.report.relaxed.size()
                    << "; curves off by " << edge / h << " h (edge), " << front / h << " h (side), " << end / h << " h (end)");
  // measured 0.4226 = sin 25: the hexes at the edge are as good as the wedge lets them be
  CHECK(r.verdict.min_sj > std::sin(deg * M_PI / 180.0) - 0.02);
  CHECK(edge < 0.1 * h);
  CHECK(front < 0.1 * h);
  CHECK(end < 0.1 * h);
}

TEST_CASE("configurations: an O-grid shaft with a cross hole") {
  // shaft of radius 0.5, 1 long, meshed as an O-grid (inner square 6 x 6, four blocks 6 x 4;
  // valence 3 and 5 in the plane, no grid direction); a cross hole of radius 0.15 along x
  // through it at z = 0.5. The hole's two intersection loops on the shaft are saddle curves
  // that meet no grid line at a fixed angle.
  const MeshData d = ogrid_shaft(6, 4, 10, 0.5, 1.0);
  const double h = 0.1;
  auto hole = hexcut_test::make_prism(96, 0.15, 1.6);
  for (auto& p : hole.v) p = Vec3(p.z() - 0.8, p.x() + 0.013, p.y() + 0.507);  // axis along x
  Cut r = cut(d, hexcut_test::to_mesh(hole));
  check_valid(r, 0.2);
  // the loops: x = -sqrt(R^2 - y^2) and +sqrt(R^2 - y^2) on the hole's circle
  std::vector<Vec3> loops;
  const int n = 400;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n, y = 0.013 + 0.15 * std::cos(t), z = 0.507 + 0.15 * std::sin(t);
    const double x = std::sqrt(0.25 - y * y);
    loops.emplace_back(x, y, z);
    loops.emplace_back(-x, y, z);
  }
  const double off = off_boundary_edges(r.mesh, loops);
  MESSAGE("O-grid shaft: " << d.hexes.size() << " -> " << r.report.n_hex_out << " hexes, SJ min " << r.verdict.min_sj
                           << ", relaxed " << r.report.relaxed.size() << "; loops off by " << off / h << " h");
  CHECK(r.verdict.min_sj > 0.55);  // measured 0.606
  CHECK(off < 0.1 * h);
}

TEST_CASE("configurations: jittered, graded and mapped blocks take a tilted through hole") {
  // The same 16 x 16 x 6 plate of [0,1]^2 x [0,0.4] three ways: nodes jittered by up to 0.2 h
  // (fixed seed, boundary nodes kept on their faces), graded (cells grow by 1.12 across x) and
  // mapped (x and y bent by sine waves of 0.03). A hole of radius 0.2, tilted 10 degrees, goes
  // through each; both rim loops must be matched within 0.1 h and the cut valid.
  auto hole = hexcut_test::make_prism(96, 0.2, 1.0);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(10 * M_PI / 180.0, Vec3(1, 1, 0).normalized()).toRotationMatrix();
  for (auto& p : hole.v) p = R * (p - Vec3(0, 0, 0.5)) + Vec3(0.51, 0.49, 0.2);
  const ToolMesh tool = hexcut_test::to_mesh(hole);
  // a rim loop: where the tilted cylinder meets the plane z = _z, sampled by bisection along
  // each ray from the axis' crossing point
  auto rim = [&](double _z) {
    const Vec3 axis = R * Vec3::UnitZ(), base = Vec3(0.51, 0.49, 0.2);
    const Vec3 o = base + axis * ((_z - base.z()) / axis.z());
    std::vector<Vec3> p;
    for (int i = 0; i < 400; ++i) {
      const Vec3 dir(std::cos(2 * M_PI * i / 400), std::sin(2 * M_PI * i / 400), 0);
      double lo = 0, hi = 0.5;
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        const Vec3 q = o + mid * dir - base;
        (((q - axis * q.dot(axis)).norm() < 0.2) ? lo : hi) = mid;
      }
      p.push_back(o + lo * dir);
    }
    return p;
  };
  const std::vector<Vec3> rims = [&] {
    auto a = rim(0.0), b = rim(0.4);
    a.insert(a.end(), b.begin(), b.end());
    return a;
  }();
  for (int variant = 0; variant < 3; ++variant) {
    MeshData d = make_grid(16, 16, 6, Vec3(0, 0, 0), Vec3(1, 1, 0.4));
    const std::string name[] = {"jittered", "graded", "mapped"};
    CAPTURE(name[variant]);
    std::mt19937 rng(20261218);
    std::uniform_real_distribution<double> u(-0.2 / 16, 0.2 / 16);
    for (Vec3& p : d.points) {
      if (variant == 0) {
        for (int k = 0; k < 3; ++k) {
          const double hi = k == 2 ? 0.4 : 1.0;
          const double jit = u(rng);
          if (p[k] > 1e-12 && p[k] < hi - 1e-12) p[k] += jit;
        }
      } else if (variant == 1) {
        const double g = 1.12, n = 16;
        p.x() = (std::pow(g, p.x() * n) - 1) / (std::pow(g, n) - 1);
      } else {
        const double x = p.x(), y = p.y();
        p.x() = x + 0.03 * std::sin(M_PI * y) * std::sin(M_PI * x);
        p.y() = y + 0.03 * std::sin(2 * M_PI * x) * std::sin(M_PI * y);
      }
    }
    Cut r = cut(d, tool);
    check_valid(r, 0.2);
    // h as the cut measures it (the mean boundary edge), as the evaluator does for its cases
    const double hm = r.report.h;
    const double off = off_boundary_edges(r.mesh, rims);
    MESSAGE(name[variant] << " plate: h " << hm << ", " << r.report.n_hex_out << " hexes, SJ min " << r.verdict.min_sj
                          << ", relaxed " << r.report.relaxed.size() << "; rims off by " << off / hm << " h");
    const double floor[] = {0.25, 0.55, 0.55};  // measured 0.302, 0.603, 0.609
    CHECK(r.verdict.min_sj > floor[variant]);
    CHECK(off < 0.1 * hm);
  }
}

TEST_CASE("configurations: a teardrop hole, whose apex edge has the same tool patch on both sides") {
  // plate 16 x 16 x 6 of [0,1]^2 x [0,0.4] (h = 1/16); a through hole shaped as a teardrop:
  // a circle of radius 0.15 (2.4 h) and two lines tangent to it from an apex 0.33 away. The
  // side wall is one smooth patch that meets itself at the apex edge, so where that edge
  // leaves the plate the patch does not change along the rim loop; the loop must still be
  // split there (each rim becomes a curve from the apex point back to itself), or its path
  // would have to run through the apex node, which the point matching took.
  const double h = 1.0 / 16;
  const Vec3 c(0.42, 0.497, -0.1);
  const auto outline = hexcut_test::teardrop_outline(c, 0.15, 0.33);
  auto prism = hexcut_test::make_outline_prism(outline, 0.6);
  for (auto& p : prism.v) p.z() -= 0.1;
  const auto tool = hexcut_test::to_mesh(prism);
  Cut r = cut(make_grid(16, 16, 6, Vec3(0, 0, 0), Vec3(1, 1, 0.4)), tool);
  check_valid(r, 0.2);
  CHECK(hexcut_test::stage_count(r.report, "match_edges", "failed") == 0);
  CHECK(hexcut_test::stage_count(r.report, "match_edges", "matched") == 3);  // two rims, the apex edge
  std::vector<Vec3> rims;
  for (double z : {0.0, 0.4}) {
    std::vector<Vec3> loop = outline;
    loop.push_back(outline.front());
    for (std::size_t i = 0; i + 1 < loop.size(); ++i) {
      auto s = segment(Vec3(loop[i].x(), loop[i].y(), z), Vec3(loop[i + 1].x(), loop[i + 1].y(), z), h);
      rims.insert(rims.end(), s.begin(), s.end());
    }
  }
  const Vec3 apex(c.x() + 0.33, c.y(), 0);
  const double rim_off = off_boundary_edges(r.mesh, rims);
  const double apex_off = off_boundary_edges(r.mesh, segment(apex, apex + Vec3(0, 0, 0.4), h));
  MESSAGE("teardrop: " << r.report.n_hex_out << " hexes, SJ min " << r.verdict.min_sj << ", relaxed " << r.report.relaxed.size()
                       << "; rims off by " << rim_off / h << " h, apex edge by " << apex_off / h << " h");
  CHECK(rim_off < 0.1 * h);
  CHECK(apex_off < 0.1 * h);
}
