// The cut computes in a frame normalised to the box around mesh and tool (HexCutterT::Frame),
// so a model's units and its place in space do not change the result: the through-hole case
// of test_cut.cc is cut at sizes from 1e-9 to 1e12 and at offsets up to 1e9, and every run
// must give the same hexes, the same quality and, mapped back, the same untouched nodes as the
// unit run (and the moved ones within a fraction of h).
#include <doctest/doctest.h>

#include <hexcut/Core/Generators.hh>
#include <hexcut/hexcut.hh>

#include "../tool_fixtures.hh"

#include <cmath>
#include <string>
#include <vector>

using namespace hexcut;

namespace {

struct Run {
  std::size_t n_hex = 0;
  QualityStats q;
  std::vector<Vec3> nodes;  ///< mapped back to the unit model
  std::vector<char> moved;  ///< per node: not an input node at its input position
  double h = 0;
  std::string first_nages_point;
};

Run cut_at(double _scale, const Vec3& _offset) {
  MeshData grid = make_grid(16, 16, 6, Vec3(0, 0, 0), Vec3(1, 1, 0.4));
  for (Vec3& p : grid.points) p = _scale * p + _offset;
  hexcut_test::Soup s = hexcut_test::make_prism(64, 0.25, 0.6);
  for (Vec3& p : s.v) p = _scale * (p + Vec3(0.51, 0.49, -0.1)) + _offset;
  HexMesh m = to_mesh(grid);
  ToolMesh tool = hexcut_test::to_mesh(s);
  HexCutter<> cutter;
  const CutReport& r = cutter.cut(m, tool);
  Run out;
  out.n_hex = m.n_cells();
  out.q = r.quality;
  out.h = r.h / _scale;
  for (VertexHandle v : m.vertices()) out.nodes.push_back((m.point(v) - _offset) / _scale);
  auto origin = m.find_vertex_property<int>("hexcut_origin_node");
  for (VertexHandle v : m.vertices()) {
    const int o = origin.is_valid() ? m.property(origin, v) : -1;
    out.moved.push_back(o < 0 || !(m.point(v) == grid.points[std::size_t(o)]));
  }
  return out;
}

}  // namespace

TEST_CASE("frame: the cut is the same at any size and offset") {
  const Run unit = cut_at(1.0, Vec3::Zero());
  REQUIRE(unit.n_hex == 1356);  // test_cut.cc's through hole
  struct Placement { double scale; Vec3 offset; };
  const std::vector<Placement> at = {
      {1e-9, Vec3::Zero()}, {1e-3, Vec3::Zero()}, {1e6, Vec3::Zero()}, {1e12, Vec3::Zero()},
      {1.0, Vec3(1e3, -2e3, 5e2)}, {1.0, Vec3(1e6, 1e6, -1e6)}, {1.0, Vec3(1e9, -1e9, 1e9)},
      {1e3, Vec3(1e9, 1e9, 1e9)}, {1e-6, Vec3(1e-3, 0, -1e-3)}};
  for (const auto& p : at) {
    CAPTURE(p.scale);
    CAPTURE(p.offset.transpose());
    const Run r = cut_at(p.scale, p.offset);
    CHECK(r.n_hex == unit.n_hex);
    // at offset 1e9 the input itself is rounded to 1.2e-7 (the ulp there), 2e-6 of h
    CHECK(r.h == doctest::Approx(unit.h).epsilon(1e-5));
    CHECK(r.q.inverted == 0);
    REQUIRE(r.nodes.size() == unit.nodes.size());
    // The frame maps a power-of-two size without rounding (the next test: bit-identical);
    // other sizes and offsets round the input by ~1e-16 of the model. The smoothing is a
    // sequence of accept/reject decisions over thousands of node steps: a decision that flips
    // on a rounding-level margin moves that node by a fraction of its step, and its neighbours
    // follow. So the moved nodes settle within a fraction of h of the unit run's, at the same
    // quality; the nodes neither run moved are the input's own in both.
    CHECK(r.q.min == doctest::Approx(unit.q.min).epsilon(0.03));
    CHECK(r.q.avg == doctest::Approx(unit.q.avg).epsilon(1e-3));
    double worst_moved = 0, worst_kept = 0;
    for (std::size_t i = 0; i < r.nodes.size(); ++i) {
      const double d = (r.nodes[i] - unit.nodes[i]).norm();
      if (unit.moved[i] || r.moved[i]) worst_moved = std::max(worst_moved, d);
      else worst_kept = std::max(worst_kept, d);
    }
    CHECK(worst_kept < 1e-6);
    CHECK(worst_moved < 0.3 * unit.h);
  }
}

TEST_CASE("frame: sizes that are powers of two give bit-identical nodes") {
  const Run unit = cut_at(1.0, Vec3::Zero());
  for (double s : {0x1p-30, 0x1p-3, 0x1p+5, 0x1p+40}) {
    CAPTURE(s);
    const Run r = cut_at(s, Vec3::Zero());
    REQUIRE(r.nodes.size() == unit.nodes.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < r.nodes.size(); ++i) differ += !(r.nodes[i] == unit.nodes[i]);
    CHECK(differ == 0);
  }
}
