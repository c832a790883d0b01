// Scaled Jacobian (Verdict / VTK 9.1 hex_scaled_jacobian) and the quality statistics.
#include <hexcut/Quality/QualityStats.hh>
#include <hexcut/Quality/ScaledJacobian.hh>

#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#ifndef HEXCUT_TEST_DATA
#define HEXCUT_TEST_DATA "tests/data"
#endif

using hexcut::ScaledJacobian;
using hexcut::Vec3;
using Hex = std::array<Vec3, 8>;

namespace {

Hex unit_cube() {
  return {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0),
          Vec3(0, 0, 1), Vec3(1, 0, 1), Vec3(1, 1, 1), Vec3(0, 1, 1)};
}

double sj(const Hex& h) { return ScaledJacobian::evaluate(h); }

} // namespace

TEST_CASE("scaled jacobian: boxes are perfect") {
  CHECK(sj(unit_cube()) == doctest::Approx(1.0).epsilon(1e-15));

  Hex box = unit_cube();
  for (auto& p : box) p = Vec3(3.0 * p.x(), 0.25 * p.y(), 7.0 * p.z()) + Vec3(-5, 12, 0.5);
  CHECK(sj(box) == doctest::Approx(1.0).epsilon(1e-15));

  // rotation does not matter either
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  for (auto& p : box) p = r * p;
  CHECK(sj(box) == doctest::Approx(1.0).epsilon(1e-14));
}

TEST_CASE("scaled jacobian: sheared hex gives the cosine of the shear angle") {
  // Top face slid by tan(theta) along x: every corner frame is {e_x, e_y, (tan t, 0, 1)},
  // det = 1, lengths 1 * 1 * sqrt(1 + tan^2) = 1/cos(t); the centre frame is the same.
  for (double deg : {10.0, 30.0, 60.0, 85.0}) {
    const double t = deg * std::acos(-1.0) / 180.0;
    Hex h = unit_cube();
    for (int i = 4; i < 8; ++i) h[i].x() += std::tan(t);
    CHECK(sj(h) == doctest::Approx(std::cos(t)).epsilon(1e-13));
  }
}

TEST_CASE("scaled jacobian: tapered hex") {
  // Top square [a, 1-a]^2 at height z. Bottom corner 0: {e_x, e_y, (a, a, z)} -> z / sqrt(2a^2+z^2);
  // top corner 4: {b e_y, b e_x, (-a,-a,-z)} (b = 1-2a) -> b^2 z / (b^2 sqrt(2a^2+z^2)): the same.
  // All corners are mirror images; the centre frame is orthogonal (1). a = 1/4, z = 1: 1/sqrt(9/8).
  const double a = 0.25, z = 1.0;
  Hex h = unit_cube();
  for (int i = 4; i < 8; ++i) h[i] = Vec3(h[i].x() == 0 ? a : 1 - a, h[i].y() == 0 ? a : 1 - a, z);
  CHECK(sj(h) == doctest::Approx(z / std::sqrt(2 * a * a + z * z)).epsilon(1e-14));
  CHECK(sj(h) == doctest::Approx(0.94280904158206336).epsilon(1e-14));
  std::array<double, 9> v;
  ScaledJacobian::corner_values(h, v);
  CHECK(v[8] == doctest::Approx(1.0));
}

TEST_CASE("scaled jacobian: flattened hex is near zero") {
  // A pancake: bottom [0,1]^2, top [-1,2]^2 at height eps. Corner 0: {e_x, e_y, (-1,-1,eps)},
  // det eps, lengths sqrt(2+eps^2); corner 4: {3e_y, 3e_x, (1,1,-eps)}: 9 eps / (9 sqrt(2+eps^2)).
  const double eps = 1e-3;
  Hex h = unit_cube();
  for (int i = 4; i < 8; ++i) h[i] = Vec3(h[i].x() == 0 ? -1 : 2, h[i].y() == 0 ? -1 : 2, eps);
  const double expect = eps / std::sqrt(2 + eps * eps);
  CHECK(sj(h) == doctest::Approx(expect).epsilon(1e-12));
  CHECK(sj(h) < 1e-3);
  CHECK(sj(h) > 0);
  // a thin but square box is NOT flattened in this metric: scaled Jacobian ignores aspect
  Hex thin = unit_cube();
  for (int i = 4; i < 8; ++i) thin[i].z() = 1e-9;
  CHECK(sj(thin) == doctest::Approx(1.0));
}

TEST_CASE("scaled jacobian: inverted hexes are negative") {
  // Nodes 1 and 2 swapped: at node 2 = (1,0,0) the frame is {(-1,1,0), (0,1,0), (0,1,1)},
  // det = -1, lengths sqrt2 * 1 * sqrt2 = 2 -> -1/2 (the worst of the nine).
  Hex h = unit_cube();
  std::swap(h[1], h[2]);
  CHECK(sj(h) == doctest::Approx(-0.5).epsilon(1e-15));
  std::array<double, 9> v;
  ScaledJacobian::corner_values(h, v);
  CHECK(v[2] == doctest::Approx(-0.5));
  CHECK(v[8] == doctest::Approx(1.0)); // the centre frame does not notice
  CHECK(ScaledJacobian::min_corner_determinant(h) == doctest::Approx(-1.0));

  // Mirrored (top below bottom): every frame is left-handed.
  Hex m = unit_cube();
  for (int i = 4; i < 8; ++i) m[i].z() = -1;
  CHECK(sj(m) == doctest::Approx(-1.0).epsilon(1e-15));

  // Corner 6 pushed through to (0.2,0.2,0.2): its frame {n5-n6, n7-n6, n2-n6} =
  // {(.8,-.2,.8), (-.2,.8,.8), (.8,.8,-.2)} has det -1.4 and squared lengths 1.32 each,
  // so -1.4 / 1.32^1.5; VTK (double points) reports the same.
  // (vtkPoints defaults to float: feed VTK doubles, or 0.2f gives -0.92313908747...)
  Hex p = unit_cube();
  p[6] = Vec3(0.2, 0.2, 0.2);
  CHECK(sj(p) == doctest::Approx(-1.4 / std::pow(1.32, 1.5)).epsilon(1e-13));
  CHECK(sj(p) == doctest::Approx(-0.9231390846135491).epsilon(1e-13));
}

TEST_CASE("scaled jacobian: Verdict's degenerate cases") {
  // Verdict (as in VTK 9.1) returns VERDICT_DBL_MAX = 1e30 as soon as any of the 27 frame
  // vectors has squared length <= 1e-30 -- an absolute threshold, no rescaling. VTK agrees:
  // see the "collapsed"/"short_edge"/"tiny_box"/"flat" rows of quality_reference.txt.
  CHECK(ScaledJacobian::degenerate_value == 1e30);
  Hex h = unit_cube();
  h[1] = h[0]; // zero-length edge 0-1
  CHECK(sj(h) == 1e30);
  std::array<double, 9> v;
  ScaledJacobian::corner_values(h, v);
  CHECK(v[0] == 1e30); // corner 0 uses edge 0-1
  CHECK(v[1] == 1e30); // so does corner 1
  CHECK(v[6] == doctest::Approx(1.0)); // far corner is still a right angle

  Hex flat = unit_cube();
  for (int i = 4; i < 8; ++i) flat[i].z() = 0; // all vertical edges collapse
  CHECK(sj(flat) == 1e30);

  Hex all_zero;
  for (auto& p : all_zero) p = Vec3::Zero();
  CHECK(sj(all_zero) == 1e30);

  // threshold is on the squared length: an edge of 2e-15 (4e-30) still counts
  Hex s = unit_cube();
  s[5] = s[1] + Vec3(0, 0, 1e-16);
  CHECK(sj(s) == 1e30);
  s[5] = s[1] + Vec3(0, 0, 2e-15);
  CHECK(sj(s) == doctest::Approx(0.5).epsilon(1e-12));

  // a whole box below the threshold is "degenerate" too; one just above is fine
  Hex tiny = unit_cube();
  for (auto& p : tiny) p *= 1e-16;
  CHECK(sj(tiny) == 1e30);
  for (auto& p : tiny) p *= 1e3;
  CHECK(sj(tiny) == doctest::Approx(1.0));

  // NaN frames never win Verdict's `<` minimum: VTK reports 1.0 for this one
  Hex n = unit_cube();
  n[0].x() = std::numeric_limits<double>::quiet_NaN();
  CHECK(sj(n) == doctest::Approx(1.0));
}

TEST_CASE("scaled jacobian: overloads and pieces agree") {
  Hex h = unit_cube();
  h[6] += Vec3(0.3, -0.2, 0.4);
  h[0] += Vec3(0.1, 0.1, -0.05);
  std::array<double, 9> v;
  ScaledJacobian::corner_values(h, v);
  double m = v[0];
  for (double x : v) m = std::min(m, x);
  CHECK(sj(h) == m);

  double raw[8][3];
  std::vector<Vec3> vec(h.begin(), h.end());
  for (int i = 0; i < 8; ++i)
    for (int k = 0; k < 3; ++k) raw[i][k] = h[i][k];
  CHECK(ScaledJacobian::evaluate(raw) == sj(h));
  CHECK(ScaledJacobian::evaluate(vec) == sj(h));

  // min corner determinant: unscaled, corners only
  CHECK(ScaledJacobian::min_corner_determinant(unit_cube()) == 1.0);
  Hex big = unit_cube();
  for (auto& p : big) p *= 2;
  CHECK(ScaledJacobian::min_corner_determinant(big) == 8.0);
  CHECK(std::string(ScaledJacobian::name) == "scaled_jacobian");
}

TEST_CASE("scaled jacobian: matches VTK on the reference table") {
  std::ifstream in(HEXCUT_TEST_DATA "/quality_reference.txt");
  REQUIRE(in.good());
  std::string line;
  std::size_t rows = 0, degenerate = 0, inverted = 0;
  double worst = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    Hex h;
    for (auto& p : h) ls >> p.x() >> p.y() >> p.z();
    double ref = 0;
    ls >> ref;
    REQUIRE(!ls.fail());
    const double got = sj(h);
    if (ref == 1e30) {
      ++degenerate;
      CHECK(got == 1e30);
    } else {
      worst = std::max(worst, std::abs(got - ref));
      INFO("row ", rows, ": vtk ", ref, " hexcut ", got);
      CHECK(std::abs(got - ref) <= 1e-9);
    }
    inverted += ref < 0;
    ++rows;
  }
  CHECK(rows >= 200);
  CHECK(degenerate >= 5);
  CHECK(inverted >= 10);
  MESSAGE("reference rows ", rows, ", max |hexcut - vtk| = ", worst);
}

TEST_CASE("quality stats on a known list") {
  // values 1, 0.5, 0.1, -0.2, 0.6: mean 0.4, deviations .6 .1 -.3 -.6 .2 -> var 0.86/5 = 0.172
  const std::vector<double> v = {1.0, 0.5, 0.1, -0.2, 0.6};
  const auto s = hexcut::quality_stats_from_values(v);
  CHECK(s.count == 5);
  CHECK(s.avg == doctest::Approx(0.4).epsilon(1e-15));
  CHECK(s.std == doctest::Approx(std::sqrt(0.172)).epsilon(1e-14));
  CHECK(s.min == -0.2);
  CHECK(s.max == 1.0);
  CHECK(s.below_0_2 == 2); // 0.1 and -0.2; 0.2 itself would not count
  CHECK(s.inverted == 1);
  CHECK(s.degenerate == 0);
  // Verdict's 1e30 for a collapsed hex is counted apart: it reads as "above 1", not as good
  const auto g = hexcut::quality_stats_from_values({0.9, hexcut::ScaledJacobian::degenerate_value});
  CHECK(g.degenerate == 1);
  CHECK(g.inverted == 0);

  const auto e = hexcut::quality_stats_from_values({});
  CHECK(e.count == 0);
  CHECK(e.min == std::numeric_limits<double>::infinity());
  CHECK(e.max == -std::numeric_limits<double>::infinity());
  CHECK(hexcut::to_json(e) ==
        "{\"avg\":0,\"std\":0,\"min\":null,\"max\":null,\"below_0_2\":0,\"inverted\":0,\"degenerate\":0,\"count\":0}");

  const auto b = hexcut::quality_stats_from_values({0.2, 0.0, 0.19999999999999998});
  CHECK(b.below_0_2 == 2);
  CHECK(b.inverted == 0); // 0 is not inverted
}

TEST_CASE("quality stats: numpy-identical sums") {
  // numpy.mean / numpy.std of these 300 values (i*0.37 mod 1.9 - 0.8), printed with %.17g.
  std::vector<double> v;
  for (int i = 0; i < 300; ++i) v.push_back(std::fmod(i * 0.37, 1.9) - 0.8);
  const auto s = hexcut::quality_stats_from_values(v);
  CHECK(s.avg == 0.14333333333333514); // additions only: exact under any -ffp-contract
  // d*d + r may be fused into an fma under -march=native: allow an ulp or so there
  CHECK(s.std == doctest::Approx(0.54993231906804252).epsilon(1e-15));
}

TEST_CASE("quality_stats over hexes and to_json") {
  Hex cube = unit_cube(), swapped = unit_cube(), sheared = unit_cube();
  std::swap(swapped[1], swapped[2]);
  for (int i = 4; i < 8; ++i) sheared[i].x() += std::sqrt(3.0); // 60 degrees: 0.5
  const std::vector<Hex> hexes = {cube, swapped, sheared};
  const auto s = hexcut::quality_stats(hexes);
  CHECK(s.count == 3);
  CHECK(s.min == doctest::Approx(-0.5));
  CHECK(s.max == doctest::Approx(1.0));
  CHECK(s.avg == doctest::Approx(1.0 / 3.0));
  CHECK(s.below_0_2 == 1);
  CHECK(s.inverted == 1);

  hexcut::QualityStats j;
  j.count = 3;
  j.avg = 0.1;
  j.std = 1.0 / 3.0;
  j.min = -0.5;
  j.max = 1;
  j.below_0_2 = 1;
  j.inverted = 1;
  CHECK(hexcut::to_json(j) == "{\"avg\":0.10000000000000001,\"std\":0.33333333333333331,\"min\":-0.5,"
                              "\"max\":1,\"below_0_2\":1,\"inverted\":1,\"degenerate\":0,\"count\":3}");
}

TEST_CASE("histogram like numpy.histogram") {
  const std::vector<double> v = {-1.0, -0.95, -0.8, 0.0, 0.05, 0.2, 0.999, 1.0, 1.5, -1.01, 1e30};
  const auto h = hexcut::histogram(v);
  REQUIRE(h.size() == 10);
  // numpy's answer: edges are -1 + i*0.2, so edge 6 is 0.20000000000000018 and 0.2 itself
  // stays in bin 5; -0.8 opens bin 1; 1.0 closes the last bin; out-of-range values are dropped
  const std::vector<std::size_t> expect = {2, 1, 0, 0, 0, 3, 0, 0, 0, 2};
  CHECK(h == expect);
  const auto h4 = hexcut::histogram(v, 4, 0.0, 1.0);
  CHECK(h4 == std::vector<std::size_t>{3, 0, 0, 2});
}

// --- exact frame gradients (JacobianGradient.hh) -------------------------------------------------

#include <hexcut/Quality/JacobianGradient.hh>
#include <random>

TEST_CASE("frame gradients: the values are Verdict's and the gradients the derivatives of them") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-0.3, 0.3);
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Hex p = unit_cube();
    for (auto& x : p) x += Vec3(U(rng), U(rng), U(rng));  // random, some inverted frames
    std::array<double, 9> q;
    ScaledJacobian::corner_values(p, q);
    for (int node = 0; node < 8; ++node) {
      const hexcut::FrameGradients fg = hexcut::frame_gradients(p, node);
      REQUIRE_FALSE(fg.degenerate);
      for (int f = 0; f < 9; ++f) {
        CHECK(fg.q[f] == doctest::Approx(q[f]).epsilon(1e-12));
        // central differences of the frame value along each axis
        for (int k = 0; k < 3; ++k) {
          const double e = 1e-6;
          Hex a = p, b = p;
          a[node][k] += e;
          b[node][k] -= e;
          std::array<double, 9> qa, qb;
          ScaledJacobian::corner_values(a, qa);
          ScaledJacobian::corner_values(b, qb);
          const double fd = (qa[f] - qb[f]) / (2 * e);
          CHECK(fg.g[f][k] == doctest::Approx(fd).epsilon(1e-5).scale(1.0));
          ++checked;
        }
      }
    }
  }
  CHECK(checked == 200 * 8 * 9 * 3);
  // a corner frame does not see the nodes off its three edges; the centre frame sees all
  const hexcut::FrameGradients g6 = hexcut::frame_gradients(unit_cube(), 6);
  CHECK(g6.g[0].norm() == 0.0);  // corner 0's edges reach nodes 1, 3, 4
  CHECK(g6.g[8].norm() == 0.0);  // a perfect cube is a maximum of the centre frame: no slope
  Hex skew = unit_cube();
  skew[6] += Vec3(0.2, -0.1, 0.05);
  CHECK(hexcut::frame_gradients(skew, 6).g[8].norm() > 0.0);
  // a collapsed edge is degenerate, as for Verdict
  Hex flat = unit_cube();
  flat[1] = flat[0];
  CHECK(hexcut::frame_gradients(flat, 0).degenerate);
}
