// Validity inside a hex (Quality/Validity.hh): proofs checked against dense sampling, and the
// folds that Verdict's nine points miss are found.
#include <doctest/doctest.h>
#include <hexcut/Quality/ScaledJacobian.hh>
#include <hexcut/Quality/Validity.hh>

#include <random>

using hexcut::Vec3;

namespace {
std::array<Vec3, 8> unit_cube() {
  return {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(1, 0, 1), Vec3(1, 1, 1), Vec3(0, 1, 1)};
}
double dense_min_det(const std::array<Vec3, 8>& _p, int _n = 20) {
  double m = 1e300;
  for (int i = 0; i <= _n; ++i)
    for (int j = 0; j <= _n; ++j)
      for (int k = 0; k <= _n; ++k) {
        Vec3 a, b, c;
        hexcut::detail::trilinear_jacobian(_p, double(i) / _n, double(j) / _n, double(k) / _n, a, b, c);
        m = std::min(m, a.dot(b.cross(c)));
      }
  return m;
}
}  // namespace

TEST_CASE("validity: a box is proven valid, its sampled scaled Jacobian is 1") {
  auto p = unit_cube();
  for (auto& q : p) q = Vec3(2 * q.x(), 0.5 * q.y(), 3 * q.z());
  auto v = hexcut::hex_validity(p);
  CHECK(v.valid);
  CHECK_FALSE(v.undecided);
  CHECK(v.min_sampled == doctest::Approx(1.0));
}

TEST_CASE("validity: an inverted hex (mirrored) is invalid") {
  auto p = unit_cube();
  for (auto& q : p) q.x() = -q.x();
  auto v = hexcut::hex_validity(p);
  CHECK_FALSE(v.valid);
  CHECK(v.min_sampled == doctest::Approx(-1.0));
}

TEST_CASE("validity: random hexes (fixed seed) -- proofs hold, and folds the nine points miss are found") {
  std::mt19937 g(7);
  std::uniform_real_distribution<double> U(-0.6, 0.6);
  int nine_point_valid = 0, hidden_folds = 0, proven = 0;
  for (int t = 0; t < 4000; ++t) {
    auto p = unit_cube();
    for (auto& q : p) q += Vec3(U(g), U(g), U(g));
    const double sj = hexcut::ScaledJacobian::evaluate(p);
    const auto v = hexcut::hex_validity(p);
    const double dense = dense_min_det(p);
    if (v.valid && !v.undecided) {
      ++proven;
      CHECK(dense > 0);  // a proof is never contradicted by sampling
    }
    if (!v.valid) CHECK(dense <= 1e-12);  // an invalid verdict comes from a real sampled fold
    if (sj > 0 && sj < 1e29) {
      ++nine_point_valid;
      if (!v.valid) ++hidden_folds;
    }
  }
  // figures for this seed: about a third pass Verdict's nine points; of those a few percent
  // fold inside
  CHECK(nine_point_valid > 1000);
  CHECK(hidden_folds >= 10);
  CHECK(proven > 1000);
  MESSAGE("nine-point valid " << nine_point_valid << ", of which fold inside " << hidden_folds << "; proven " << proven);
}

TEST_CASE("validity: the 27-point score from the derivative tables equals the point-by-point one") {
  std::mt19937 rng(2612);
  std::uniform_real_distribution<double> jit(-0.45, 0.45);
  int folded = 0;
  for (int n = 0; n < 500; ++n) {
    auto p = unit_cube();
    for (auto& q : p) q += Vec3(jit(rng), jit(rng), jit(rng));
    double least = 1.0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) {
          Vec3 a, b, c;
          hexcut::detail::trilinear_jacobian(p, 0.5 * i, 0.5 * j, 0.5 * k, a, b, c);
          const double nn = a.norm() * b.norm() * c.norm();
          least = std::min(least, nn > 0 ? a.dot(b.cross(c)) / nn : -1.0);
        }
    CHECK(hexcut::hex_min_sampled(p) == doctest::Approx(least).epsilon(1e-12));
    CHECK(hexcut::hex_validity(p, 0).min_sampled == doctest::Approx(least).epsilon(1e-12));
    folded += least <= 0;
  }
  CHECK(folded > 10);  // the jitter reaches folds, so the sign is tested too
  CHECK(folded < 490);
}
