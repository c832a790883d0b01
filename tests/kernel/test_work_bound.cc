// The cut's work bound (CutOptions::work_per_node): the smoothing and the relaxation spend
// hex evaluations from one account sized by the changed region, so a cut that cannot converge
// ends in a time that follows that region, and says so; a cut that converges never meets it.
#include <doctest/doctest.h>

#include <hexcut/hexcut.hh>

#include "../own_cases.hh"
#include "../tool_fixtures.hh"

#include <string>

using namespace hexcut;

namespace {
double stage_count(const CutReport& _r, const std::string& _stage, const std::string& _key) {
  double x = 0;
  for (const auto& st : _r.stages)
    if (st.name == _stage)
      for (const auto& [k, v] : st.counts) if (k == _key) x += v;
  return x;
}
}  // namespace

TEST_CASE("work bound: the own cases converge far inside it") {
  const double bound = CutOptions{}.work_per_node;
  for (const auto& oc : hexcut_test::own_cases()) {
    CAPTURE(oc.name);
    HexMesh m = to_mesh(oc.mesh);
    const std::size_t n_in = m.n_cells();
    HexCutter<> c;
    const CutReport r = c.cut(m, hexcut_test::to_mesh(oc.tool));
    CHECK(r.valid);
    CHECK_FALSE(r.out_of_work);
    const double spent = stage_count(r, "smooth", "evaluations") + stage_count(r, "relax", "evaluations");
    const double nodes = std::max(stage_count(r, "smooth", "active_nodes"), 512.0);
    MESSAGE(oc.name << ": " << spent / nodes << " evaluations per movable node, " << n_in << " hexes in");
    CHECK(spent > 0);
    CHECK(spent < 0.75 * bound * nodes);
  }
}

TEST_CASE("work bound: one evaluation per hex stops the smoothing after its first sweep, and an invalid cut says why") {
  const hexcut_test::OwnCase oc = hexcut_test::own_sphere_pocket();
  HexMesh full = to_mesh(oc.mesh);
  HexCutter<> a;
  const CutReport rf = a.cut(full, hexcut_test::to_mesh(oc.tool));
  REQUIRE(rf.valid);
  REQUIRE(stage_count(rf, "smooth", "sweeps") > 1);

  HexMesh m = to_mesh(oc.mesh);
  HexCutter<> b;
  b.options().work_per_node = 1;
  b.options().throw_if_invalid = false;
  const CutReport r = b.cut(m, hexcut_test::to_mesh(oc.tool));
  CHECK(stage_count(r, "smooth", "sweeps") == 1);
  CHECK(stage_count(r, "relax", "evaluations") == 0);  // nothing was left for it
  CHECK(r.quality.min < rf.quality.min);
  if (!r.valid) {
    CHECK(r.out_of_work);
    CHECK(r.invalid_reason.find("work bound ran out") != std::string::npos);
  } else {
    CHECK_FALSE(r.out_of_work);
  }
}
