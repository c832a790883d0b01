// Tool surface layer without CGAL: reading every format, every bad input, check_tool and the
// feature graph.
#include <doctest/doctest.h>

#include <hexcut/Tool/FeatureGraph.hh>
#include <hexcut/Tool/ReadTool.hh>
#include <hexcut/Tool/ToolCheck.hh>

#include "../tool_fixtures.hh"

#include <cmath>
#include <limits>
#include <string>

using namespace hexcut;
using namespace hexcut_test;

namespace {

std::string tmp(const std::string& _name) { return temp_dir() + "/" + _name; }

/// The message check_tool throws ("" if it accepts the mesh).
std::string check_msg(const ToolMesh& _m, const std::string& _name = "t") {
  try {
    check_tool(_m, _name);
  } catch (const ToolError& e) {
    return e.what();
  }
  return "";
}

std::string read_msg(const std::string& _path) {
  try {
    read_tool(_path);
  } catch (const IoError& e) {
    return e.what();
  }
  return "";
}

bool has(const std::string& _s, const std::string& _part) { return _s.find(_part) != std::string::npos; }

} // namespace

TEST_CASE("read_tool: a cube in every format") {
  Soup c = make_cube(Vec3(0, 0, 0), Vec3(1, 1, 1));
  c.v[7] = Vec3(1, 1, 1.000000000123);  // double digits survive in OFF/OBJ/PLY
  write_stl_ascii(tmp("cube_a.stl"), c);
  write_stl_binary(tmp("cube_b.stl"), c);
  write_off(tmp("cube.off"), c);
  write_obj(tmp("cube.obj"), c);
  write_ply(tmp("cube.ply"), c);
  write_off(tmp("CUBE2.OFF"), c);
  for (const char* n : {"cube_a.stl", "cube_b.stl", "cube.off", "cube.obj", "cube.ply", "CUBE2.OFF"}) {
    CAPTURE(n);
    ToolMesh m = read_tool(tmp(n));
    // STL: OpenMesh merges the 36 corner copies into 8 vertices, so the surface is connected.
    CHECK(m.n_vertices() == 8);
    CHECK(m.n_faces() == 12);
    CHECK_NOTHROW(check_tool(m, n));
    ToolReport r = inspect_tool(m);
    CHECK(r.closed);
    CHECK(r.manifold);
    CHECK(r.oriented);
    CHECK(r.n_shells == 1);
    CHECK(r.volume == doctest::Approx(1.0).epsilon(1e-6));
    CHECK(r.area == doctest::Approx(6.0).epsilon(1e-6));
    double zmax = 0;
    for (auto v : m.vertices()) zmax = std::max(zmax, m.point(v)[2]);
    const bool is_stl = std::string(n).find(".stl") != std::string::npos;
    if (!is_stl) CHECK(zmax == 1.000000000123);  // not rounded to float
    else CHECK(zmax == double(float(1.000000000123)));
    // face normals are there and outward
    for (auto f : m.faces()) {
      Vec3 ctr = Vec3::Zero();
      for (auto v : m.fv_range(f)) ctr += detail::tool_vec3(m.point(v)) / 3.0;
      CHECK(detail::tool_vec3(m.normal(f)).dot(ctr - Vec3(0.5, 0.5, 0.5)) > 0);
    }
  }
}

// Binary PLY in both byte orders, with an extra vertex property, a colour and an edge element
// the reader must read past: the project's own PLY parser (parse_ply).
TEST_CASE("read_tool: binary PLY, both byte orders, extra properties and elements") {
  Soup c = make_cube(Vec3(0, 0, 0), Vec3(1, 1, 1));
  for (bool little : {true, false}) {
    CAPTURE(little);
    std::string b = std::string("ply\nformat ") + (little ? "binary_little_endian" : "binary_big_endian") +
                    " 1.0\ncomment made by a test\nelement vertex 8\nproperty double x\nproperty float nx\n"
                    "property double y\nproperty double z\nproperty uchar red\nelement face 12\n"
                    "property list uchar int vertex_indices\nelement edge 1\nproperty int vertex1\nproperty int vertex2\n"
                    "end_header\n";
    auto put = [&](const void* _p, std::size_t _n) {
      const char* q = static_cast<const char*>(_p);
      for (std::size_t k = 0; k < _n; ++k) b += q[little ? k : _n - 1 - k];
    };
    for (const Vec3& p : c.v) {
      const float nx = 0.5f;
      const unsigned char red = 200;
      put(&p[0], 8); put(&nx, 4); put(&p[1], 8); put(&p[2], 8); put(&red, 1);
    }
    for (const auto& f : c.f) {
      const unsigned char n = 3;
      put(&n, 1);
      for (int i : f) put(&i, 4);
    }
    const int e[2] = {0, 1};
    put(&e[0], 4); put(&e[1], 4);
    const std::string name = little ? "bin_le.ply" : "bin_be.ply";
    write_file(tmp(name), b);
    ToolMesh m = read_tool(tmp(name));
    CHECK(m.n_vertices() == 8);
    CHECK(m.n_faces() == 12);
    ToolReport r = inspect_tool(m);
    CHECK(r.closed);
    CHECK(r.oriented);
    CHECK(r.volume == doctest::Approx(1.0).epsilon(1e-12));
    // bounded: a list length beyond the bytes left, and a file cut short
    std::string huge = b;
    huge[b.find("end_header\n") + 11 + 8 * 29] = char(0xff);  // first face's count byte -> 255
    write_file(tmp("huge_" + name), huge);
    CHECK(has(read_msg(tmp("huge_" + name)), "bad list length 255"));  // 1020 bytes asked, 164 left
    write_file(tmp("cut_" + name), b.substr(0, b.size() - 30));
    const std::string cut = read_msg(tmp("cut_" + name));  // the last face's list runs past the end
    CHECK((has(cut, "truncated PLY: the data ends early") || has(cut, "more items than the file has left")));
  }
}

TEST_CASE("read_tool: a sphere from binary STL stays one connected closed surface") {
  Soup s = make_sphere(3);
  write_stl_binary(tmp("sphere.stl"), s);
  ToolMesh m = read_tool(tmp("sphere.stl"));
  CHECK(m.n_vertices() == s.v.size());
  CHECK(m.n_faces() == s.f.size());
  ToolReport r = inspect_tool(m);
  CHECK(r.closed);
  CHECK(r.n_shells == 1);
  CHECK(r.volume == doctest::Approx(4.0 / 3.0 * M_PI).epsilon(0.02));
}

TEST_CASE("read_tool: bad files") {
  SUBCASE("missing") {
    CHECK(has(read_msg(tmp("nope.stl")), "nope.stl: open: cannot open file: no such file"));
  }
  SUBCASE("empty") {
    write_file(tmp("empty.stl"), "");
    CHECK(has(read_msg(tmp("empty.stl")), "empty.stl: empty file"));
    write_file(tmp("empty.off"), "  \n\n");
    CHECK(has(read_msg(tmp("empty.off")), "empty file"));
  }
  SUBCASE("truncated binary STL") {
    std::string b = stl_binary(make_cube());
    write_file(tmp("trunc.stl"), b.substr(0, 84 + 50 * 6 + 20));
    const std::string m = read_msg(tmp("trunc.stl"));
    CHECK(has(m, "trunc.stl: byte 404: truncated binary STL: the header announces 12 triangles (684 bytes)"));
    write_file(tmp("short.stl"), b.substr(0, 40));
    CHECK(has(read_msg(tmp("short.stl")), "84-byte header"));
  }
  SUBCASE("header promises no triangles") {
    write_file(tmp("zero.stl"), stl_binary(Soup()));
    CHECK(has(read_msg(tmp("zero.stl")), "binary STL holds no triangles"));
  }
  SUBCASE("NaN coordinate") {
    Soup c = make_cube();
    c.v[3][1] = std::numeric_limits<double>::quiet_NaN();
    write_stl_binary(tmp("nan.stl"), c);
    CHECK(has(read_msg(tmp("nan.stl")), "non-finite coordinate"));
    write_off(tmp("nan.off"), c);
    CHECK(has(read_msg(tmp("nan.off")), "nan.off: line 6: non-finite coordinate 'nan'"));
    write_obj(tmp("nan.obj"), c);
    CHECK(has(read_msg(tmp("nan.obj")), "nan.obj: line 5: non-finite coordinate"));
    c.v[3][1] = std::numeric_limits<double>::infinity();
    write_ply(tmp("inf.ply"), c);
    CHECK(has(read_msg(tmp("inf.ply")), "non-finite coordinate 'inf'"));
  }
  SUBCASE("garbage") {
    write_file(tmp("junk.off"), "this is not a mesh\n1 2 3\n");
    CHECK(has(read_msg(tmp("junk.off")), "junk.off: line 1: not an OFF file"));
    write_file(tmp("junk.ply"), "ply\nformat ascii 1.0\nelement vertex 3\n");
    CHECK(has(read_msg(tmp("junk.ply")), "no end_header"));
    write_file(tmp("junk.stl"), "solid x\n nothing here at all, not even a facet\nendsolid\n");
    CHECK(has(read_msg(tmp("junk.stl")), "no faces"));
    write_file(tmp("junk.obj"), "hello\nworld\n");
    CHECK(has(read_msg(tmp("junk.obj")), "no faces"));
    write_file(tmp("mesh.xyz"), "1 2 3\n");
    CHECK(has(read_msg(tmp("mesh.xyz")), "unsupported format '.xyz'"));
  }
  SUBCASE("PLY headers OpenMesh would hang or crash on are refused first") {
    const std::string body = "element vertex 3\nproperty double x\nproperty double y\nproperty double z\n"
                             "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    write_file(tmp("fmt.ply"), "ply\nformat ascii +\n" + body);
    CHECK(has(read_msg(tmp("fmt.ply")), "fmt.ply: line 2: bad PLY header line 'format ascii +'"));
    write_file(tmp("kw.ply"), "ply\nformat ascii 1.0\nelemen vertex 3\n" + body.substr(body.find('\n') + 1));
    CHECK(has(read_msg(tmp("kw.ply")), "kw.ply: line 3: bad PLY header line 'elemen vertex 3': unknown keyword 'elemen'"));
  }
  SUBCASE("OFF counts followed by junk") {
    write_file(tmp("junk.off"), "OFF 0 000000 OFF 0 01\n");
    CHECK(has(read_msg(tmp("junk.off")), "junk.off: line 1: bad OFF header: expected vertex and face counts"));
  }
  SUBCASE("vertices but no faces") {
    write_file(tmp("nofaces.off"), "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n");
    CHECK(has(read_msg(tmp("nofaces.off")), "nofaces.off: line 2: OFF header announces 3 vertices and 0 faces: no surface"));
  }
  SUBCASE("truncated OFF") {
    write_file(tmp("short.off"), "OFF\n8 12 0\n0 0 0\n1 0 0\n");
    CHECK(has(read_msg(tmp("short.off")), "truncated OFF"));
  }
  // OFF and OBJ are parsed by the project (OpenMesh's readers ran for minutes on a huge face
  // count and aborted on an OBJ face without a vertex reference: both found by fuzz_tool)
  SUBCASE("OFF face lines are checked") {
    const std::string head = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
    write_file(tmp("huge.off"), head + "5555555555555555555555555500 1 2 3\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
    CHECK(has(read_msg(tmp("huge.off")), "huge.off: line 7: bad number '5555555555555555555555555500' in a face"));
    write_file(tmp("two.off"), head + "2 0 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
    CHECK(has(read_msg(tmp("two.off")), "two.off: line 7: face with 2 vertices (needs at least 3)"));
    write_file(tmp("short_face.off"), head + "4 0 1 2\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
    CHECK(has(read_msg(tmp("short_face.off")), "short_face.off: line 7: face announces 4 vertices, the line has 3"));
    write_file(tmp("range.off"), head + "3 0 2 4\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
    CHECK(has(read_msg(tmp("range.off")), "range.off: line 7: face refers to vertex 4 of 4"));
    write_file(tmp("homog.off"), "4OFF\n4 4 0\n0 0 0 1\n");
    CHECK(has(read_msg(tmp("homog.off")), "unsupported OFF variant '4OFF'"));
  }
  SUBCASE("OBJ face lines are checked") {
    const std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n";
    write_file(tmp("slash.obj"), v + "f /2 3 4\n");
    CHECK(has(read_msg(tmp("slash.obj")), "slash.obj: line 5: bad vertex reference '/2'"));
    write_file(tmp("zero.obj"), v + "f 0 1 2\n");
    CHECK(has(read_msg(tmp("zero.obj")), "bad vertex reference '0'"));
    write_file(tmp("short.obj"), v + "f 1 2\n");
    CHECK(has(read_msg(tmp("short.obj")), "short.obj: line 5: face needs at least 3 vertices"));
    write_file(tmp("range.obj"), v + "f 1 2 9\n");
    CHECK(has(read_msg(tmp("range.obj")), "range.obj: line 5: face refers to vertex 9 of 4"));
    write_file(tmp("back.obj"), v + "f -5 -1 -2\n");
    CHECK(has(read_msg(tmp("back.obj")), "face refers to vertex 0 of 4"));
  }
}

TEST_CASE("check_tool: orientation does not depend on where the tool lies") {
  // a 1e-3 cube moved 1e6 (and 1e9) from the origin: summed about the origin its signed volume
  // cancels to rounding noise; about its own centre it is exact
  for (double off : {0.0, 1e6, 1e9}) {
    Soup c = make_cube();
    for (auto& p : c.v) p = 1e-3 * p + Vec3(off, -off, off);
    ToolReport r = inspect_tool(to_mesh(c));
    INFO("offset " << off);
    CHECK(r.closed);
    CHECK(r.oriented);
    CHECK(r.volume == doctest::Approx(1e-9).epsilon(1e-3));
    c.flip();
    CHECK(!inspect_tool(to_mesh(c)).oriented);
  }
}

TEST_CASE("check_tool: defects, each with a precise message") {
  SUBCASE("open surface") {
    Soup c = make_cube();
    c.f.pop_back();
    write_stl_binary(tmp("open.stl"), c);
    const std::string m = check_msg(read_tool(tmp("open.stl")), "open.stl");
    CHECK(has(m, "open.stl: open surface: 3 boundary edge(s), e.g. edge ("));
    CHECK(!inspect_tool(to_mesh(c)).closed);
  }
  SUBCASE("inverted orientation") {
    Soup c = make_cube();
    c.flip();
    write_off(tmp("inv.off"), c);
    const std::string m = check_msg(read_tool(tmp("inv.off")), "inv.off");
    CHECK(has(m, "inv.off: oriented inward (signed volume -1"));
    CHECK(!inspect_tool(to_mesh(c)).oriented);
  }
  SUBCASE("one face flipped") {
    Soup c = make_cube();
    std::swap(c.f[4][1], c.f[4][2]);
    write_stl_ascii(tmp("flip1.stl"), c);
    ToolMesh mesh = read_tool(tmp("flip1.stl"));
    CHECK(mesh.n_faces() == 12);  // kept, on duplicated vertices
    const std::string m = check_msg(mesh);
    CHECK(has(m, "t: inconsistently oriented faces: 3 edge(s) run the same way in both faces, e.g. faces"));
  }
  SUBCASE("non-manifold edge: two cubes sharing an edge") {
    Soup c = make_cube(Vec3(0, 0, 0), Vec3(1, 1, 1));
    c.append(make_cube(Vec3(1, 1, 0), Vec3(2, 2, 1)));
    write_stl_binary(tmp("nm_edge.stl"), c);
    ToolMesh mesh = read_tool(tmp("nm_edge.stl"));
    CHECK(mesh.n_faces() == 24);
    const std::string m = check_msg(mesh, "nm_edge.stl");
    CHECK(has(m, "nm_edge.stl: non-manifold: 1 edge(s) shared by more than two faces, e.g. edge (1, 1, 0)-(1, 1, 1) with 4 faces"));
    CHECK(!inspect_tool(mesh).manifold);
  }
  SUBCASE("non-manifold edge: a fin on a cube edge") {
    Soup c = make_cube();
    c.v.emplace_back(0.5, -1, 0);  // fin on the edge (0,0,0)-(1,0,0), double-sided
    c.f.push_back({0, 1, 8});
    c.f.push_back({1, 0, 8});
    write_obj(tmp("fin.obj"), c);
    const std::string m = check_msg(read_tool(tmp("fin.obj")));
    CHECK(has(m, "non-manifold: 1 edge(s) shared by more than two faces, e.g. edge (0, 0, 0)-(1, 0, 0) with 4 faces"));
  }
  SUBCASE("non-manifold vertex: two cubes sharing a corner") {
    Soup c = make_cube(Vec3(0, 0, 0), Vec3(1, 1, 1));
    c.append(make_cube(Vec3(1, 1, 1), Vec3(2, 2, 2)));
    write_stl_binary(tmp("nm_vertex.stl"), c);
    const std::string m = check_msg(read_tool(tmp("nm_vertex.stl")));
    CHECK(has(m, "non-manifold: 1 vertex(es) where separate sheets touch, e.g. at (1, 1, 1)"));
  }
  SUBCASE("degenerate: zero-area sliver in a closed surface") {
    // Split the edge a-b = 0-1 at m on one side and close the slit with the sliver (a, b, m).
    Soup c = make_cube();
    const int mid = int(c.v.size());
    c.v.emplace_back(0.5, 0, 0);
    // faces using the directed edge 0->1: split it through mid; the face using 1->0 stays.
    std::vector<std::array<int, 3>> nf;
    for (auto f : c.f) {
      int k = -1;
      for (int i = 0; i < 3; ++i)
        if (f[i] == 0 && f[(i + 1) % 3] == 1) k = i;
      if (k < 0) { nf.push_back(f); continue; }
      const int o = f[(k + 2) % 3];
      nf.push_back({0, mid, o});
      nf.push_back({mid, 1, o});
    }
    nf.push_back({0, 1, mid});  // the sliver closes 1->0 (other face), mid->0 and 1->mid
    c.f = nf;
    ToolMesh mesh = to_mesh(c);
    const std::string m = check_msg(mesh);
    CHECK(has(m, "t: 1 degenerate triangle(s) (zero area or repeated vertices), e.g. face"));
    CHECK(has(m, "at (0.5, 0, 0)"));
  }
  SUBCASE("degenerate: repeated corner in a file is dropped and counted") {
    Soup c = make_cube();
    c.f.push_back({0, 0, 5});
    c.f.push_back({5, 2, 5});
    write_stl_binary(tmp("rep.stl"), c);
    write_stl_ascii(tmp("rep_a.stl"), c);
    write_off(tmp("rep.off"), c);
    for (const char* n : {"rep.stl", "rep_a.stl", "rep.off"}) {
      CAPTURE(n);
      ReadToolInfo info;
      ToolMesh mesh = read_tool(tmp(n), &info);
      CHECK(mesh.n_faces() == 12);
      CHECK(info.n_file_faces == 14);
      CHECK(info.n_dropped_repeated == 2);
      CHECK(check_msg(mesh) == "");  // no area, edges a-b and b-a cancel: nothing lost
    }
  }
  SUBCASE("degenerate: repeated position on distinct vertices") {
    Soup c = make_cube();
    c.v.push_back(c.v[0]);  // two copies of vertex 0 and one of vertex 5: a loose triangle
    c.v.push_back(c.v[0]);
    c.v.push_back(c.v[5]);
    c.f.push_back({8, 9, 10});
    const std::string m = check_msg(to_mesh(c));
    CHECK(has(m, "t: 1 degenerate triangle(s) (zero area or repeated vertices), e.g. face 12 at ("));
  }
  SUBCASE("two disjoint closed shells are fine, a cavity too") {
    Soup c = make_cube(Vec3(0, 0, 0), Vec3(1, 1, 1));
    c.append(make_cube(Vec3(3, 0, 0), Vec3(4, 1, 1)));
    CHECK(check_msg(to_mesh(c)) == "");
    CHECK(inspect_tool(to_mesh(c)).n_shells == 2);
    Soup hollow = make_cube(Vec3(0, 0, 0), Vec3(3, 3, 3));
    Soup cavity = make_cube(Vec3(1, 1, 1), Vec3(2, 2, 2));
    cavity.flip();
    hollow.append(cavity);
    CHECK(check_msg(to_mesh(hollow)) == "");
    CHECK(inspect_tool(to_mesh(hollow)).volume == doctest::Approx(26.0));
    // an inward shell beside the other one is not a cavity
    Soup bad = make_cube(Vec3(0, 0, 0), Vec3(3, 3, 3));
    Soup out = make_cube(Vec3(5, 0, 0), Vec3(6, 1, 1));
    out.flip();
    bad.append(out);
    CHECK(has(check_msg(to_mesh(bad)), "1 shell(s) oriented inward and not inside another"));
  }
  SUBCASE("disjoint shells, one open") {
    Soup c = make_cube(Vec3(0, 0, 0), Vec3(1, 1, 1));
    Soup d = make_cube(Vec3(3, 0, 0), Vec3(4, 1, 1));
    d.f.pop_back();
    c.append(d);
    CHECK(has(check_msg(to_mesh(c)), "open surface: 3 boundary edge(s)"));
  }
}

TEST_CASE("feature graph: cube") {
  ToolMesh m = to_mesh(make_cube());
  FeatureGraph g = build_feature_graph(m);
  CHECK(g.n_feature_edges() == 12);
  CHECK(g.n_corners() == 8);
  CHECK(g.n_curves() == 12);
  CHECK(g.n_patches == 6);
  for (const auto& c : g.curves) {
    CHECK(!c.closed);
    CHECK(c.vertices.size() == 2);
    CHECK(c.points.size() == 2);
    CHECK(c.edges.size() == 1);
    CHECK(g.is_corner[c.vertices.front()]);
    CHECK(g.is_corner[c.vertices.back()]);
    CHECK(c.patch[0] >= 0);
    CHECK(c.patch[1] >= 0);
    CHECK(c.patch[0] != c.patch[1]);
  }
  // every patch is a square: 2 faces
  std::vector<int> count(g.n_patches, 0);
  for (int p : g.face_patch) count[p]++;
  for (int n : count) CHECK(n == 2);
  // deterministic
  FeatureGraph h = build_feature_graph(m);
  CHECK(h.face_patch == g.face_patch);
  for (std::size_t i = 0; i < g.curves.size(); ++i) CHECK(h.curves[i].vertices == g.curves[i].vertices);
  ToolReport r = inspect_tool(m);
  CHECK(r.n_feature_edges == 12);
  CHECK(r.n_corners == 8);
  CHECK(r.n_feature_curves == 12);
}

TEST_CASE("feature graph: 32-sided prism") {
  ToolMesh m = to_mesh(make_prism(32, 1.0, 2.0));
  CHECK(check_msg(m) == "");
  SUBCASE("default 30 degrees: two rims, closed, no corner") {
    FeatureGraph g = build_feature_graph(m);
    CHECK(g.n_feature_edges() == 64);
    CHECK(g.n_corners() == 0);
    REQUIRE(g.n_curves() == 2);
    CHECK(g.n_patches == 3);
    for (const auto& c : g.curves) {
      CHECK(c.closed);
      CHECK(c.vertices.size() == 32);
      CHECK(c.edges.size() == 32);
      const double z = c.points[0][2];
      for (const auto& p : c.points) {
        CHECK(p[2] == z);
        CHECK(std::hypot(p[0], p[1]) == doctest::Approx(1.0));
      }
      CHECK(c.patch[0] != c.patch[1]);
    }
    // consecutive curve vertices are joined by the listed edges
    const auto& c = g.curves[0];
    for (std::size_t i = 0; i < c.vertices.size(); ++i) {
      auto e = m.edge_handle(c.edges[i]);
      int a = m.from_vertex_handle(m.halfedge_handle(e, 0)).idx(), b = m.to_vertex_handle(m.halfedge_handle(e, 0)).idx();
      int u = c.vertices[i], w = c.vertices[(i + 1) % c.vertices.size()];
      CHECK(((a == u && b == w) || (a == w && b == u)));
    }
  }
  SUBCASE("threshold below the side angle (11.25 degrees): the side edges are features") {
    FeatureGraph g = build_feature_graph(m, 10.0);
    CHECK(g.n_feature_edges() == 96);
    CHECK(g.n_corners() == 64);
    CHECK(g.n_curves() == 96);
    CHECK(g.n_patches == 34);
  }
  SUBCASE("threshold above 90 degrees: no features, one patch") {
    FeatureGraph g = build_feature_graph(m, 95.0);
    CHECK(g.n_feature_edges() == 0);
    CHECK(g.n_curves() == 0);
    CHECK(g.n_patches == 1);
  }
}

TEST_CASE("feature graph: hysteresis keeps a crease near the threshold in one piece") {
  // An open strip folded along the x axis: a flat half (y > 0) and a half rising at an angle
  // b_i along crease edge i, alternating 28 and 33 degrees - a model edge of about 30 degrees
  // as tessellation leaves it. Its ends reach the strip's boundary (features too, open mesh).
  Soup s;
  const int n = 10;
  for (int i = 0; i <= n; ++i) {
    const double b = (i % 2 ? 33.0 : 28.0) * M_PI / 180.0;
    s.v.emplace_back(i, 0, 0);                         // C_i = 3i
    s.v.emplace_back(i, 1, 0);                         // R_i = 3i + 1
    s.v.emplace_back(i, -std::cos(b), std::sin(b));    // L_i = 3i + 2
  }
  for (int i = 0; i < n; ++i) {
    const int C0 = 3 * i, R0 = 3 * i + 1, L0 = 3 * i + 2, C1 = C0 + 3, R1 = R0 + 3, L1 = L0 + 3;
    s.f.push_back({C0, C1, R1});
    s.f.push_back({C0, R1, R0});
    s.f.push_back({C0, L0, C1});  // crease edge i's rising face: angle b_i
    s.f.push_back({C1, L0, L1});
  }
  ToolMesh m = to_mesh(s);
  auto crease_edges = [&](const FeatureGraph& g) {
    int k = 0;
    for (auto e : m.edges()) {
      auto h = m.halfedge_handle(e, 0);
      const int a = m.from_vertex_handle(h).idx(), b = m.to_vertex_handle(h).idx();
      if (a % 3 == 0 && b % 3 == 0 && g.is_feature_edge[e.idx()]) ++k;
    }
    return k;
  };
  SUBCASE("without it, only the edges above 30 degrees are sharp") {
    const FeatureGraph g = build_feature_graph(m, 30.0, 0.0);
    CHECK(crease_edges(g) == 5);
  }
  SUBCASE("with it, the whole crease is one curve from boundary to boundary") {
    const FeatureGraph g = build_feature_graph(m);
    CHECK(crease_edges(g) == n);
    int whole = 0;
    for (const auto& c : g.curves) {
      bool on_crease = true;
      for (const auto& p : c.points) on_crease = on_crease && p[1] == 0 && p[2] == 0;
      if (on_crease && c.edges.size() == std::size_t(n)) ++whole;
    }
    CHECK(whole == 1);
  }
  SUBCASE("a smooth surface has no chain to continue: an 18-sided prism's side edges (20 degrees) stay smooth") {
    const FeatureGraph g = build_feature_graph(to_mesh(make_prism(18, 1.0, 2.0)));
    CHECK(g.n_feature_edges() == 36);
    CHECK(g.n_patches == 3);
  }
}

TEST_CASE("feature graph: a sharp turn on a feature chain makes a corner") {
  // An open flat square: its boundary edges are features, each corner has exactly two of them
  // and turns by 90 degrees, so only the turn rule makes it a corner.
  Soup sq;
  sq.v = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  sq.f = {{0, 1, 2}, {0, 2, 3}};
  ToolMesh m = to_mesh(sq);
  FeatureGraph g = build_feature_graph(m, 30.0);
  CHECK(g.n_feature_edges() == 4);
  CHECK(g.n_corners() == 4);
  CHECK(g.n_curves() == 4);
  CHECK(g.n_patches == 1);
  FeatureGraph h = build_feature_graph(m, 95.0);  // turns of 90 degrees are now smooth
  CHECK(h.n_corners() == 0);
  REQUIRE(h.n_curves() == 1);
  CHECK(h.curves[0].closed);
  CHECK(h.curves[0].vertices.size() == 4);
  CHECK(h.curves[0].patch[0] == 0);
  CHECK(h.curves[0].patch[1] == -1);  // the boundary side
  // 8-sided prism: sides are 45 degrees apart, rims turn by 45 degrees
  CHECK(build_feature_graph(to_mesh(make_prism(8)), 50.0).n_corners() == 0);
  CHECK(build_feature_graph(to_mesh(make_prism(8)), 44.0).n_corners() == 16);
}
