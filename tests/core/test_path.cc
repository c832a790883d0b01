// Curve geometry and the PathFinder policies on a planar grid graph, with exact paths.
#include <doctest/doctest.h>
#include <hexcut/Cut/CutTraits.hh>

using namespace hexcut;

namespace {
// An n x n grid of nodes with unit spacing in the plane z = 0, 4-connected.
PathGraph grid_graph(int n) {
  PathGraph g;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) g.pos.emplace_back(i, j, 0);
  g.adj.resize(g.pos.size());
  int e = 0;
  auto link = [&](int a, int b) { g.adj[a].emplace_back(b, e); g.adj[b].emplace_back(a, e); ++e; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if (i + 1 < n) link(i + n * j, i + 1 + n * j);
      if (j + 1 < n) link(i + n * j, i + n * (j + 1));
    }
  g.blocked.assign(g.pos.size(), 0);
  g.edge_allowed.assign(e, 1);
  return g;
}
}  // namespace

TEST_CASE("Curve: arc length, projection, closed wrap, sub-curves") {
  Curve c({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0)});
  CHECK(c.length() == doctest::Approx(2.0));
  CHECK((c.at(1.5) - Vec3(1, 0.5, 0)).norm() < 1e-15);
  auto pr = c.project(Vec3(0.3, -2, 0));
  CHECK(pr.s == doctest::Approx(0.3));
  CHECK(pr.dist == doctest::Approx(2.0));
  Curve sq({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)}, true);
  CHECK(sq.length() == doctest::Approx(4.0));
  CHECK((sq.at(4.5) - Vec3(0.5, 0, 0)).norm() < 1e-15);
  CHECK(sq.delta(3.9, 0.1) == doctest::Approx(0.2));
  Curve piece = sq.sub(3.5, 4.5);
  CHECK(piece.length() == doctest::Approx(1.0));
  CHECK((piece.front() - Vec3(0, 0.5, 0)).norm() < 1e-15);
  CHECK((piece.back() - Vec3(0.5, 0, 0)).norm() < 1e-15);
  auto near = sq.project_near(Vec3(0.2, 0.05, 0), 3.9, 0.5);
  CHECK(near.s == doctest::Approx(0.2));
}

TEST_CASE("A* follows a straight curve exactly and a diagonal as a staircase next to it") {
  PathGraph g = grid_graph(8);
  AStarPathFinder astar;
  Curve line({Vec3(1, 2, 0), Vec3(6, 2, 0)});
  PathRequest r{&line, 1 + 8 * 2, 6 + 8 * 2, 1.0};
  auto p = astar.find(g, r);
  REQUIRE(p.size() == 6);
  for (std::size_t k = 0; k < p.size(); ++k) CHECK(p[k] == int(1 + k + 8 * 2));
  // a diagonal: every path node within one edge of the curve, 11 nodes (5 steps in x, 5 in y)
  Curve diag({Vec3(0, 0, 0), Vec3(5, 5, 0)});
  PathRequest rd{&diag, 0, 5 + 8 * 5, 1.0};
  auto pd = astar.find(g, rd);
  REQUIRE(pd.size() == 11);
  for (int v : pd) CHECK(diag.project(g.pos[v]).dist <= std::sqrt(0.5) + 1e-12);
}

TEST_CASE("path finders respect blocked nodes and allowed edges, and fail cleanly") {
  PathGraph g = grid_graph(5);
  Curve line({Vec3(0, 2, 0), Vec3(4, 2, 0)});
  for (int i = 1; i < 4; ++i) g.blocked[i + 5 * 2] = 1;  // a wall across the straight way
  AStarPathFinder astar;
  DijkstraPathFinder dij;
  PathRequest r{&line, 0 + 5 * 2, 4 + 5 * 2, 1.0};
  for (auto p : {astar.find(g, r), dij.find(g, r)}) {
    REQUIRE(p.size() >= 7);
    for (int v : p) CHECK_FALSE(g.blocked[v]);
    CHECK(p.front() == r.from);
    CHECK(p.back() == r.to);
  }
  std::fill(g.edge_allowed.begin(), g.edge_allowed.end(), 0);
  CHECK(astar.find(g, r).empty());
  CHECK(dij.find(g, r).empty());
}

TEST_CASE("weights: paper defaults, compile-time and run-time variants") {
  static_assert(DefaultWeights::lambda() == 3.0 && DefaultWeights::a() == 3.0);
  static_assert(FixedWeightsT<15, 25, 10>::lambda() == 1.5 && FixedWeightsT<15, 25, 10>::a() == 2.5);
  RuntimeWeights w{5.0, 2.0};
  CHECK(w.lambda() == 5.0);
  CHECK(AStarPathFinderT<RuntimeWeights>(w).weights().lambda() == 5.0);
  struct MyTraits : CutTraitsBase { using Weights = FixedWeightsT<7, 2>; };
  static_assert(std::is_same_v<MyTraits::PathFinder<MyTraits::Weights>, AStarPathFinderT<FixedWeightsT<7, 2>>>);
  // a large lambda keeps the path on the curve even when a shortcut exists
  PathGraph g = grid_graph(6);
  Curve bend({Vec3(0, 0, 0), Vec3(0, 4, 0), Vec3(4, 4, 0)});
  PathRequest r{&bend, 0, 4 + 6 * 4, 1.0};
  auto p = AStarPathFinderT<FixedWeightsT<10, 3>>().find(g, r);
  REQUIRE(p.size() == 9);
  for (int v : p) CHECK(bend.project(g.pos[v]).dist < 1e-12);
}

TEST_CASE("A*: a curve whose ends nearly meet is followed the long way round, not shortcut") {
  // a square loop of side 6 on the 9x9 grid, open by one unit between its two ends (1,1) and
  // (2,1): the ends are neighbours in the graph, yet the path must walk the whole loop
  PathGraph g = grid_graph(9);
  Curve c({Vec3(2, 1, 0), Vec3(7, 1, 0), Vec3(7, 7, 0), Vec3(1, 7, 0), Vec3(1, 1, 0)});
  PathRequest r;
  r.curve = &c;
  r.from = 2 + 9 * 1;
  r.to = 1 + 9 * 1;
  r.h = 1.0;
  auto path = AStarPathFinder().find(g, r);
  REQUIRE(path.size() == 24);  // 23 unit edges: the whole loop
  CHECK(path.front() == r.from);
  CHECK(path.back() == r.to);
  for (int n : path) CHECK(c.project(g.pos[n]).dist < 1e-12);  // every node on the curve
}
