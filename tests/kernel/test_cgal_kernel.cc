// The CGAL intersection kernel: inside/outside, closest points, segment and triangle queries,
// self-intersection, and the shared case tools.
#include <doctest/doctest.h>

#include <hexcut/Kernel/Cgal/CgalKernelT.hh>
#include <hexcut/Tool/FeatureGraph.hh>
#include <hexcut/Tool/ReadTool.hh>
#include <hexcut/Tool/ToolCheck.hh>
#include <hexcut/Tool/ToolGenerators.hh>

#include "../own_cases.hh"
#include "../shared_data.hh"
#include "../tool_fixtures.hh"

#include <algorithm>
#include <chrono>
#include <functional>
#include <cstdio>
#include <cmath>
#include <dirent.h>
#include <random>
#include <sstream>
#include <string>

using namespace hexcut;
using namespace hexcut_test;

namespace {
double ms_since(std::chrono::steady_clock::time_point _t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - _t0).count();
}
} // namespace

TEST_CASE("cgal kernel: cube inside/outside/on") {
  CgalKernel k(to_mesh(make_cube()));
  CHECK(k.n_faces() == 12);
  CHECK(k.bbox_min() == Vec3(0, 0, 0));
  CHECK(k.bbox_max() == Vec3(1, 1, 1));
  CHECK(k.side(Vec3(0.5, 0.5, 0.5)) == -1);
  CHECK(k.inside(Vec3(0.5, 0.5, 0.5)));
  CHECK(k.inside(Vec3(1e-12, 0.3, 0.7)));
  CHECK(k.side(Vec3(1.5, 0.5, 0.5)) == 1);
  CHECK(k.side(Vec3(-1e-15, 0.5, 0.5)) == 1);
  CHECK(k.side(Vec3(0, 0.5, 0.5)) == 0);      // face
  CHECK(k.side(Vec3(0.5, 0.5, 1)) == 0);      // on a diagonal of the top face
  CHECK(k.side(Vec3(1, 1, 0.25)) == 0);       // edge
  CHECK(k.side(Vec3(1, 1, 1)) == 0);          // vertex
  CHECK(!k.inside(Vec3(0, 0.5, 0.5)));
  CHECK(k.side(Vec3(0.5, 0.5, 0.5 + 1e-9)) == -1);  // on the axis-aligned ray paths
}

TEST_CASE("cgal kernel: tessellated sphere inside/outside/on") {
  Soup s = make_sphere(3, 1.0, Vec3(0.25, -0.5, 2.0));
  ToolMesh m = to_mesh(s);
  CgalKernel k(m);
  const Vec3 c(0.25, -0.5, 2.0);
  CHECK(k.side(c) == -1);
  int n = 0;
  for (int i = 0; i < 200; ++i) {
    // deterministic directions on the sphere (golden spiral)
    const double z = 1.0 - 2.0 * (i + 0.5) / 200.0, r = std::sqrt(1 - z * z), phi = i * 2.399963229728653;
    const Vec3 d(r * std::cos(phi), r * std::sin(phi), z);
    CHECK(k.side(c + 0.95 * d) == -1);
    CHECK(k.side(c + 1.05 * d) == 1);
    ++n;
  }
  CHECK(n == 200);
  for (auto v : m.vertices()) CHECK(k.side(detail::tool_vec3(m.point(v))) == 0);
  // midpoints of edges are on the surface too
  for (auto e : m.edges()) {
    auto h = m.halfedge_handle(e, 0);
    const Vec3 p = 0.5 * (detail::tool_vec3(m.point(m.from_vertex_handle(h))) + detail::tool_vec3(m.point(m.to_vertex_handle(h))));
    if (k.side(p) != 0) {
      // the midpoint of two doubles is rounded: accept only points within rounding of the surface
      CHECK(k.closest(p).sq_dist < 1e-30);
    }
  }
  const auto hits = k.segment_hits(c - Vec3(2, 0, 0), c + Vec3(2, 0, 0));
  REQUIRE(hits.size() == 2);
  CHECK(hits[0].t == doctest::Approx(0.25).epsilon(0.01));
  CHECK(hits[1].t == doctest::Approx(0.75).epsilon(0.01));
}

TEST_CASE("cgal kernel: closest points on the cube") {
  ToolMesh m = to_mesh(make_cube());
  CgalKernel k(m);
  struct Q { Vec3 p, q; double d2; };
  const Q qs[] = {{Vec3(0.5, 0.5, 2), Vec3(0.5, 0.5, 1), 1.0},
                  {Vec3(2, 3, 0.5), Vec3(1, 1, 0.5), 5.0},
                  {Vec3(0.5, 0.5, 0.1), Vec3(0.5, 0.5, 0), 0.01},
                  {Vec3(-1, -1, -1), Vec3(0, 0, 0), 3.0},
                  {Vec3(0.25, 0.75, 0.5), Vec3(0, 0.75, 0.5), 0.0625},
                  {Vec3(0.3, -0.2, 0.6), Vec3(0.3, 0, 0.6), 0.04}};
  for (const auto& q : qs) {
    CAPTURE(q.p.transpose());
    const auto r = k.closest(q.p);
    CHECK((r.point - q.q).norm() < 1e-12);
    CHECK(std::abs(r.sq_dist - q.d2) < 1e-12);
    REQUIRE(r.face >= 0);
    REQUIRE(r.face < 12);
    // the face holds the point
    const auto f = m.face_handle(r.face);
    const Vec3 n = detail::tool_vec3(m.normal(f));
    const Vec3 a = detail::tool_vec3(m.point(*m.fv_begin(f)));
    CHECK(std::abs(n.dot(r.point - a)) < 1e-12);
  }
}

TEST_CASE("cgal kernel: closest_on_patch") {
  ToolMesh m = to_mesh(make_cube());
  CgalKernel k(m);
  CHECK_THROWS_AS(k.closest_on_patch(Vec3(0, 0, 0), 0), hexcut::Error);
  FeatureGraph g = build_feature_graph(m);
  REQUIRE(g.n_patches == 6);
  k.set_patches(g.face_patch, g.n_patches);
  // patch of the bottom face (normal -z)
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
  // outside the patch's square: clamps to its border
  const auto r2 = k.closest_on_patch(Vec3(2, 0.5, 3), bottom);
  CHECK((r2.point - Vec3(1, 0.5, 0)).norm() < 1e-12);
  CHECK(std::abs(r2.sq_dist - 10.0) < 1e-12);
  // every patch, twice (second call uses the cached tree)
  for (int i = 0; i < 2; ++i)
    for (int pch = 0; pch < 6; ++pch) CHECK(k.closest_on_patch(Vec3(0.5, 0.5, 0.5), pch).sq_dist == doctest::Approx(0.25));
  CHECK_THROWS_AS(k.closest_on_patch(p, 6), hexcut::Error);
  CHECK_THROWS_AS(k.set_patches(std::vector<int>(3, 0), 1), hexcut::Error);
}

TEST_CASE("cgal kernel: a hint never changes the answer (random points, fixed seed)") {
  ToolMesh m = make_cylinder_tool(0.5, 0.5, 0.3, 0.0, 1.0, 48);
  CgalKernel k(m);
  FeatureGraph g = build_feature_graph(m);
  k.set_patches(g.face_patch, g.n_patches);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-0.5, 1.5);
  auto prev = k.closest(Vec3(0.5, 0.5, 0.5));
  int n = 0;
  for (int i = 0; i < 500; ++i) {
    const Vec3 p(U(rng), U(rng), U(rng));
    const auto cold = k.closest(p);
    const auto warm = k.closest(p, prev);  // hint: the previous, unrelated answer
    CHECK(warm.sq_dist == doctest::Approx(cold.sq_dist).epsilon(1e-12));
    CHECK((warm.point - cold.point).norm() < 1e-9);
    const int patch = g.face_patch[cold.face];
    const auto on = k.closest_on_patch(p, patch, cold);  // hint: the exact answer itself
    CHECK(on.sq_dist == doctest::Approx(cold.sq_dist).epsilon(1e-12));
    prev = cold;
    ++n;
  }
  CHECK(n == 500);
}

TEST_CASE("cgal kernel: segment hits on the cube") {
  CgalKernel k(to_mesh(make_cube()));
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
  }
  SUBCASE("from inside, and missing") {
    CHECK(k.segment_hits(Vec3(0.5, 0.5, 0.5), Vec3(0.5, 0.5, 3)).size() == 1);
    CHECK(k.segment_hits(Vec3(0.2, 0.2, 0.2), Vec3(0.8, 0.7, 0.6)).empty());
    CHECK(k.segment_hits(Vec3(2, 2, 2), Vec3(3, 2, 2)).empty());
    CHECK(!k.do_intersect_segment(Vec3(2, 2, 2), Vec3(3, 2, 2)));
    CHECK(k.segment_hits(Vec3(0.5, 0.5, 0.5), Vec3(0.5, 0.5, 0.5)).empty());
  }
  SUBCASE("ending exactly on the surface") {
    auto h = k.segment_hits(Vec3(0.5, 0.25, 0.5), Vec3(0.5, 0.25, 1));
    REQUIRE(h.size() == 1);
    CHECK(h[0].t == 1.0);
  }
}

TEST_CASE("cgal kernel: triangle intersection with the cube") {
  CgalKernel k(to_mesh(make_cube()));
  SUBCASE("a big triangle in the plane z = 0.5 cuts the four sides") {
    std::size_t cop = 99;
    auto segs = k.triangle_intersection(Vec3(-1, -1, 0.5), Vec3(3, -1, 0.5), Vec3(-1, 3, 0.5), &cop);
    CHECK(cop == 0);
    CHECK(segs.size() == 8);  // two triangles per side
    double len = 0;
    for (auto& s : segs) {
      len += (s.first - s.second).norm();
      for (const Vec3* p : {&s.first, &s.second}) {
        CHECK(std::abs((*p)[2] - 0.5) < 1e-12);
        const double x = (*p)[0], y = (*p)[1];
        const bool on_border = std::abs(x) < 1e-12 || std::abs(x - 1) < 1e-12 || std::abs(y) < 1e-12 || std::abs(y - 1) < 1e-12;
        CHECK(on_border);
      }
    }
    CHECK(len == doctest::Approx(4.0).epsilon(1e-12));
    auto hits = k.triangle_hits(Vec3(-1, -1, 0.5), Vec3(3, -1, 0.5), Vec3(-1, 3, 0.5));
    REQUIRE(hits.size() == 8);
    for (std::size_t i = 1; i < hits.size(); ++i) CHECK(hits[i - 1].face < hits[i].face);
    CHECK(k.do_intersect_triangle(Vec3(-1, -1, 0.5), Vec3(3, -1, 0.5), Vec3(-1, 3, 0.5)));
  }
  SUBCASE("a small triangle crossing one face") {
    auto segs = k.triangle_intersection(Vec3(0.9, 0.4, 0.4), Vec3(1.2, 0.5, 0.4), Vec3(0.9, 0.45, 0.6));
    double len = 0;
    for (auto& s : segs) {
      CHECK(std::abs(s.first[0] - 1) < 1e-12);
      CHECK(std::abs(s.second[0] - 1) < 1e-12);
      len += (s.first - s.second).norm();
    }
    CHECK(!segs.empty());
    CHECK(len > 0);
  }
  SUBCASE("coplanar with the top face: counted, not reported; sides give their top edges") {
    std::size_t cop = 0;
    auto segs = k.triangle_intersection(Vec3(-1, -1, 1), Vec3(3, -1, 1), Vec3(-1, 3, 1), &cop);
    CHECK(cop == 2);
    double len = 0;
    for (auto& s : segs) len += (s.first - s.second).norm();
    CHECK(len == doctest::Approx(4.0));
  }
  SUBCASE("inside, outside, degenerate") {
    CHECK(k.triangle_intersection(Vec3(0.2, 0.2, 0.2), Vec3(0.8, 0.2, 0.2), Vec3(0.2, 0.8, 0.2)).empty());
    CHECK(!k.do_intersect_triangle(Vec3(0.2, 0.2, 0.2), Vec3(0.8, 0.2, 0.2), Vec3(0.2, 0.8, 0.2)));
    CHECK(!k.do_intersect_triangle(Vec3(2, 2, 2), Vec3(3, 2, 2), Vec3(2, 3, 2)));
    CHECK(k.triangle_intersection(Vec3(-1, 0.5, 0.5), Vec3(0.5, 0.5, 0.5), Vec3(2, 0.5, 0.5)).empty());
    CHECK(k.do_intersect_triangle(Vec3(-1, 0.5, 0.5), Vec3(0.5, 0.5, 0.5), Vec3(2, 0.5, 0.5)));
  }
}

TEST_CASE("cgal kernel: boxes") {
  CgalKernel k(to_mesh(make_cube()));
  CHECK(k.do_intersect_box(Vec3(0.9, 0.4, 0.4), Vec3(1.1, 0.6, 0.6)));
  CHECK(!k.do_intersect_box(Vec3(0.4, 0.4, 0.4), Vec3(0.6, 0.6, 0.6)));  // inside the solid
  CHECK(!k.do_intersect_box(Vec3(1.1, 0.4, 0.4), Vec3(1.3, 0.6, 0.6)));
  CHECK(k.do_intersect_box(Vec3(1, 0.4, 0.4), Vec3(1.3, 0.6, 0.6)));      // touching
  CHECK(k.do_intersect_box(Vec3(-1, -1, -1), Vec3(2, 2, 2)));             // the box is solid: holds faces
  CHECK(k.any_intersection(Vec3(0.9, 0.4, 0.4), Vec3(1.1, 0.6, 0.6)));
}

TEST_CASE("cgal kernel: self-intersection") {
  CHECK(!CgalKernel::self_intersection(to_mesh(make_cube())));
  CHECK(!CgalKernel::self_intersection(to_mesh(make_sphere(3))));
  Soup two = make_cube(Vec3(0, 0, 0), Vec3(1, 1, 1));
  two.append(make_cube(Vec3(0.5, 0.25, 0.25), Vec3(1.5, 1.25, 1.25)));
  ToolMesh m = to_mesh(two);
  CHECK_NOTHROW(check_tool(m, "two"));  // two closed shells: only the exact test sees the overlap
  const auto msg = CgalKernel::self_intersection(m);
  REQUIRE(msg);
  MESSAGE(*msg);
  CHECK(msg->find("self-intersecting: ") == 0);
  CHECK(msg->find("pair(s) of faces intersect, e.g. faces ") != std::string::npos);
  CHECK(msg->find(" at (") != std::string::npos);
  CgalKernel k(m);
  CHECK(k.self_intersection());
  try {
    check_tool_self_intersection(m, "two.stl");
    FAIL("no throw");
  } catch (const ToolError& e) {
    CHECK(std::string(e.what()).find("two.stl: self-intersecting") == 0);
  }
  // disjoint shells are fine
  Soup apart = make_cube(Vec3(0, 0, 0), Vec3(1, 1, 1));
  apart.append(make_cube(Vec3(2, 0, 0), Vec3(3, 1, 1)));
  CHECK_NOTHROW(check_tool_self_intersection(to_mesh(apart), "apart"));
}

namespace {
/// One case tool: it reads, passes the checks, and the kernel agrees with itself (times are
/// printed, not asserted).
void check_case_tool(const std::string& c, const std::function<ToolMesh()>& _read) {
  const std::string path = c;
  auto t0 = std::chrono::steady_clock::now();
  ToolMesh m = _read();
  const double t_read = ms_since(t0);
  t0 = std::chrono::steady_clock::now();
  CHECK_NOTHROW(check_tool(m, path));
  const double t_check = ms_since(t0);
  t0 = std::chrono::steady_clock::now();
  const FeatureGraph g = build_feature_graph(m);
  const double t_feat = ms_since(t0);
  t0 = std::chrono::steady_clock::now();
  CgalKernel k(m);
  const double t_kernel = ms_since(t0);
  t0 = std::chrono::steady_clock::now();
  const auto self = CgalKernel::self_intersection(m);
  const double t_self = ms_since(t0);
  CHECK(!self);
  const ToolReport r = inspect_tool(m);
  CHECK(r.closed);
  CHECK(r.manifold);
  CHECK(r.oriented);
  CHECK(r.volume > 0);
  // the kernel agrees with itself: a point far outside, the closest point is on the surface
  const Vec3 far = k.bbox_max() + Vec3(1, 1, 1);
  CHECK(k.side(far) == 1);
  const auto cl = k.closest(far);
  CHECK(k.closest(cl.point).sq_dist < 1e-20);
  std::size_t closed = 0;
  for (const auto& cv : g.curves) closed += cv.closed;
  MESSAGE(c << ": " << r.n_vertices << " vertices, " << r.n_faces << " faces, volume " << r.volume
            << "; features(30 deg): " << g.n_feature_edges() << " edges, " << g.n_curves() << " curves ("
            << closed << " closed), " << g.n_corners() << " corners, " << g.n_patches << " patches"
            << "; ms: read " << t_read << ", check " << t_check << ", features " << t_feat
            << ", kernel build " << t_kernel << ", self-intersection " << t_self);
}
}  // namespace

TEST_CASE("cgal kernel: the own case tools") {
  for (const auto& oc : hexcut_test::own_cases()) {
    CAPTURE(oc.name);
    check_case_tool(oc.name, [&] { return to_mesh(oc.tool); });
  }
}

TEST_CASE("shared: cgal kernel: the public case tools") {
  HEXCUT_NEEDS_SHARED("cases");
  const std::string root = hexcut_test::shared_path("cases");
  for (const auto& c : hexcut_test::case_names(root)) {
    const std::string path = root + "/" + c + "/tool.stl";
    if (FILE* f = std::fopen(path.c_str(), "rb")) std::fclose(f);
    else continue;
    CAPTURE(path);
    check_case_tool(c, [&] { return read_tool(path); });
  }
}
