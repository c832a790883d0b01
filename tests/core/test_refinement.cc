// Core/Refinement.hh: the 3-refinement templates and their closure, on their own (no CGAL).
#include <doctest/doctest.h>
#include <hexcut/Core/Refinement.hh>
#include <hexcut/Quality/ScaledJacobian.hh>

#include <cmath>
#include <map>
#include <random>

using hexcut::Vec3;

namespace {

using Hexes = std::vector<std::array<int, 8>>;

/// Exact volume of a trilinear hex (2 x 2 x 2 Gauss points integrate its Jacobian exactly).
double hex_volume(const std::vector<Vec3>& _p, const std::array<int, 8>& _h) {
  static const int bit[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const double g[2] = {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)};
  double v = 0;
  for (double u : g)
    for (double w : g)
      for (double t : g) {
        const double cu[2] = {1 - u, u}, cw[2] = {1 - w, w}, ct[2] = {1 - t, t};
        Vec3 du = Vec3::Zero(), dw = Vec3::Zero(), dt = Vec3::Zero();
        for (int k = 0; k < 8; ++k) {
          const Vec3& x = _p[_h[k]];
          const int a = bit[k][0], b = bit[k][1], c = bit[k][2];
          du += (a ? 1 : -1) * cw[b] * ct[c] * x;
          dw += cu[a] * (b ? 1 : -1) * ct[c] * x;
          dt += cu[a] * cw[b] * (c ? 1 : -1) * x;
        }
        v += du.dot(dw.cross(dt)) / 8;
      }
  return v;
}

struct Shape {
  double volume = 0, min_sj = 2;
  std::size_t boundary_quads = 0, overfull = 0, open_edges = 0;
};

Shape shape(const std::vector<Vec3>& _p, const Hexes& _h) {
  Shape s;
  std::map<std::array<int, 4>, int> faces;
  for (const auto& h : _h) {
    s.volume += hex_volume(_p, h);
    std::array<Vec3, 8> c;
    for (int i = 0; i < 8; ++i) c[i] = _p[h[i]];
    s.min_sj = std::min(s.min_sj, hexcut::ScaledJacobian::evaluate(c));
    for (const auto& f : hexcut::detail::ref_faces()) {
      std::array<int, 4> k{h[f[0]], h[f[1]], h[f[2]], h[f[3]]};
      std::sort(k.begin(), k.end());
      ++faces[k];
    }
  }
  // boundary quads, and whether they close up: every boundary edge in exactly two of them
  std::map<std::pair<int, int>, int> edges;
  for (const auto& h : _h)
    for (const auto& f : hexcut::detail::ref_faces()) {
      std::array<int, 4> k{h[f[0]], h[f[1]], h[f[2]], h[f[3]]};
      std::array<int, 4> sk = k;
      std::sort(sk.begin(), sk.end());
      const int n = faces[sk];
      if (n > 2) ++s.overfull;
      if (n != 1) continue;
      ++s.boundary_quads;
      for (int i = 0; i < 4; ++i) ++edges[{std::min(k[i], k[(i + 1) % 4]), std::max(k[i], k[(i + 1) % 4])}];
    }
  for (const auto& [e, n] : edges) s.open_edges += n != 2;
  return s;
}

/// n^3 grid of unit cells, interior nodes jittered by +-_jitter (seeded).
void grid(int _n, double _jitter, unsigned _seed, std::vector<Vec3>& _p, Hexes& _h) {
  std::mt19937 rng(_seed);
  std::uniform_real_distribution<double> u(-_jitter, _jitter);
  auto id = [&](int i, int j, int k) { return (k * (_n + 1) + j) * (_n + 1) + i; };
  for (int k = 0; k <= _n; ++k)
    for (int j = 0; j <= _n; ++j)
      for (int i = 0; i <= _n; ++i) {
        Vec3 p(i, j, k);
        if (i > 0 && i < _n && j > 0 && j < _n && k > 0 && k < _n) p += Vec3(u(rng), u(rng), u(rng));
        _p.push_back(p);
      }
  for (int k = 0; k < _n; ++k)
    for (int j = 0; j < _n; ++j)
      for (int i = 0; i < _n; ++i)
        _h.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k), id(i, j, k + 1), id(i + 1, j, k + 1),
                      id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)});
}

}  // namespace

TEST_CASE("refinement: each template fills the unit cube exactly, conforms inside and keeps its quality") {
  struct Expect { const hexcut::detail::RefTemplate* t; std::size_t hexes, boundary; double sj; };
  // boundary quads: edge 2 x 4 (the two 1-to-3 faces) + 4 whole; face 9 + 4 x 4 + 1; full 6 x 9
  for (const Expect& e : {Expect{&hexcut::detail::template_edge(), 5, 12, 0.577}, Expect{&hexcut::detail::template_face(), 13, 26, 0.5},
                          Expect{&hexcut::detail::template_full(), 27, 54, 1.0}}) {
    std::vector<Vec3> p;
    for (const auto& q : e.t->nodes) p.emplace_back(q[0] / 12.0, q[1] / 12.0, q[2] / 12.0);
    const Shape s = shape(p, e.t->hexes);
    CHECK(e.t->hexes.size() == e.hexes);
    CHECK(s.volume == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(s.boundary_quads == e.boundary);
    CHECK(s.overfull == 0);
    CHECK(s.open_edges == 0);
    CHECK(s.min_sj == doctest::Approx(e.sj).epsilon(2e-3));
  }
}

TEST_CASE("refinement: a ball of marks in a jittered grid refines conformingly, keeps the volume and the boundary") {
  std::vector<Vec3> p;
  Hexes h;
  grid(8, 0.15, 3, p, h);
  std::vector<unsigned char> marked(p.size(), 0);
  for (std::size_t v = 0; v < p.size(); ++v) marked[v] = (p[v] - Vec3(3.3, 4.1, 4.5)).norm() < 2.2;
  hexcut::close_marks(h, marked);
  for (const auto& c : h) CHECK(hexcut::detail::refine_config(c, marked).first >= 0);
  const hexcut::RefinedMesh r = hexcut::refine_marked(p, h, marked);
  const Shape before = shape(p, h), after = shape(r.points, r.hexes);
  CHECK(r.refined_hexes == 142);
  CHECK(r.hexes.size() == 2400);
  CHECK(after.volume == doctest::Approx(before.volume).epsilon(1e-12));
  CHECK(after.boundary_quads == 6 * 64);  // the ball stays inside: the boundary is untouched
  CHECK(after.overfull == 0);
  CHECK(after.open_edges == 0);
  CHECK(after.min_sj > 0.25);
  // input nodes keep their places and indices; new nodes are their sources' exact blend
  for (std::size_t v = 0; v < p.size(); ++v) CHECK(r.points[v] == p[v]);
  REQUIRE(r.sources.size() == r.points.size() - p.size());
  for (std::size_t i = 0; i < r.sources.size(); ++i) {
    Vec3 s = Vec3::Zero();
    int w = 0;
    for (const auto& [v, k] : r.sources[i]) { s += (k / 1728.0) * p[v]; w += k; }
    CHECK(w == 1728);
    CHECK((s - r.points[p.size() + i]).norm() < 1e-12);
  }
}

TEST_CASE("refinement: random marks (fixed seeds) always close to a conforming, exact-volume mesh") {
  for (unsigned seed = 1; seed <= 12; ++seed) {
    std::vector<Vec3> p;
    Hexes h;
    grid(5, 0.1, seed, p, h);
    std::mt19937 rng(seed * 7919u);
    std::vector<unsigned char> marked(p.size(), 0);
    for (auto& m : marked) m = rng() % 9 == 0;  // scattered single nodes, edges, faces
    hexcut::close_marks(h, marked);
    const hexcut::RefinedMesh r = hexcut::refine_marked(p, h, marked);
    const Shape before = shape(p, h), after = shape(r.points, r.hexes);
    INFO("seed " << seed);
    CHECK(after.volume == doctest::Approx(before.volume).epsilon(1e-12));
    CHECK(after.overfull == 0);
    CHECK(after.open_edges == 0);
    CHECK(after.min_sj > 0.2);
    // a boundary face is whole, a 1-to-3 transition (4 quads) or 3 x 3 (9)
    CHECK(after.boundary_quads >= before.boundary_quads);
    // each child face on the boundary names the parent face it lies on
    for (std::size_t k = 0; k < r.hexes.size(); ++k)
      for (int f = 0; f < 6; ++f)
        if (r.parent_face[k][f] >= 0) {
          const auto& pf = hexcut::detail::ref_faces()[r.parent_face[k][f]];
          const auto& par = h[r.parent[k]];
          // the child face's nodes all blend only the parent face's corners
          for (int c : hexcut::detail::ref_faces()[f]) {
            const int v = r.hexes[k][c];
            if (v < int(p.size())) { CHECK(std::count(pf.begin(), pf.end(), int(std::find(par.begin(), par.end(), v) - par.begin())) == 1); continue; }
            for (const auto& [src, w] : r.sources[v - p.size()]) {
              const int local = int(std::find(par.begin(), par.end(), src) - par.begin());
              CHECK(std::count(pf.begin(), pf.end(), local) == 1);
            }
          }
        }
  }
}
