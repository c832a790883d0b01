// The interpolating B-spline of NAGES curves: interpolation, accuracy on a circle and a helix,
// arc-length parametrisation, closest-point projection.
#include <doctest/doctest.h>
#include <hexcut/Geometry/BSpline.hh>
#include <hexcut/Geometry/Curve.hh>
#include <cmath>

using namespace hexcut;

TEST_CASE("B-spline through a circle's samples stays on the circle") {
  const double r = 0.2;
  std::vector<Vec3> poly;
  for (int k = 0; k < 256; ++k) poly.emplace_back(r * std::cos(2 * M_PI * k / 256), r * std::sin(2 * M_PI * k / 256), 0.5);
  Curve c(poly, true);
  auto pts = c.samples(0.01);
  BSplineCurve s(pts, true);
  CHECK(s.closed());
  CHECK(s.length() == doctest::Approx(c.length()).epsilon(2e-4));  // chord length of the samples
  double worst = 0;
  for (int k = 0; k < 1000; ++k) {
    Vec3 q = s.at(s.length() * k / 1000.0);
    worst = std::max(worst, std::abs(std::hypot(q.x(), q.y()) - r));
    CHECK(q.z() == doctest::Approx(0.5));
  }
  CHECK(worst < 1e-4 * r);  // chordal error of the 256-gon itself is 7.5e-5 r
  // interpolation: passes through its samples
  for (std::size_t i = 0; i < pts.size(); i += 7) CHECK((s.project(pts[i]).point - pts[i]).norm() < 1e-9);
  // projection of an outside point lands on the circle, at the right angle
  Vec3 p(0.5 * std::cos(1.0), 0.5 * std::sin(1.0), 0.5);
  auto pr = s.project(p);
  CHECK(pr.dist == doctest::Approx(0.3).epsilon(1e-4));
  CHECK(pr.s == doctest::Approx(r * 1.0).epsilon(1e-3));
}

TEST_CASE("open B-spline: ends on the end points, arc-length parameter, helix accuracy") {
  std::vector<Vec3> poly;
  for (int k = 0; k <= 400; ++k) {
    double t = 4 * M_PI * k / 400;
    poly.emplace_back(std::cos(t), std::sin(t), 0.1 * t);
  }
  Curve c(poly, false);
  BSplineCurve s(c.samples(0.05), false);
  CHECK((s.at(0) - poly.front()).norm() < 1e-12);
  CHECK((s.at(s.length()) - poly.back()).norm() < 1e-9);
  CHECK(s.max_deviation(c.samples(0.05)) < 2e-3);
  // the parameter is arc length: s.at(L/2) is half way along the helix (t = 2 pi)
  Vec3 mid = s.at(0.5 * s.length());
  CHECK(mid.x() == doctest::Approx(1.0).epsilon(1e-3));
  CHECK(mid.z() == doctest::Approx(0.2 * M_PI).epsilon(1e-3));
  // a straight line is reproduced exactly
  BSplineCurve line({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(3, 0, 0)}, false);
  CHECK((line.at(1.5) - Vec3(1.5, 0, 0)).norm() < 1e-12);
  CHECK(line.project(Vec3(2.2, 1, 0)).s == doctest::Approx(2.2).epsilon(1e-6));
}
