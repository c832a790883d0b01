// Constants from geometry (issue 10, part 3): each threshold that decides a class of cases lives
// in CutOptions or a stage's option struct, follows from h, an angle or the quality target, and
// has a test here that fails without it. Figures were measured on this code (Release, x86-64).
#include <doctest/doctest.h>

#include <hexcut/Core/Generators.hh>
#include <hexcut/IO/ReadMesh.hh>
#include <hexcut/Tool/ReadTool.hh>
#include <hexcut/hexcut.hh>

#include "../own_cases.hh"
#include "../tool_fixtures.hh"

#include <cmath>
#include <cstdio>

using namespace hexcut;

namespace {

double stage_count(const CutReport& _r, const std::string& _stage, const std::string& _key) {
  for (const auto& st : _r.stages)
    if (st.name == _stage)
      for (const auto& [k, x] : st.counts)
        if (k == _key) return x;
  return -1;
}

Vec3 dir_deg(double _deg) { return Vec3(std::cos(_deg * M_PI / 180.0), std::sin(_deg * M_PI / 180.0), 0.0); }

struct Cut {
  CutReport report;
  QualityStats quality;
};
Cut cut(const MeshData& _d, const ToolMesh& _tool, const CutOptions& _o) {
  HexMesh m = to_mesh(_d);
  HexCutter<> cutter(DefaultCutTraits::Weights{}, _o);
  Cut r{cutter.cut(m, _tool), {}};
  r.quality = r.report.quality;
  return r;
}

}  // namespace

TEST_CASE("constants: a junction is narrow when the sine of its angle is below the smoother's target") {
  // target 0.6: the widest narrow angle is asin 0.6 = 36.87 degrees
  CHECK(narrow_junction({dir_deg(0), dir_deg(12)}, 0.6));
  CHECK(narrow_junction({dir_deg(0), dir_deg(36.5)}, 0.6));
  CHECK_FALSE(narrow_junction({dir_deg(0), dir_deg(37.5)}, 0.6));
  CHECK_FALSE(narrow_junction({dir_deg(0), dir_deg(90)}, 0.6));
  CHECK_FALSE(narrow_junction({dir_deg(0), dir_deg(170)}, 0.6));  // obtuse: the hex spans the other side
  // the limit follows the target: 45 degrees is narrow for a target of 0.8 (asin 0.8 = 53.1)
  CHECK(narrow_junction({dir_deg(0), dir_deg(45)}, 0.8));
  CHECK_FALSE(narrow_junction({dir_deg(0), dir_deg(45)}, 0.6));
  // any pair of three decides; one curve alone is no junction
  CHECK(narrow_junction({dir_deg(0), dir_deg(120), dir_deg(130)}, 0.6));
  CHECK_FALSE(narrow_junction({dir_deg(0)}, 0.6));
}

TEST_CASE("constants: the inner node at a running-out chamfer may leave the sharp edge by near_boundary_tol") {
  // The nut_chamfer case (own_cases.hh): the cone chamfer's intersection lines run out along the nut's
  // vertical edges at 10-17 degrees. With the slack the cut needs no relaxation and its worst
  // hex stays above 0.24; held on the edge (slack 0), the pillow hexes there flatten to
  // 0.049 (measured with relaxation for poor hexes off), and the `loosen` step the relaxation
  // then takes for them, which grants the same slack node by node, gets back only to 0.193.
  const hexcut_test::OwnCase nut = hexcut_test::own_nut_chamfer();
  const MeshData& d = nut.mesh;
  const ToolMesh tool = hexcut_test::to_mesh(nut.tool);
  CutOptions o;
  Cut with = cut(d, tool, o);
  CHECK(with.report.valid);
  CHECK(with.report.relaxed.empty());
  CHECK(with.quality.min >= 0.24);
  o.smoothing.near_boundary_tol = 0.0;
  Cut without = cut(d, tool, o);
  CHECK(without.quality.min < 0.2);
  CHECK(without.quality.min < with.quality.min - 0.07);
  bool loosened = false;
  for (const auto& e : without.report.relaxed) loosened = loosened || e.step == "loosen";
  CHECK(loosened);
  o.relax.acceptable = 0.0;  // no hex counts as poor: only inverted ones are relaxed
  Cut bare = cut(d, tool, o);
  CHECK(bare.quality.min < 0.1);
  CHECK(without.quality.min > bare.quality.min + 0.1);
}

/// The project's own block_corner (own_cases.hh).
static void read_case(MeshData& _d, ToolMesh& _tool) {
  const hexcut_test::OwnCase c = hexcut_test::own_block_corner();
  _d = c.mesh;
  _tool = hexcut_test::to_mesh(c.tool);
}

TEST_CASE("constants: point candidates reach the corners of the boundary cell that holds the point") {
  // The window must reach past the nearest corner (at most half a face diagonal, 0.71 h, away)
  // to the far ones (a diagonal, 1.41 h): on block_corner the best node for
  // the box's corners is not always the nearest one. Measured: SJ min 0.677 with the 1.5 h
  // window, 0.4965 with 0.7 h.
  MeshData d;
  ToolMesh tool;
  read_case(d, tool);
  CutOptions o;
  o.throw_if_invalid = false;
  Cut wide = cut(d, tool, o);
  o.point_matching.window = 0.7;
  Cut narrow = cut(d, tool, o);
  MESSAGE("block_corner: window 1.5 h min " << wide.quality.min << ", 0.7 h min " << narrow.quality.min);
  CHECK(wide.report.valid);
  CHECK(wide.quality.min >= 0.677 - 0.02);
  CHECK(narrow.quality.min < wide.quality.min - 0.1);
}

TEST_CASE("constants: with no candidate in the window the nearest node within two windows is taken") {
  // A window too small for any candidate leaves only the fallback: within 3 h every point of
  // block_corner is matched; cut to 0.6 h (less than the nearest corner can be away) some are
  // not.
  MeshData d;
  ToolMesh tool;
  read_case(d, tool);
  CutOptions o;
  o.throw_if_invalid = false;
  o.refinement.retry = false;  // the refined retry would hide what the first cut did
  o.point_matching.window = 0.01;
  Cut fallback = cut(d, tool, o);
  o.point_matching.fallback = 0.6;
  Cut none = cut(d, tool, o);
  const double n_points = stage_count(fallback.report, "match_points", "points");
  MESSAGE("block_corner: points " << n_points << ", matched with fallback 3 h " << stage_count(fallback.report, "match_points", "matched")
                                  << ", 0.6 h " << stage_count(none.report, "match_points", "matched"));
  REQUIRE(n_points > 0);
  CHECK(stage_count(fallback.report, "match_points", "matched") == n_points);
  CHECK(stage_count(none.report, "match_points", "matched") < n_points);
  CHECK(fallback.report.valid);
}
