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

// The quads of grid_graph(n) around each node (quad i + (n - 1) j has corner (i, j) lowest).
std::vector<std::vector<int>> grid_node_quads(int n) {
  std::vector<std::vector<int>> nq(std::size_t(n * n));
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i)
      for (int c : {i + n * j, i + 1 + n * j, i + n * (j + 1), i + 1 + n * (j + 1)}) nq[std::size_t(c)].push_back(i + (n - 1) * j);
  return nq;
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
  static_assert(std::is_same_v<MyTraits::PathFinder<MyTraits::Weights>, CostAStarPathFinderT<FixedWeightsT<7, 2>>>);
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

TEST_CASE("cost A*: the same cases as the paper's A*, found exactly") {
  CostAStarPathFinder exact;
  PathGraph g = grid_graph(8);
  Curve line({Vec3(1, 2, 0), Vec3(6, 2, 0)});
  auto p = exact.find(g, PathRequest{&line, 1 + 8 * 2, 6 + 8 * 2, 1.0});
  REQUIRE(p.size() == 6);
  for (std::size_t k = 0; k < p.size(); ++k) CHECK(p[k] == int(1 + k + 8 * 2));
  Curve diag({Vec3(0, 0, 0), Vec3(5, 5, 0)});
  auto pd = exact.find(g, PathRequest{&diag, 0, 5 + 8 * 5, 1.0});
  REQUIRE(pd.size() == 11);
  for (int v : pd) CHECK(diag.project(g.pos[v]).dist <= std::sqrt(0.5) + 1e-12);
  // the loop whose ends nearly meet: walked the long way round
  PathGraph g9 = grid_graph(9);
  Curve c({Vec3(2, 1, 0), Vec3(7, 1, 0), Vec3(7, 7, 0), Vec3(1, 7, 0), Vec3(1, 1, 0)});
  auto loop = exact.find(g9, PathRequest{&c, 2 + 9 * 1, 1 + 9 * 1, 1.0});
  REQUIRE(loop.size() == 24);
  for (int n : loop) CHECK(c.project(g9.pos[n]).dist < 1e-12);
  // blocked nodes
  PathGraph g5 = grid_graph(5);
  for (int i = 1; i < 4; ++i) g5.blocked[i + 5 * 2] = 1;
  Curve mid({Vec3(0, 2, 0), Vec3(4, 2, 0)});
  auto pb = exact.find(g5, PathRequest{&mid, 0 + 5 * 2, 4 + 5 * 2, 1.0});
  REQUIRE(pb.size() >= 7);
  for (int v : pb) CHECK_FALSE(g5.blocked[v]);
}

TEST_CASE("cost A* pays every term along the whole path, the paper's A* only at its front") {
  // Two rows between the ends of a straight curve 0.1 above row A (y = 0) and 0.9 below row
  // B (y = 1): row A's edges carry an extra cost of 0.5 each (a crease cost), row B's none.
  // Summed along the path, row A costs 10 + 3 * 0.1 * 10 + 5 = 18 and row B 10 + 3 * 0.9 * 10
  // = 37: the exact search takes row A. The paper's A* pays the distance only in its
  // heuristic (never along the path), so the extra cost decides and it takes row B.
  PathGraph g;
  for (int i = 0; i <= 10; ++i) g.pos.emplace_back(i, 0, 0);  // row A: nodes 0..10
  for (int i = 0; i <= 10; ++i) g.pos.emplace_back(i, 1, 0);  // row B: nodes 11..21
  g.pos.emplace_back(-1, 0.5, 0);                              // 22: start
  g.pos.emplace_back(11, 0.5, 0);                              // 23: goal
  g.adj.resize(g.pos.size());
  int e = 0;
  auto link = [&](int a, int b, double extra) {
    g.adj[a].emplace_back(b, e);
    g.adj[b].emplace_back(a, e);
    g.edge_extra.push_back(extra);
    ++e;
  };
  for (int i = 0; i < 10; ++i) link(i, i + 1, 0.5);
  for (int i = 0; i < 10; ++i) link(11 + i, 12 + i, 0.0);
  link(22, 0, 0.0);
  link(22, 11, 0.0);
  link(10, 23, 0.0);
  link(21, 23, 0.0);
  g.blocked.assign(g.pos.size(), 0);
  g.edge_allowed.assign(e, 1);
  Curve line({Vec3(-1, 0.1, 0), Vec3(11, 0.1, 0)});
  PathRequest r{&line, 22, 23, 1.0};
  auto exact = CostAStarPathFinder().find(g, r);
  REQUIRE(exact.size() == 13);
  for (std::size_t k = 1; k + 1 < exact.size(); ++k) CHECK(exact[k] == int(k - 1));
  auto paper = AStarPathFinder().find(g, r);
  REQUIRE(paper.size() == 13);
  for (std::size_t k = 1; k + 1 < paper.size(); ++k) CHECK(paper[k] == int(11 + k - 1));
}

TEST_CASE("path finders: with the quads given, no path turns inside one") {
  // On a plane grid every turn is inside a quad: a straight curve is still followed, a bend
  // or a diagonal has no path (edge matching then searches again without the quads).
  const int n = 6;
  PathGraph g = grid_graph(n);
  const auto nq = grid_node_quads(n);
  g.node_faces = &nq;
  Curve line({Vec3(0, 3, 0), Vec3(5, 3, 0)});
  Curve bend({Vec3(0, 0, 0), Vec3(0, 4, 0), Vec3(4, 4, 0)});
  PathRequest straight{&line, 0 + n * 3, 5 + n * 3, 1.0};
  PathRequest bent{&bend, 0, 4 + n * 4, 1.0};
  CHECK(AStarPathFinder().find(g, straight).size() == 6);
  CHECK(CostAStarPathFinder().find(g, straight).size() == 6);
  CHECK(DijkstraPathFinder().find(g, straight).size() == 6);
  CHECK(AStarPathFinder().find(g, bent).empty());
  CHECK(CostAStarPathFinder().find(g, bent).empty());
  CHECK(DijkstraPathFinder().find(g, bent).empty());
  g.node_faces = nullptr;
  CHECK(CostAStarPathFinder().find(g, bent).size() == 9);
}
