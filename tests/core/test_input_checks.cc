// What is refused before a cut, besides the files themselves (issue 27): hexes that overlap
// others (a node number edited). It passed every earlier check and then kept the smoothing busy
// for minutes.
#include <doctest/doctest.h>

#include <hexcut/Core/Generators.hh>
#include <hexcut/Core/HexMeshIO.hh>
#include <hexcut/Quality/InputHexes.hh>

#include <random>
#include <string>

using namespace hexcut;

namespace {
/// The message of the Error `_f` throws ("" when it throws none).
template <class F>
std::string error_of(F&& _f) {
  try {
    _f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("input: a hex with another hex's node inside it is unusable, named with the node") {
  MeshData m = make_grid(4, 4, 4);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jitter(-0.02, 0.02);  // of a 0.25 cell: valid, not a grid
  for (Vec3& p : m.points) p += Vec3(jitter(rng), jitter(rng), jitter(rng));
  CHECK(!check_input_hexes(m).unusable);
  CHECK(!first_overlapping_hex(m));
  // hex 21's node 6 (its top far corner) renumbered to the mesh's far corner, pulled out a little
  // (an edited node number): every scaled Jacobian of it stays positive, but it lies across
  // the hexes between
  const int far = int(m.points.size()) - 1;
  m.hexes[21][6] = far;
  m.points[std::size_t(far)] = Vec3(1.3, 1.3, 1.3);
  const auto o = first_overlapping_hex(m);
  REQUIRE(o);
  CHECK(o->cell == 21);
  const InputHexCheck r = check_input_hexes(m);
  REQUIRE(r.unusable);
  CHECK(r.unusable->cell == 21);
  CHECK(r.unusable->what == "overlaps other hexes (node " + std::to_string(o->node) + " lies inside it)");
  // mirrored hexes (reoriented later) are not overlaps
  MeshData g = make_grid(3, 3, 3);
  for (std::size_t c : {std::size_t(0), std::size_t(13)}) reorient_hexes(g, {c});
  const InputHexCheck mirrored = check_input_hexes(g);
  CHECK(mirrored.mirrored.size() == 2);
  CHECK(!mirrored.unusable);
}
