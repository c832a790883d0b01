// The CGAL-free intersection kernel (EigenKernelT): inside/outside/on, closest points (against
// analytic answers and a brute force over every face), patches and hints, segment and triangle
// queries with their special cases, boxes, self-intersection, bad input, moves, threads, and the
// shared case tools (inside against a brute-force winding number). This file must not include
// CGAL: it is part of the core suite.
#include <doctest/doctest.h>

#include <hexcut/Kernel/Eigen/EigenKernelT.hh>
#include <hexcut/Tool/FeatureGraph.hh>
#include <hexcut/Tool/ReadTool.hh>
#include <hexcut/Tool/ToolCheck.hh>
#include <hexcut/Tool/ToolGenerators.hh>

#include "../own_cases.hh"
#include "../shared_data.hh"
#include "../tool_fixtures.hh"

#if defined(CGAL_VERSION_NR)
#error "test_eigen_kernel.cc belongs to the core suite: it must not include CGAL"
#endif

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <dirent.h>
#include <limits>
#include <random>
#include <string>
#include <thread>
#include <vector>

using namespace hexcut;
using namespace hexcut_test;

namespace {

/// Brute force over every face of the mesh.
double brute_sq_dist(const ToolMesh& _m, const Vec3& _p) {
  double best = std::numeric_limits<double>::infinity();
  for (auto f : _m.faces()) {
    const Tri3 t = detail::ek_face_triangle(_m, f);
    best = std::min(best, (detail::ek_closest_on_triangle(_p, t) - _p).squaredNorm());
  }
  return best;
}

/// Generalized winding number (sum of signed solid angles, van Oosterom-Strackee): ~1 inside a
/// closed outward surface, ~0 outside. Independent of the kernel's ray casting.
double winding_number(const ToolMesh& _m, const Vec3& _p) {
  double w = 0;
  for (auto f : _m.faces()) {
    const Tri3 t = detail::ek_face_triangle(_m, f);
    const Vec3 a = t[0] - _p, b = t[1] - _p, c = t[2] - _p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    w += 2 * std::atan2(num, den);
  }
  return w / (4 * M_PI);
}

double total_length(const std::vector<std::pair<Vec3, Vec3>>& _s) {
  double l = 0;
  for (const auto& s : _s) l += (s.first - s.second).norm();
  return l;
}

} // namespace

TEST_CASE("eigen kernel: cube inside/outside/on") {
  EigenKernel k(to_mesh(make_cube()));
  CHECK(k.n_faces() == 12);
  CHECK(k.mesh().n_faces() == 12);
  CHECK(k.bbox_min() == Vec3(0, 0, 0));
  CHECK(k.bbox_max() == Vec3(1, 1, 1));
  CHECK(k.tolerance() == doctest::Approx(1e-12 * std::sqrt(3.0)));
  CHECK(k.side(Vec3(0.5, 0.5, 0.5)) == -1);
  CHECK(k.inside(Vec3(0.5, 0.5, 0.5)));
  CHECK(k.inside(Vec3(1e-9, 0.3, 0.7)));
  CHECK(k.side(Vec3(1.5, 0.5, 0.5)) == 1);
  CHECK(k.side(Vec3(-1e-9, 0.5, 0.5)) == 1);
  CHECK(k.side(Vec3(0, 0.5, 0.5)) == 0);      // face
  CHECK(k.side(Vec3(0.5, 0.5, 1)) == 0);      // on a diagonal of the top face
  CHECK(k.side(Vec3(1, 1, 0.25)) == 0);       // edge
  CHECK(k.side(Vec3(1, 1, 1)) == 0);          // vertex
  CHECK(k.side(Vec3(0, 0, 0)) == 0);
  CHECK(k.side(Vec3(1e-14, 0.5, 0.5)) == 0);  // within the tolerance
  CHECK(!k.inside(Vec3(0, 0.5, 0.5)));
  CHECK(k.side(Vec3(0.5, 0.5, 0.5 + 1e-9)) == -1);
  // points on the planes of the faces, outside the cube: outside (the rays start in a face plane)
  CHECK(k.side(Vec3(1, 1.5, 0.5)) == 1);
  CHECK(k.side(Vec3(1, 0.5, -0.25)) == 1);
  CHECK(k.side(Vec3(0.5, 1, 1.5)) == 1);
  // a grid of points with coordinates at 1/8: the rays meet edges and faces in the same planes
  int wrong = 0, n = 0;
  for (int i = -2; i <= 10; ++i)
    for (int j = -2; j <= 10; ++j)
      for (int l = -2; l <= 10; ++l) {
        const Vec3 p(i / 8.0, j / 8.0, l / 8.0);
        const bool in_x = i > 0 && i < 8, in_y = j > 0 && j < 8, in_z = l > 0 && l < 8;
        const bool on = i >= 0 && i <= 8 && j >= 0 && j <= 8 && l >= 0 && l <= 8 && !(in_x && in_y && in_z);
        const int expect = in_x && in_y && in_z ? -1 : (on ? 0 : 1);
        wrong += k.side(p) != expect;
        ++n;
      }
  CHECK(n == 13 * 13 * 13);
  CHECK(wrong == 0);
}

TEST_CASE("eigen kernel: tessellated sphere inside/outside/on") {
  const Vec3 c(0.25, -0.5, 2.0);
  ToolMesh m = to_mesh(make_sphere(3, 1.0, c));
  EigenKernel k(m);
  CHECK(k.side(c) == -1);
  for (int i = 0; i < 200; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / 200.0, r = std::sqrt(1 - z * z), phi = i * 2.399963229728653;
    const Vec3 d(r * std::cos(phi), r * std::sin(phi), z);
    CHECK(k.side(c + 0.95 * d) == -1);
    CHECK(k.side(c + 1.05 * d) == 1);
  }
  for (auto v : m.vertices()) CHECK(k.side(detail::tool_vec3(m.point(v))) == 0);
  for (auto e : m.edges()) {
    auto h = m.halfedge_handle(e, 0);
    const Vec3 p = 0.5 * (detail::tool_vec3(m.point(m.from_vertex_handle(h))) + detail::tool_vec3(m.point(m.to_vertex_handle(h))));
    CHECK(k.side(p) == 0);  // within rounding of the surface: inside the tolerance
  }
  const auto hits = k.segment_hits(c - Vec3(2, 0, 0), c + Vec3(2, 0, 0));
  REQUIRE(hits.size() == 2);
  // the axis passes through two icosahedron-derived vertices? no: through faces near (+-1, 0, 0)
  CHECK(hits[0].t == doctest::Approx(0.25).epsilon(0.01));
  CHECK(hits[1].t == doctest::Approx(0.75).epsilon(0.01));
  CHECK(std::abs((hits[0].point - c).norm() - 1) < 0.01);
  // the hit points are on the surface
  CHECK(k.closest(hits[0].point).sq_dist < 1e-28);
  CHECK(k.closest(hits[1].point).sq_dist < 1e-28);
}

TEST_CASE("eigen kernel: closest points on the cube (analytic)") {
  ToolMesh m = to_mesh(make_cube());
  EigenKernel k(m);
  struct Q { Vec3 p, q; double d2; };
  const Q qs[] = {{Vec3(0.5, 0.5, 2), Vec3(0.5, 0.5, 1), 1.0},
                  {Vec3(2, 3, 0.5), Vec3(1, 1, 0.5), 5.0},
                  {Vec3(0.5, 0.5, 0.1), Vec3(0.5, 0.5, 0), 0.01},
                  {Vec3(-1, -1, -1), Vec3(0, 0, 0), 3.0},
                  {Vec3(0.25, 0.75, 0.5), Vec3(0, 0.75, 0.5), 0.0625},
                  {Vec3(0.3, -0.2, 0.6), Vec3(0.3, 0, 0.6), 0.04},
                  {Vec3(0.5, 0.5, 1), Vec3(0.5, 0.5, 1), 0.0}};
  for (const auto& q : qs) {
    CAPTURE(q.p.transpose());
    const auto r = k.closest(q.p);
    CHECK((r.point - q.q).norm() < 1e-12);
    CHECK(std::abs(r.sq_dist - q.d2) < 1e-12);
    REQUIRE(r.face >= 0);
    REQUIRE(r.face < 12);
    const auto f = m.face_handle(r.face);
    const Vec3 n = detail::tool_vec3(m.normal(f));
    const Vec3 a = detail::tool_vec3(m.point(*m.fv_begin(f)));
    CHECK(std::abs(n.dot(r.point - a)) < 1e-12);
  }
  CHECK(k.within(Vec3(0.5, 0.5, 2), 1.0));       // closed ball: touching
  CHECK(!k.within(Vec3(0.5, 0.5, 2), 0.999999));
  CHECK(!k.within(Vec3(0.5, 0.5, 0.5), 0.49));   // deep inside
  CHECK(k.within(Vec3(0.5, 0.5, 0.5), 0.5));
  CHECK(!k.within(Vec3(0.5, 0.5, 0.5), -1));
}

TEST_CASE("eigen kernel: closest on a sphere equals the brute force") {
  ToolMesh m = make_sphere_tool(Vec3(0.1, 0.2, 0.3), 0.7, 48, 25);
  EigenKernel k(m);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-1.5, 1.5);
  int n = 0;
  for (int i = 0; i < 300; ++i) {
    const Vec3 p(U(rng), U(rng), U(rng));
    const auto r = k.closest(p);
    const double b = brute_sq_dist(m, p);
    CHECK(r.sq_dist == b);  // the same triangle function: the search must find the minimum
    CHECK(std::abs((r.point - p).squaredNorm() - r.sq_dist) <= 1e-15 * (1 + r.sq_dist));
    // the polyhedral distance is within the chord error of the analytic sphere distance
    const double analytic = std::abs((p - Vec3(0.1, 0.2, 0.3)).norm() - 0.7);
    CHECK(std::abs(std::sqrt(r.sq_dist) - analytic) < 0.7 * (1 - std::cos(M_PI / 24)) + 1e-12);
    ++n;
  }
  CHECK(n == 300);
}

TEST_CASE("eigen kernel: closest_on_patch and hints") {
  ToolMesh m = to_mesh(make_cube());
  EigenKernel k(m);
  CHECK_THROWS_AS(k.closest_on_patch(Vec3(0, 0, 0), 0), hexcut::Error);
  FeatureGraph g = build_feature_graph(m);
  REQUIRE(g.n_patches == 6);
  k.set_patches(g.face_patch, g.n_patches);
  CHECK(k.n_patches() == 6);
  int bottom = -1;
  for (auto f : m.faces())
    if (m.normal(f)[2] < -0.5) bottom = g.face_patch[f.idx()];
  REQUIRE(bottom >= 0);
  const Vec3 p(0.5, 0.5, 0.9);
  CHECK(k.closest(p).sq_dist == doctest::Approx(0.01));
  const auto r = k.closest_on_patch(p, bottom);
  CHECK((r.point - Vec3(0.5, 0.5, 0)).norm() < 1e-12);
  CHECK(std::abs(r.sq_dist - 0.81) < 1e-12);
  CHECK(g.face_patch[r.face] == bottom);
  const auto r2 = k.closest_on_patch(Vec3(2, 0.5, 3), bottom);
  CHECK((r2.point - Vec3(1, 0.5, 0)).norm() < 1e-12);
  CHECK(std::abs(r2.sq_dist - 10.0) < 1e-12);
  for (int pch = 0; pch < 6; ++pch) CHECK(k.closest_on_patch(Vec3(0.5, 0.5, 0.5), pch).sq_dist == doctest::Approx(0.25));
  // a hint on another patch is ignored
  const auto top = k.closest(Vec3(0.5, 0.5, 0.9));
  CHECK(g.face_patch[top.face] != bottom);
  const auto r3 = k.closest_on_patch(p, bottom, top);
  CHECK(std::abs(r3.sq_dist - 0.81) < 1e-12);
  CHECK(g.face_patch[r3.face] == bottom);
  CHECK_THROWS_AS(k.closest_on_patch(p, 6), hexcut::Error);
  CHECK_THROWS_AS(k.closest_on_patch(p, -1), hexcut::Error);
  CHECK_THROWS_AS(k.set_patches(std::vector<int>(3, 0), 1), hexcut::Error);
  std::vector<int> bad(g.face_patch);
  bad[0] = 7;
  CHECK_THROWS_AS(k.set_patches(bad, 6), hexcut::Error);
  // an empty patch
  std::vector<int> lab(g.face_patch);
  k.set_patches(lab, 7);
  const auto e = k.closest_on_patch(p, 6);
  CHECK(e.face == -1);
  CHECK(std::isinf(e.sq_dist));

  // hints never change the answer
  ToolMesh cyl = make_cylinder_tool(0.5, 0.5, 0.3, 0.0, 1.0, 48);
  EigenKernel kc(cyl);
  FeatureGraph gc = build_feature_graph(cyl);
  kc.set_patches(gc.face_patch, gc.n_patches);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-0.5, 1.5);
  auto prev = kc.closest(Vec3(0.5, 0.5, 0.5));
  int n = 0;
  for (int i = 0; i < 500; ++i) {
    const Vec3 q(U(rng), U(rng), U(rng));
    const auto cold = kc.closest(q);
    const auto warm = kc.closest(q, prev);
    CHECK(warm.sq_dist == cold.sq_dist);
    CHECK(cold.sq_dist == brute_sq_dist(cyl, q));
    const int patch = gc.face_patch[cold.face];
    const auto on = kc.closest_on_patch(q, patch, cold);
    CHECK(on.sq_dist == cold.sq_dist);
    const auto on_cold = kc.closest_on_patch(q, patch);
    CHECK(on_cold.sq_dist == cold.sq_dist);
    const auto on_prev = kc.closest_on_patch(q, patch, prev);  // maybe another patch: ignored
    CHECK(on_prev.sq_dist == cold.sq_dist);
    prev = cold;
    ++n;
  }
  CHECK(n == 500);
}

TEST_CASE("eigen kernel: segment hits on the cube") {
  EigenKernel k(to_mesh(make_cube()));
  SUBCASE("through two faces") {
    auto h = k.segment_hits(Vec3(-1, 0.3, 0.4), Vec3(2, 0.3, 0.4));
    REQUIRE(h.size() == 2);
    CHECK(h[0].t == doctest::Approx(1.0 / 3.0).epsilon(1e-12));
    CHECK(h[1].t == doctest::Approx(2.0 / 3.0).epsilon(1e-12));
    CHECK((h[0].point - Vec3(0, 0.3, 0.4)).norm() < 1e-12);
    CHECK((h[1].point - Vec3(1, 0.3, 0.4)).norm() < 1e-12);
    CHECK(k.do_intersect_segment(Vec3(-1, 0.3, 0.4), Vec3(2, 0.3, 0.4)));
  }
  SUBCASE("through the face diagonals (each point on two triangles): deduplicated") {
    auto h = k.segment_hits(Vec3(0.5, 0.5, -1), Vec3(0.5, 0.5, 2));
    REQUIRE(h.size() == 2);
    CHECK(h[0].t == doctest::Approx(1.0 / 3.0));
    CHECK(h[1].t == doctest::Approx(2.0 / 3.0));
    CHECK(h[0].face < 12);
  }
  SUBCASE("through two vertical edges") {
    auto h = k.segment_hits(Vec3(-1, -1, 0.5), Vec3(2, 2, 0.5));
    REQUIRE(h.size() == 2);
    CHECK((h[0].point - Vec3(0, 0, 0.5)).norm() < 1e-12);
    CHECK((h[1].point - Vec3(1, 1, 0.5)).norm() < 1e-12);
  }
  SUBCASE("through a vertex") {
    auto h = k.segment_hits(Vec3(-1, -1, -1), Vec3(0.5, 0.5, 0.5));
    REQUIRE(h.size() == 1);
    CHECK(h[0].t == doctest::Approx(2.0 / 3.0));
    CHECK((h[0].point - Vec3(0, 0, 0)).norm() < 1e-12);
  }
  SUBCASE("touching an edge from outside") {
    auto h = k.segment_hits(Vec3(-1, 1, 0.5), Vec3(1, -1, 0.5));
    REQUIRE(h.size() == 1);
    CHECK(h[0].t == doctest::Approx(0.5));
    CHECK((h[0].point - Vec3(0, 0, 0.5)).norm() < 1e-12);
  }
  SUBCASE("lying in the top face's plane: end points of the piece, and the diagonal crossing") {
    auto h = k.segment_hits(Vec3(-1, 0.5, 1), Vec3(2, 0.5, 1));
    REQUIRE(h.size() == 3);
    CHECK((h[0].point - Vec3(0, 0.5, 1)).norm() < 1e-12);
    CHECK((h[1].point - Vec3(0.5, 0.5, 1)).norm() < 1e-12);
    CHECK((h[2].point - Vec3(1, 0.5, 1)).norm() < 1e-12);
    CHECK(h[0].t == doctest::Approx(1.0 / 3.0).epsilon(1e-12));
    CHECK(h[2].t == doctest::Approx(2.0 / 3.0).epsilon(1e-12));
    // in the plane but beside the face: nothing
    CHECK(k.segment_hits(Vec3(-1, 1.5, 1), Vec3(2, 1.5, 1)).empty());
    // along an edge: its two end points
    auto e = k.segment_hits(Vec3(-1, 1, 1), Vec3(2, 1, 1));
    REQUIRE(e.size() == 2);
    CHECK((e[0].point - Vec3(0, 1, 1)).norm() < 1e-12);
    CHECK((e[1].point - Vec3(1, 1, 1)).norm() < 1e-12);
  }
  SUBCASE("from inside, and missing") {
    const auto one = k.segment_hits(Vec3(0.5, 0.5, 0.5), Vec3(0.5, 0.5, 3));
    REQUIRE(one.size() == 1);
    CHECK(one[0].t == doctest::Approx(0.2));
    CHECK(k.segment_hits(Vec3(0.2, 0.2, 0.2), Vec3(0.8, 0.7, 0.6)).empty());
    CHECK(!k.do_intersect_segment(Vec3(0.2, 0.2, 0.2), Vec3(0.8, 0.7, 0.6)));
    CHECK(k.segment_hits(Vec3(2, 2, 2), Vec3(3, 2, 2)).empty());
    CHECK(!k.do_intersect_segment(Vec3(2, 2, 2), Vec3(3, 2, 2)));
    CHECK(k.segment_hits(Vec3(0.5, 0.5, 0.5), Vec3(0.5, 0.5, 0.5)).empty());
    CHECK(k.do_intersect_segment(Vec3(1, 0.5, 0.5), Vec3(1, 0.5, 0.5)));
    CHECK(!k.do_intersect_segment(Vec3(0.5, 0.5, 0.5), Vec3(0.5, 0.5, 0.5)));
  }
  SUBCASE("ending exactly on the surface") {
    auto h = k.segment_hits(Vec3(0.5, 0.25, 0.5), Vec3(0.5, 0.25, 1));
    REQUIRE(h.size() == 1);
    CHECK(h[0].t == 1.0);
    CHECK(h[0].point == Vec3(0.5, 0.25, 1));
    auto h0 = k.segment_hits(Vec3(0.5, 0.25, 1), Vec3(0.5, 0.25, 3));
    REQUIRE(h0.size() == 1);
    CHECK(h0[0].t == 0.0);
  }
}

TEST_CASE("eigen kernel: triangle intersection with the cube") {
  EigenKernel k(to_mesh(make_cube()));
  SUBCASE("a big triangle in the plane z = 0.5 cuts the four sides") {
    std::size_t cop = 99;
    auto segs = k.triangle_intersection(Vec3(-1, -1, 0.5), Vec3(3, -1, 0.5), Vec3(-1, 3, 0.5), &cop);
    CHECK(cop == 0);
    CHECK(segs.size() == 8);
    for (auto& s : segs)
      for (const Vec3* p : {&s.first, &s.second}) {
        CHECK(std::abs((*p)[2] - 0.5) < 1e-12);
        const double x = (*p)[0], y = (*p)[1];
        const bool on_border = std::abs(x) < 1e-12 || std::abs(x - 1) < 1e-12 || std::abs(y) < 1e-12 || std::abs(y - 1) < 1e-12;
        CHECK(on_border);
      }
    CHECK(total_length(segs) == doctest::Approx(4.0).epsilon(1e-12));
    auto hits = k.triangle_hits(Vec3(-1, -1, 0.5), Vec3(3, -1, 0.5), Vec3(-1, 3, 0.5));
    REQUIRE(hits.size() == 8);
    for (std::size_t i = 1; i < hits.size(); ++i) CHECK(hits[i - 1].face < hits[i].face);
    CHECK(k.do_intersect_triangle(Vec3(-1, -1, 0.5), Vec3(3, -1, 0.5), Vec3(-1, 3, 0.5)));
  }
  SUBCASE("a triangle in y = 0.5 through the corner edge x = z = 1: exact end points") {
    // the triangle (0.5, 0.5), (1.5, 0.5), (0.5, 1.5) in (x, z): meets x = 1 for z in [0.5, 1]
    // and z = 1 for x in [0.5, 1]
    auto segs = k.triangle_intersection(Vec3(0.5, 0.5, 0.5), Vec3(1.5, 0.5, 0.5), Vec3(0.5, 0.5, 1.5));
    double on_x = 0, on_z = 0;
    for (auto& s : segs) {
      CHECK(std::abs(s.first[1] - 0.5) < 1e-15);
      CHECK(std::abs(s.second[1] - 0.5) < 1e-15);
      const bool fx = std::abs(s.first[0] - 1) < 1e-15 && std::abs(s.second[0] - 1) < 1e-15;
      const bool fz = std::abs(s.first[2] - 1) < 1e-15 && std::abs(s.second[2] - 1) < 1e-15;
      CHECK((fx || fz));
      (fx ? on_x : on_z) += (s.first - s.second).norm();
    }
    CHECK(on_x == doctest::Approx(0.5).epsilon(1e-12));
    CHECK(on_z == doctest::Approx(0.5).epsilon(1e-12));
    // the extreme end points are the analytic ones
    double zmin = 9, xmin = 9;
    for (auto& s : segs) {
      for (const Vec3* p : {&s.first, &s.second}) {
        if (std::abs((*p)[0] - 1) < 1e-15) zmin = std::min(zmin, (*p)[2]);
        if (std::abs((*p)[2] - 1) < 1e-15) xmin = std::min(xmin, (*p)[0]);
      }
    }
    CHECK(zmin == doctest::Approx(0.5).epsilon(1e-14));
    CHECK(xmin == doctest::Approx(0.5).epsilon(1e-14));
  }
  SUBCASE("coplanar with the top face: counted, not reported; sides give their top edges") {
    std::size_t cop = 0;
    auto segs = k.triangle_intersection(Vec3(-1, -1, 1), Vec3(3, -1, 1), Vec3(-1, 3, 1), &cop);
    CHECK(cop == 2);
    CHECK(segs.size() == 4);
    CHECK(total_length(segs) == doctest::Approx(4.0));
    // a small coplanar triangle inside one top triangle: counted once
    std::size_t cop1 = 0;
    CHECK(k.triangle_intersection(Vec3(0.6, 0.1, 1), Vec3(0.9, 0.1, 1), Vec3(0.9, 0.3, 1), &cop1).empty());
    CHECK(cop1 == 1);
    CHECK(k.do_intersect_triangle(Vec3(0.6, 0.1, 1), Vec3(0.9, 0.1, 1), Vec3(0.9, 0.3, 1)));
  }
  SUBCASE("coplanar, sharing only an edge piece: that segment") {
    // in the plane x = 1, outside the face, along its edge y = 1
    std::size_t cop = 7;
    auto segs = k.triangle_intersection(Vec3(1, 1, 0.2), Vec3(1, 2, 0.5), Vec3(1, 1, 0.8), &cop);
    CHECK(cop == 0);
    // the face x = 1's triangle along y = 1 and the faces y = 1 (crossed along that line)
    double len = 0;
    for (auto& s : segs) {
      CHECK(std::abs(s.first[0] - 1) < 1e-15);
      CHECK(std::abs(s.first[1] - 1) < 1e-15);
      CHECK(std::abs(s.second[1] - 1) < 1e-15);
      len = std::max(len, (s.first - s.second).norm());
    }
    CHECK(!segs.empty());
    CHECK(len == doctest::Approx(0.6));
  }
  SUBCASE("a single point gives nothing") {
    // touching the vertex (1, 1, 1) from outside
    CHECK(k.triangle_intersection(Vec3(1, 1, 1), Vec3(2, 2, 1.5), Vec3(2, 1.5, 2)).empty());
    CHECK(k.do_intersect_triangle(Vec3(1, 1, 1), Vec3(2, 2, 1.5), Vec3(2, 1.5, 2)));
    // its corner on the top face
    CHECK(k.triangle_intersection(Vec3(0.5, 0.25, 1), Vec3(0.2, 0.5, 2), Vec3(0.8, 0.5, 2)).empty());
    CHECK(k.do_intersect_triangle(Vec3(0.5, 0.25, 1), Vec3(0.2, 0.5, 2), Vec3(0.8, 0.5, 2)));
  }
  SUBCASE("inside, outside, degenerate") {
    CHECK(k.triangle_intersection(Vec3(0.2, 0.2, 0.2), Vec3(0.8, 0.2, 0.2), Vec3(0.2, 0.8, 0.2)).empty());
    CHECK(!k.do_intersect_triangle(Vec3(0.2, 0.2, 0.2), Vec3(0.8, 0.2, 0.2), Vec3(0.2, 0.8, 0.2)));
    CHECK(!k.do_intersect_triangle(Vec3(2, 2, 2), Vec3(3, 2, 2), Vec3(2, 3, 2)));
    std::size_t cop = 5;
    CHECK(k.triangle_intersection(Vec3(-1, 0.5, 0.5), Vec3(0.5, 0.5, 0.5), Vec3(2, 0.5, 0.5), &cop).empty());
    CHECK(cop == 0);
    CHECK(k.do_intersect_triangle(Vec3(-1, 0.5, 0.5), Vec3(0.5, 0.5, 0.5), Vec3(2, 0.5, 0.5)));
    CHECK(!k.do_intersect_triangle(Vec3(0.2, 0.5, 0.5), Vec3(0.5, 0.5, 0.5), Vec3(0.8, 0.5, 0.5)));
    CHECK(k.any_intersection(Vec3(-1, -1, 0.5), Vec3(3, -1, 0.5), Vec3(-1, 3, 0.5)));
  }
}

TEST_CASE("eigen kernel: boxes") {
  EigenKernel k(to_mesh(make_cube()));
  CHECK(k.do_intersect_box(Vec3(0.9, 0.4, 0.4), Vec3(1.1, 0.6, 0.6)));
  CHECK(!k.do_intersect_box(Vec3(0.4, 0.4, 0.4), Vec3(0.6, 0.6, 0.6)));  // inside the solid
  CHECK(!k.do_intersect_box(Vec3(1.1, 0.4, 0.4), Vec3(1.3, 0.6, 0.6)));
  CHECK(k.do_intersect_box(Vec3(1, 0.4, 0.4), Vec3(1.3, 0.6, 0.6)));      // touching
  CHECK(k.do_intersect_box(Vec3(-1, -1, -1), Vec3(2, 2, 2)));             // the box is solid
  CHECK(k.any_intersection(Vec3(0.9, 0.4, 0.4), Vec3(1.1, 0.6, 0.6)));
  // a tilted face: the octahedron |x| + |y| + |z| = 1
  Soup o;
  o.v = {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(0, 0, 1), Vec3(0, 0, -1)};
  o.f = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  EigenKernel ko(to_mesh(o));
  CHECK(ko.side(Vec3(0.2, 0.2, 0.2)) == -1);
  CHECK(ko.side(Vec3(0.4, 0.4, 0.4)) == 1);
  CHECK(!ko.do_intersect_box(Vec3(0.34, 0.34, 0.34), Vec3(0.5, 0.5, 0.5)));  // x + y + z > 1 in the box
  CHECK(ko.do_intersect_box(Vec3(0.33, 0.33, 0.33), Vec3(0.5, 0.5, 0.5)));
  CHECK(!ko.do_intersect_box(Vec3(-0.1, -0.1, -0.1), Vec3(0.1, 0.1, 0.1)));
  CHECK(ko.do_intersect_box(Vec3(0.25, 0.25, 0.5), Vec3(0.3, 0.3, 0.6)));  // x + y + z = 1 at a corner
  CHECK(std::abs(std::sqrt(ko.closest(Vec3(1, 1, 1)).sq_dist) - 2 / std::sqrt(3.0)) < 1e-14);
}

TEST_CASE("eigen kernel: self-intersection") {
  CHECK(!EigenKernel::self_intersection(to_mesh(make_cube())));
  CHECK(!EigenKernel::self_intersection(to_mesh(make_sphere(3))));
  CHECK(!EigenKernel::self_intersection(to_mesh(make_torus(1.0, 0.3, 24, 12))));
  CHECK(!EigenKernel::self_intersection(make_cylinder_tool(0.5, 0.5, 0.3, 0.0, 1.0, 48)));
  Soup two = make_cube(Vec3(0, 0, 0), Vec3(1, 1, 1));
  two.append(make_cube(Vec3(0.5, 0.25, 0.25), Vec3(1.5, 1.25, 1.25)));
  ToolMesh m = to_mesh(two);
  CHECK_NOTHROW(check_tool(m, "two"));
  const auto msg = EigenKernel::self_intersection(m);
  REQUIRE(msg);
  MESSAGE(*msg);
  CHECK(msg->find("self-intersecting: ") == 0);
  CHECK(msg->find("pair(s) of faces intersect, e.g. faces ") != std::string::npos);
  CHECK(msg->find(" at (") != std::string::npos);
  EigenKernel k(m);
  CHECK(k.self_intersection());
  // touching shells (a shared face plane, no shared vertex) intersect; disjoint ones do not
  Soup touch = make_cube(Vec3(0, 0, 0), Vec3(1, 1, 1));
  touch.append(make_cube(Vec3(1, 0.25, 0.25), Vec3(2, 0.75, 0.75)));
  CHECK(EigenKernel::self_intersection(to_mesh(touch)));
  Soup apart = make_cube(Vec3(0, 0, 0), Vec3(1, 1, 1));
  apart.append(make_cube(Vec3(2, 0, 0), Vec3(3, 1, 1)));
  CHECK(!EigenKernel::self_intersection(to_mesh(apart)));
  // a fold: one vertex pushed through the opposite side of a prism
  Soup fold = make_prism(8, 1.0, 1.0);
  fold.v[0] = Vec3(-1.5, 0.05, 0.45);  // through the far wall, off its edges
  CHECK(EigenKernel::self_intersection(to_mesh(fold)));
}

TEST_CASE("eigen kernel: bad input, moves, threads") {
  ToolMesh m = to_mesh(make_sphere(2));
  EigenKernel k0(m);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  CHECK_THROWS_AS(k0.closest(Vec3(nan, 0, 0)), hexcut::Error);
  CHECK_THROWS_AS(k0.side(Vec3(0, inf, 0)), hexcut::Error);
  CHECK_THROWS_AS(k0.inside(Vec3(0, 0, -inf)), hexcut::Error);
  CHECK_THROWS_AS(k0.segment_hits(Vec3(0, 0, 0), Vec3(nan, 1, 1)), hexcut::Error);
  CHECK_THROWS_AS(k0.triangle_intersection(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, nan, 0)), hexcut::Error);
  CHECK_THROWS_AS(k0.do_intersect_box(Vec3(0, 0, 0), Vec3(inf, 1, 1)), hexcut::Error);
  CHECK_THROWS_AS(k0.within(Vec3(nan, 0, 0), 1), hexcut::Error);
  CHECK_THROWS_AS(EigenKernel{ToolMesh()}, hexcut::ToolError);

  EigenKernel k1(std::move(k0));
  CHECK(k1.side(Vec3(0, 0, 0)) == -1);
  EigenKernel k2(to_mesh(make_cube()));
  k2 = std::move(k1);
  CHECK(k2.n_faces() == m.n_faces());
  CHECK(k2.side(Vec3(0, 0, 0)) == -1);

  // several threads at once give the serial answers
  ToolMesh big = make_sphere_tool(Vec3(0, 0, 0), 1.0, 64, 33);
  EigenKernel k(big);
  FeatureGraph g = build_feature_graph(big);
  k.set_patches(g.face_patch, g.n_patches);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-1.3, 1.3);
  std::vector<Vec3> pts(4000);
  for (auto& p : pts) p = Vec3(U(rng), U(rng), U(rng));
  std::vector<double> d_serial(pts.size());
  std::vector<int> s_serial(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    d_serial[i] = k.closest(pts[i]).sq_dist;
    s_serial[i] = k.side(pts[i]);
  }
  std::vector<int> bad(4, 0);
  std::vector<std::thread> th;
  for (int t = 0; t < 4; ++t)
    th.emplace_back([&, t] {
      for (std::size_t i = std::size_t(t); i < pts.size(); i += 4) {
        if (k.closest(pts[i]).sq_dist != d_serial[i]) ++bad[std::size_t(t)];
        if (k.side(pts[i]) != s_serial[i]) ++bad[std::size_t(t)];
        if (k.closest_on_patch(pts[i], 0).face < 0) ++bad[std::size_t(t)];
      }
    });
  for (auto& t : th) t.join();
  CHECK(bad == std::vector<int>(4, 0));
  // and the sides are right: the polyhedron lies between radius cos(pi/32)-ish and 1
  int wrong = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double r = pts[i].norm();
    if (r < 0.99) wrong += s_serial[i] != -1;
    if (r > 1.0 + 1e-9) wrong += s_serial[i] != 1;
  }
  CHECK(wrong == 0);
}

namespace {
/// A case tool against the brute-force distance and the winding number.
void check_case_tool(const std::string& c, const ToolMesh& m) {
  EigenKernel k(m);
  CHECK(!EigenKernel::self_intersection(m));
  const Vec3 far = k.bbox_max() + Vec3(1, 1, 1);
  CHECK(k.side(far) == 1);
  const auto cl = k.closest(far);
  CHECK(k.closest(cl.point).sq_dist < 1e-20);
  CHECK(k.side(cl.point) == 0);
  const double diag = (k.bbox_max() - k.bbox_min()).norm();
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> U(0, 1);
  int n = 0, wrong = 0, n_in = 0, dist_wrong = 0;
  for (int i = 0; i < 150; ++i) {
    const Vec3 lo = k.bbox_min() - 0.05 * (k.bbox_max() - k.bbox_min());
    const Vec3 hi = k.bbox_max() + 0.05 * (k.bbox_max() - k.bbox_min());
    const Vec3 p = lo + Vec3(U(rng), U(rng), U(rng)).cwiseProduct(hi - lo);
    const auto r = k.closest(p);
    dist_wrong += r.sq_dist != brute_sq_dist(m, p);
    if (r.sq_dist < 1e-8 * diag * diag) continue;  // too near the surface for the winding number
    const double w = winding_number(m, p);
    const int expect = w > 0.5 ? -1 : 1;
    wrong += k.side(p) != expect;
    n_in += expect < 0;
    ++n;
  }
  MESSAGE(c << ": " << m.n_faces() << " faces, " << n << " points (" << n_in << " inside), " << wrong
            << " sides and " << dist_wrong << " distances wrong");
  CHECK(n > 100);
  CHECK(wrong == 0);
  CHECK(dist_wrong == 0);
  // the mesh nodes of a hex grid aligned with the tool's box corners: on-plane points are 0
  for (auto v : m.vertices()) {
    if (v.idx() % 7) continue;
    CHECK(k.side(detail::tool_vec3(m.point(v))) == 0);
  }
}
}  // namespace

TEST_CASE("eigen kernel: the own case tools (inside against the winding number)") {
  for (const auto& oc : hexcut_test::own_cases()) {
    CAPTURE(oc.name);
    check_case_tool(oc.name, to_mesh(oc.tool));
  }
}

TEST_CASE("shared: eigen kernel: the public case tools (inside against the winding number)") {
  HEXCUT_NEEDS_SHARED("cases");
  const std::string root = hexcut_test::shared_path("cases");
  for (const auto& c : hexcut_test::case_names(root)) {
    const std::string path = root + "/" + c + "/tool.stl";
    if (FILE* f = std::fopen(path.c_str(), "rb")) std::fclose(f);
    else continue;
    CAPTURE(path);
    check_case_tool(c, read_tool(path));
  }
}
