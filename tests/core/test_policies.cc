// The policies are real (issue 11): whole cuts in the core suite, without CGAL, through the
// traits bundle alone -- the Eigen-only kernel (EigenCutTraits) and the second quality metric
// (ConditionNumber, lower is better) -- on the project's own four cases (own_cases.hh; the public files too when ../shared is there). Each output is
// judged here, independently of the report: every hex valid (scaled Jacobian > 0), every
// boundary node on the input boundary or on the tool (brute-force distance to the triangles)
// within 0.1 h (the evaluator's tolerance), every NAGES point a node, the volume within 1 % of the truth. And the second metric changes
// the result the way it should: the cut that optimises the condition number has a lower worst
// condition number than the cut that optimises the scaled Jacobian, on all four cases.
#include <doctest/doctest.h>

#include <hexcut/Concepts/PolicyChecks.hh>
#include <hexcut/Core/HexMeshIO.hh>
#include <hexcut/IO/ReadMesh.hh>
#include <hexcut/Kernel/Eigen/EigenCutTraits.hh>
#include <hexcut/Quality/ConditionNumber.hh>
#include <hexcut/Quality/QualityMetric.hh>
#include <hexcut/Tool/ReadTool.hh>

#include "../own_cases.hh"
#include "../shared_data.hh"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>
#include <string>

using namespace hexcut;

namespace {

struct NoCgal : EigenCutTraits {};                                  // scaled Jacobian
struct NoCgalCubes : EigenCutTraits { using Quality = ConditionNumber; };  // one member overridden

static_assert(check_quality_metric<ConditionNumber>());
static_assert(check_cut_traits<NoCgalCubes>());

/// A case's input: the mesh, the tool, the volume of mesh minus tool.
struct CaseInput {
  std::string name;
  MeshData mesh;
  ToolMesh tool;
  double volume = 0;
};

CaseInput own_case(const hexcut_test::OwnCase& _c) { return {_c.name, _c.mesh, hexcut_test::to_mesh(_c.tool), _c.volume}; }

/// A public case from ../shared/cases (its truth volume from case.json).
CaseInput public_case(const std::string& _case) {
  const std::string dir = hexcut_test::shared_path("cases") + "/" + _case;
  std::ifstream f(dir + "/case.json");
  std::stringstream ss;
  ss << f.rdbuf();
  std::smatch m;
  const std::string s = ss.str();
  REQUIRE(std::regex_search(s, m, std::regex("\"truth_volume\":\\s*([0-9.eE+-]+)")));
  return {_case, read_mesh(dir + "/mesh.vtk"), read_tool(dir + "/tool.stl"), std::stod(m[1])};
}

/// Volume of a trilinear hex: 2x2x2 Gauss points integrate its det J exactly.
double hex_volume(const std::array<Vec3, 8>& _p) {
  static const double g[2] = {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)};
  static const int corner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  double v = 0;
  for (double u : g)
    for (double w : g)
      for (double t : g) {
        const double x[3] = {u, w, t};
        Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
        for (int k = 0; k < 8; ++k)
          for (int d = 0; d < 3; ++d) {
            double dn = 1;
            for (int e = 0; e < 3; ++e) {
              const double s = corner[k][e] ? x[e] : 1 - x[e];
              dn *= e == d ? (corner[k][e] ? 1.0 : -1.0) : s;
            }
            J.col(d) += dn * _p[k];
          }
        v += J.determinant() / 8.0;
      }
  return v;
}

/// Distance from p to a triangle (Ericson's closest-point regions), brute force over a soup.
double dist_to_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return (p - a).norm();
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return (p - b).norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + d1 / (d1 - d3) * ab)).norm();
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return (p - c).norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + d2 / (d2 - d6) * ac)).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return (p - (b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b))).norm();
  const double den = 1.0 / (va + vb + vc);
  return (p - (a + ab * (vb * den) + ac * (vc * den))).norm();
}
struct Soup3 { std::vector<std::array<Vec3, 3>> t; };
Soup3 triangles(const ToolMesh& _t) {
  Soup3 s;
  for (auto f : _t.faces()) {
    std::array<Vec3, 3> tri;
    int k = 0;
    for (auto v : _t.fv_range(f)) tri[k++] = detail::tool_vec3(_t.point(v));
    s.t.push_back(tri);
  }
  return s;
}
Soup3 boundary_triangles(const HexMesh& _m) {
  Soup3 s;
  for (FaceHandle f : _m.boundary_faces()) {
    const auto& fv = _m.face_vertices(f);
    s.t.push_back({_m.point(fv[0]), _m.point(fv[1]), _m.point(fv[2])});
    s.t.push_back({_m.point(fv[0]), _m.point(fv[2]), _m.point(fv[3])});
  }
  return s;
}
double dist(const Soup3& _s, const Vec3& _p) {
  double d = std::numeric_limits<double>::infinity();
  for (const auto& t : _s.t) d = std::min(d, dist_to_triangle(_p, t[0], t[1], t[2]));
  return d;
}

struct Outcome {
  std::size_t n_hex = 0;
  double min_sj = 1, max_condition = 0, volume = 0;
};

template <class Traits>
Outcome cut_case(const CaseInput& _in) {
  HexMesh m = to_mesh(_in.mesh);
  const HexMesh input = m;
  const ToolMesh& tool = _in.tool;
  const std::string& _case = _in.name;
  HexCutterT<HexMesh, Traits> cutter;  // the traits bundle is the only change
  const CutReport& rep = cutter.cut(m, tool);
  REQUIRE(rep.valid);
  const double h = rep.h;
  Outcome o;
  o.n_hex = m.n_cells();
  for (CellHandle c : m.cells()) {
    const auto p = m.cell_points(c);
    const double q = ScaledJacobian::evaluate(p);
    o.min_sj = std::min(o.min_sj, ScaledJacobian::is_degenerate(q) ? -1.0 : q);
    o.max_condition = std::max(o.max_condition, ConditionNumber::evaluate(p));
    o.volume += hex_volume(p);
  }
  // every boundary node on the input boundary or on the tool (the new boundary is exact)
  const Soup3 tool_tris = triangles(tool), input_tris = boundary_triangles(input);
  double worst = 0;
  for (VertexHandle v : m.vertices())
    if (m.is_boundary(v)) worst = std::max(worst, std::min(dist(tool_tris, m.point(v)), dist(input_tris, m.point(v))));
  // every NAGES point is a node
  double worst_point = 0;
  for (const auto& np : cutter.nages().points) {
    double best = std::numeric_limits<double>::infinity();
    for (VertexHandle v : m.vertices()) best = std::min(best, (m.point(v) - np.p).norm());
    worst_point = std::max(worst_point, best);
  }
  const double vt = _in.volume;
  MESSAGE(_case << " (" << std::string(Traits::Quality::name) << ", Eigen kernel): " << rep.n_hex_in << " -> " << o.n_hex << " hexes, SJ min "
                << o.min_sj << ", max condition " << o.max_condition << ", volume error " << (o.volume - vt) / vt
                << ", boundary nodes off by " << worst / h << " h, points off by " << worst_point / h << " h");
  // the quality floor in the optimised metric's own terms; every hex valid whatever it optimised
  CHECK(o.min_sj > 0);
  if constexpr (std::is_same_v<typename Traits::Quality, ScaledJacobian>) CHECK(o.min_sj > ScaledJacobian::acceptable());
  else CHECK(o.max_condition < ConditionNumber::acceptable());
  // the evaluator's surface tolerance: a node next to a narrow junction may leave the sharp input
  // edge by SmoothingOptions::near_boundary_tol (0.08 h, nut_chamfer); every other node is on a surface
  CHECK(worst < 0.1 * h);
  CHECK(worst_point < 1e-9);
  CHECK(std::abs(o.volume - vt) < 0.01 * vt);
  return o;
}

}  // namespace

TEST_CASE("policies: the condition number is a metric where lower is better, and its score orders hexes alike") {
  std::array<Vec3, 8> cube{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0),
                           Vec3(0, 0, 1), Vec3(1, 0, 1), Vec3(1, 1, 1), Vec3(0, 1, 1)};
  CHECK(ConditionNumber::evaluate(cube) == doctest::Approx(1.0).epsilon(1e-12));
  CHECK(quality_score<ConditionNumber>(ConditionNumber::evaluate(cube)) == doctest::Approx(1.0).epsilon(1e-12));
  auto stretched = cube;  // a box 1 x 1 x 4: square corners (SJ 1), but far from a cube
  for (int i = 4; i < 8; ++i) stretched[i].z() = 4;
  CHECK(ScaledJacobian::evaluate(stretched) == doctest::Approx(1.0));
  const double k = ConditionNumber::evaluate(stretched);
  // |A|_F |A^-1|_F / 3 for diag(1, 1, 4): sqrt(18) sqrt(2 + 1/16) / 3
  CHECK(k == doctest::Approx(std::sqrt(18.0) * std::sqrt(2.0625) / 3.0).epsilon(1e-12));
  CHECK(quality_score<ConditionNumber>(k) == doctest::Approx(1.0 / k));
  CHECK(quality_score<ConditionNumber>(k) < quality_score<ConditionNumber>(1.0));
  auto inverted = cube;  // node 6 pushed through the hex: inverted corner
  inverted[6] = Vec3(0.2, 0.2, 0.2);
  std::array<double, 9> cv;
  ConditionNumber::corner_values(inverted, cv);
  CHECK(*std::min_element(cv.begin(), cv.end()) < 0);  // signed: the inverted corner reads -kappa
  CHECK(ConditionNumber::is_degenerate(ConditionNumber::evaluate(inverted)));
  CHECK(quality_score<ConditionNumber>(ConditionNumber::evaluate(inverted)) == -1.0);
  CHECK(quality_score<ConditionNumber>(*std::min_element(cv.begin(), cv.end())) < 0);
  // the scaled Jacobian's score is its value
  CHECK(quality_score<ScaledJacobian>(0.37) == 0.37);
  CHECK(quality_score<ScaledJacobian>(ScaledJacobian::degenerate_value) == -1.0);
  CHECK(acceptable_score<ScaledJacobian>() == 0.2);
  CHECK(acceptable_score<ConditionNumber>() == 0.125);
}

TEST_CASE("policies: without CGAL, the Eigen kernel cuts the four cases") {
  for (const auto& c : hexcut_test::own_cases()) {
    CAPTURE(c.name);
    cut_case<NoCgal>(own_case(c));
  }
}

/// The cut that optimises the condition number has the lower worst condition number. The
/// reverse is not asserted: the smoother is a local optimiser, so optimising one metric can
/// land on a better optimum of another.
void second_metric_changes_the_cut(const CaseInput& _in) {
  const Outcome sj = cut_case<NoCgal>(_in);
  const Outcome cond = cut_case<NoCgalCubes>(_in);
  CHECK(cond.max_condition < sj.max_condition);
  CHECK(cond.n_hex == sj.n_hex);  // the metric moves nodes; it changes no topology here
}

TEST_CASE("policies: the second metric changes the cut the expected way") {
  for (const auto& c : hexcut_test::own_cases()) {
    CAPTURE(c.name);
    second_metric_changes_the_cut(own_case(c));
  }
}

TEST_CASE("shared: policies: without CGAL, the Eigen kernel cuts the four public cases") {
  HEXCUT_NEEDS_SHARED("cases");
  for (const char* c : {"block_corner", "through_hole", "sphere_pocket", "nut_chamfer"}) {
    CAPTURE(c);
    cut_case<NoCgal>(public_case(c));
  }
}

TEST_CASE("shared: policies: the second metric changes the public cases' cut the expected way") {
  HEXCUT_NEEDS_SHARED("cases");
  for (const char* c : {"block_corner", "through_hole", "sphere_pocket", "nut_chamfer"}) {
    CAPTURE(c);
    second_metric_changes_the_cut(public_case(c));
  }
}
