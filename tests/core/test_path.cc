// Curve geometry and the PathFinder policies on a planar grid graph, with exact paths.
#include <doctest/doctest.h>
#include <hexcut/Cut/CutTraits.hh>
#include <algorithm>
#include <tuple>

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

// --- PathGraph::for_each_step: the graph's rules in one place, for any finder -------------------
namespace {
// A third-party finder that knows nothing of the rules: breadth-first search (fewest edges),
// each node expanded once with the parent it was reached by, stepping only along the moves
// PathGraph::for_each_step offers.
struct BfsPathFinder {
  std::vector<int> find(const PathGraph& _g, const PathRequest& _r) const {
    std::vector<int> parent(_g.pos.size(), -1);
    std::vector<unsigned char> seen(_g.pos.size(), 0);
    std::vector<int> queue{_r.from};
    seen[std::size_t(_r.from)] = 1;
    for (std::size_t q = 0; q < queue.size() && !seen[std::size_t(_r.to)]; ++q) {
      const int o = queue[q];
      _g.for_each_step(parent[std::size_t(o)], o, _r.to, [&](int _nb, int, double) {
        if (seen[std::size_t(_nb)]) return;
        seen[std::size_t(_nb)] = 1;
        parent[std::size_t(_nb)] = o;
        queue.push_back(_nb);
      });
    }
    std::vector<int> path;
    if (!seen[std::size_t(_r.to)]) return path;
    for (int v = _r.to; v >= 0; v = parent[std::size_t(v)]) { path.push_back(v); if (v == _r.from) break; }
    std::reverse(path.begin(), path.end());
    return path;
  }
};

// The same search over adj with no rules at all: what a finder that forgets them produces.
std::vector<int> naive_bfs(const PathGraph& _g, int _from, int _to) {
  std::vector<int> parent(_g.pos.size(), -1), queue{_from};
  std::vector<unsigned char> seen(_g.pos.size(), 0);
  seen[std::size_t(_from)] = 1;
  for (std::size_t q = 0; q < queue.size(); ++q)
    for (auto [nb, e] : _g.adj[std::size_t(queue[q])])
      if (!seen[std::size_t(nb)]) { seen[std::size_t(nb)] = 1; parent[std::size_t(nb)] = queue[q]; queue.push_back(nb); }
  std::vector<int> path;
  for (int v = _to; v >= 0; v = parent[std::size_t(v)]) { path.push_back(v); if (v == _from) break; }
  std::reverse(path.begin(), path.end());
  return path;
}

// The rules checked from scratch (not through PathGraph): consecutive nodes joined by an allowed
// edge, no inner node blocked, no three consecutive nodes on one quad of node_faces.
bool keeps_rules(const PathGraph& _g, const std::vector<int>& _p) {
  for (std::size_t k = 1; k < _p.size(); ++k) {
    bool edge = false;
    for (auto [nb, e] : _g.adj[std::size_t(_p[k - 1])]) edge = edge || (nb == _p[k] && _g.edge_allowed[std::size_t(e)]);
    if (!edge) return false;
    if (k + 1 < _p.size() && _g.blocked[std::size_t(_p[k])]) return false;
  }
  if (_g.node_faces)
    for (std::size_t k = 2; k < _p.size(); ++k)
      for (int f : (*_g.node_faces)[std::size_t(_p[k - 2])]) {
        const auto& b = (*_g.node_faces)[std::size_t(_p[k - 1])];
        const auto& c = (*_g.node_faces)[std::size_t(_p[k])];
        if (std::count(b.begin(), b.end(), f) && std::count(c.begin(), c.end(), f)) return false;
      }
  return true;
}

using Steps = std::vector<std::tuple<int, int, double>>;
Steps steps_of(const PathGraph& _g, int _prev, int _node, int _to) {
  Steps out;
  _g.for_each_step(_prev, _node, _to, [&](int _nb, int _e, double _x) { out.emplace_back(_nb, _e, _x); });
  return out;
}
}  // namespace

TEST_CASE("PathGraph::for_each_step offers exactly the admissible moves, in adj order") {
  // 3 x 3 grid: adj[4] = (1, e3), (3, e5), (5, e7), (7, e8)
  PathGraph g = grid_graph(3);
  CHECK(steps_of(g, -1, 4, 8) == Steps{{1, 3, 0.0}, {3, 5, 0.0}, {5, 7, 0.0}, {7, 8, 0.0}});
  g.edge_extra.assign(g.edge_allowed.size(), 0.0);
  g.edge_extra[7] = 0.25;
  g.edge_allowed[5] = 0;  // 4 - 3 not allowed
  g.blocked[1] = 1;       // 1 blocked ...
  g.blocked[7] = 1;       // ... and 7, but 7 is the target
  CHECK(steps_of(g, -1, 4, 7) == Steps{{5, 7, 0.25}, {7, 8, 0.0}});
  // with the quads known: coming from 1, only the straight step on to 7 leaves every quad
  // (a step back to 1 is a turn too)
  PathGraph q = grid_graph(3);
  const auto nq = grid_node_quads(3);
  q.node_faces = &nq;
  CHECK(steps_of(q, 1, 4, 8) == Steps{{7, 8, 0.0}});
  CHECK(steps_of(q, 3, 4, 8) == Steps{{5, 7, 0.0}});
  CHECK(steps_of(q, -1, 4, 8).size() == 4);  // no rule on the first step
  // admits(): the contract find() must meet
  CHECK(q.admits({1, 4, 7}, 1, 7));
  CHECK_FALSE(q.admits({1, 4, 5}, 1, 5));  // turn inside quad 1
  CHECK_FALSE(q.admits({1, 4, 7}, 1, 8));  // wrong end
  CHECK(q.admits({}, 1, 7));               // no path
  CHECK(q.admits({4}, 4, 4));
}

TEST_CASE("a third-party finder over for_each_step cannot turn inside a quad or cross a blocked node") {
  // 3 x 3 grid, only quad 0 (nodes 0, 1, 3, 4) known. The fewest-edge paths 0-1-4 and 0-3-4
  // both turn inside it: the rule-free search takes 0-1-4, the finder the way round.
  PathGraph g = grid_graph(3);
  std::vector<std::vector<int>> nq(9);
  for (int c : {0, 1, 3, 4}) nq[std::size_t(c)] = {0};
  g.node_faces = &nq;
  Curve c({Vec3(0, 0, 0), Vec3(1, 1, 0)});
  PathRequest r{&c, 0, 4, 1.0};
  const auto naive = naive_bfs(g, 0, 4);
  CHECK(naive == std::vector<int>{0, 1, 4});
  CHECK_FALSE(g.admits(naive, 0, 4));
  CHECK_FALSE(keeps_rules(g, naive));
  const auto p = BfsPathFinder().find(g, r);
  CHECK(p == std::vector<int>{0, 1, 2, 5, 4});
  CHECK(g.admits(p, 0, 4));
  CHECK(keeps_rules(g, p));
  g.blocked[2] = 1;  // the way round by 2 is closed: round by 6 instead
  CHECK(BfsPathFinder().find(g, r) == std::vector<int>{0, 3, 6, 7, 4});
  g.blocked[4] = 1;  // a blocked target is still reached
  CHECK(BfsPathFinder().find(g, r) == std::vector<int>{0, 3, 6, 7, 4});
  g.blocked[7] = 1;  // both ways round closed: no path
  CHECK(BfsPathFinder().find(g, r).empty());
  // the existing finders agree that the only admissible path is gone
  CHECK(AStarPathFinder().find(g, r).empty());
  CHECK(DijkstraPathFinder().find(g, r).empty());
  // on the full 6 x 6 grid with every quad known, only straight paths exist
  PathGraph f = grid_graph(6);
  const auto fq = grid_node_quads(6);
  f.node_faces = &fq;
  Curve bend({Vec3(0, 0, 0), Vec3(0, 4, 0), Vec3(4, 4, 0)});
  CHECK(BfsPathFinder().find(f, PathRequest{&bend, 0, 4 + 6 * 4, 1.0}).empty());
  CHECK(BfsPathFinder().find(f, PathRequest{&bend, 0 + 6 * 3, 5 + 6 * 3, 1.0}) == std::vector<int>{18, 19, 20, 21, 22, 23});
}

TEST_CASE("for_each_step: every finder's path between any two nodes keeps the rules") {
  // 6 x 6 grid, the quads of a checkerboard known, a few nodes blocked, one edge off
  const int n = 6;
  PathGraph g = grid_graph(n);
  std::vector<std::vector<int>> nq(std::size_t(n * n));
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i)
      if ((i + j) % 2 == 0)
        for (int c : {i + n * j, i + 1 + n * j, i + n * (j + 1), i + 1 + n * (j + 1)}) nq[std::size_t(c)].push_back(i + (n - 1) * j);
  g.node_faces = &nq;
  for (int b : {8, 15, 22}) g.blocked[std::size_t(b)] = 1;
  g.edge_allowed[12] = 0;
  int found = 0, total = 0;
  for (int a = 0; a < n * n; ++a)
    for (int b = 0; b < n * n; ++b) {
      if (a == b) continue;
      Curve c({g.pos[std::size_t(a)], g.pos[std::size_t(b)]});
      PathRequest r{&c, a, b, 1.0};
      for (const auto& p : {BfsPathFinder().find(g, r), AStarPathFinder().find(g, r), CostAStarPathFinder().find(g, r),
                            DijkstraPathFinder().find(g, r)}) {
        ++total;
        if (p.empty()) continue;
        ++found;
        if (!g.admits(p, a, b) || !keeps_rules(g, p)) FAIL("path " << a << " -> " << b << " breaks the rules");
      }
    }
  CHECK(total == 4 * n * n * (n * n - 1));
  CHECK(found > total / 4);  // the check is not vacuous
}

TEST_CASE("the finders find the same paths as before for_each_step") {
  // node sequences recorded with the finders as they were before they went through
  // PathGraph::for_each_step (each re-checking the rules itself)
  using P = std::vector<int>;
  AStarPathFinder astar;
  CostAStarPathFinder cost;
  DijkstraPathFinder dij;
  AStarPathFinderT<FixedWeightsT<10, 3>> astar10;
  auto all4 = [&](const PathGraph& _g, const PathRequest& _r, const P& _a, const P& _c, const P& _d, const P& _a10) {
    CHECK(astar.find(_g, _r) == _a);
    CHECK(cost.find(_g, _r) == _c);
    CHECK(dij.find(_g, _r) == _d);
    CHECK(astar10.find(_g, _r) == _a10);
  };
  {
    PathGraph g = grid_graph(8);
    Curve line({Vec3(1, 2, 0), Vec3(6, 2, 0)});
    const P straight{17, 18, 19, 20, 21, 22};
    all4(g, PathRequest{&line, 17, 22, 1.0}, straight, straight, straight, straight);
    Curve diag({Vec3(0, 0, 0), Vec3(5, 5, 0)});
    const P stairs{0, 1, 9, 10, 18, 19, 27, 28, 36, 37, 45};
    all4(g, PathRequest{&diag, 0, 45, 1.0}, stairs, stairs, stairs, stairs);
  }
  {
    PathGraph g = grid_graph(5);
    for (int i = 1; i < 4; ++i) g.blocked[std::size_t(i + 10)] = 1;
    Curve line({Vec3(0, 2, 0), Vec3(4, 2, 0)});
    const P round{10, 5, 6, 7, 8, 9, 14};
    all4(g, PathRequest{&line, 10, 14, 1.0}, round, round, round, round);
  }
  {
    PathGraph g = grid_graph(6);
    Curve bend({Vec3(0, 0, 0), Vec3(0, 4, 0), Vec3(4, 4, 0)});
    const P along{0, 6, 12, 18, 24, 25, 26, 27, 28};
    all4(g, PathRequest{&bend, 0, 28, 1.0}, along, along, along, along);
    const auto nq = grid_node_quads(6);
    g.node_faces = &nq;
    Curve line({Vec3(0, 3, 0), Vec3(5, 3, 0)});
    const P straight{18, 19, 20, 21, 22, 23};
    all4(g, PathRequest{&line, 18, 23, 1.0}, straight, straight, straight, straight);
    all4(g, PathRequest{&bend, 0, 28, 1.0}, P{}, P{}, P{}, P{});
  }
  {
    PathGraph g = grid_graph(9);
    Curve c({Vec3(2, 1, 0), Vec3(7, 1, 0), Vec3(7, 7, 0), Vec3(1, 7, 0), Vec3(1, 1, 0)});
    const P loop{11, 12, 13, 14, 15, 16, 25, 34, 43, 52, 61, 70, 69, 68, 67, 66, 65, 64, 55, 46, 37, 28, 19, 10};
    all4(g, PathRequest{&c, 11, 10, 1.0}, loop, loop, P{11, 10}, loop);  // Dijkstra has no far-end rule
  }
  {
    // the two rows of "cost A* pays every term along the whole path"
    PathGraph g;
    for (int i = 0; i <= 10; ++i) g.pos.emplace_back(i, 0, 0);
    for (int i = 0; i <= 10; ++i) g.pos.emplace_back(i, 1, 0);
    g.pos.emplace_back(-1, 0.5, 0);
    g.pos.emplace_back(11, 0.5, 0);
    g.adj.resize(g.pos.size());
    int e = 0;
    auto link = [&](int a, int b, double x) {
      g.adj[std::size_t(a)].emplace_back(b, e);
      g.adj[std::size_t(b)].emplace_back(a, e);
      g.edge_extra.push_back(x);
      ++e;
    };
    for (int i = 0; i < 10; ++i) link(i, i + 1, 0.5);
    for (int i = 0; i < 10; ++i) link(11 + i, 12 + i, 0.0);
    link(22, 0, 0.0);
    link(22, 11, 0.0);
    link(10, 23, 0.0);
    link(21, 23, 0.0);
    g.blocked.assign(g.pos.size(), 0);
    g.edge_allowed.assign(std::size_t(e), 1);
    Curve line({Vec3(-1, 0.1, 0), Vec3(11, 0.1, 0)});
    const P rowA{22, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 23}, rowB{22, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 23};
    all4(g, PathRequest{&line, 22, 23, 1.0}, rowB, rowA, rowA, rowA);
  }
  {
    // every rule at once: checkerboard quads, blocked nodes, an edge off, extra costs, a bent curve
    const int n = 7;
    PathGraph g = grid_graph(n);
    std::vector<std::vector<int>> nq(std::size_t(n * n));
    for (int j = 0; j + 1 < n; ++j)
      for (int i = 0; i + 1 < n; ++i)
        if ((i + j) % 2 == 0)
          for (int c : {i + n * j, i + 1 + n * j, i + n * (j + 1), i + 1 + n * (j + 1)}) nq[std::size_t(c)].push_back(i + (n - 1) * j);
    g.node_faces = &nq;
    for (int b : {17, 24, 31}) g.blocked[std::size_t(b)] = 1;
    g.edge_extra.assign(g.edge_allowed.size(), 0.0);
    for (std::size_t e = 0; e < g.edge_extra.size(); e += 5) g.edge_extra[e] = 0.3;
    g.edge_allowed[20] = 0;
    Curve c({Vec3(0, 0, 0), Vec3(5, 1, 0), Vec3(6, 5, 0), Vec3(2, 6, 0)});
    PathRequest r{&c, 0, 2 + n * 6, 1.0};
    const P around{0, 1, 2, 3, 4, 11, 18, 19, 20, 27, 34, 41, 40, 39, 38, 37, 44};
    CHECK(astar.find(g, r) == around);
    CHECK(cost.find(g, r) == around);
    CHECK(dij.find(g, r) == P{0, 1, 2, 9, 16, 23, 30, 37, 44});
    for (const auto& p : {astar.find(g, r), cost.find(g, r), dij.find(g, r)}) CHECK(g.admits(p, r.from, r.to));
  }
}
