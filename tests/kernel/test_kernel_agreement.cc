// EigenKernelT (no CGAL) against CgalKernelT (exact predicates) on many random, fixed-seed
// queries, over the fixture tools and the shared case tools: side/inside, closest (plain, with
// hints, on patches), within, segment_hits, do_intersect_segment, triangle_intersection /
// triangle_hits (with coplanar counts), do_intersect_triangle, do_intersect_box and
// self_intersection must agree. Random queries plus lattice-aligned ones (which meet the
// box-like tools exactly in edges, vertices and face planes). Also times closest() and side().
#include <doctest/doctest.h>

#include <hexcut/Kernel/Cgal/CgalKernelT.hh>
#include <hexcut/Kernel/Eigen/EigenKernelT.hh>
#include <hexcut/Tool/FeatureGraph.hh>
#include <hexcut/Tool/ReadTool.hh>
#include <hexcut/Tool/ToolGenerators.hh>

#include "../own_cases.hh"
#include "../tool_fixtures.hh"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <dirent.h>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

using namespace hexcut;
using namespace hexcut_test;

namespace {

/// Are all vertex coordinates multiples of 1/1024 (then the lattice queries meet the tool
/// exactly where they meet it, and both kernels must agree on them too)?
bool is_dyadic(const ToolMesh& _m) {
  for (auto v : _m.vertices())
    for (int k = 0; k < 3; ++k) {
      const double x = _m.point(v)[k] * 1024.0;
      if (x != std::round(x)) return false;
    }
  return true;
}

struct KernelPair {
  std::string name;
  ToolMesh mesh;
  std::unique_ptr<CgalKernel> cgal;
  std::unique_ptr<EigenKernel> eigen;
  FeatureGraph features;
  double diag = 0;
  bool dyadic = false;
};

/// Every tool, both kernels built once (patches set on both).
std::vector<KernelPair>& tools() {
  static std::vector<KernelPair> all = [] {
    std::vector<std::pair<std::string, ToolMesh>> named;
    named.emplace_back("cube", to_mesh(make_cube()));
    named.emplace_back("box", make_box_tool(Vec3(-0.25, 0.125, 0.5), Vec3(0.75, 0.625, 1.5)));
    named.emplace_back("icosphere", to_mesh(make_sphere(3, 1.0, Vec3(0.25, -0.5, 2.0))));
    named.emplace_back("uv sphere", make_sphere_tool(Vec3(0.1, 0.2, 0.3), 0.7, 48, 25));
    named.emplace_back("prism 12", to_mesh(make_prism(12, 1.0, 0.5)));
    named.emplace_back("cylinder", make_cylinder_tool(0.5, 0.5, 0.3, 0.0, 1.0, 48));
    named.emplace_back("torus", to_mesh(make_torus(1.0, 0.3, 32, 16, Vec3(0.1, 0, 0))));
    named.emplace_back("revolved", to_mesh(make_revolved({{0, -1}, {0.5, -0.8}, {0.7, 0}, {0.4, 0.5}, {0, 1}}, 24)));
    named.emplace_back("stadium prism", to_mesh(make_outline_prism(stadium_outline(0.3, 0.8), 0.4)));
    Vec3 mid;
    const auto two = two_disc_outline(Vec3(0, 0, 0), 0.5, Vec3(0.6, 0, 0), 0.4, 32, &mid);
    named.emplace_back("two discs prism", to_mesh(make_outline_prism(two, 0.5, &mid)));
    named.emplace_back("teardrop prism", to_mesh(make_outline_prism(teardrop_outline(Vec3(0, 0, 0), 0.4, 1.0), 0.3)));
    named.emplace_back("rounded rectangle prism", to_mesh(make_outline_prism(rounded_rectangle_outline(2, 1, 0.25), 0.5)));
    for (const auto& oc : hexcut_test::own_cases()) named.emplace_back("case " + oc.name, to_mesh(oc.tool));
    std::vector<KernelPair> out;
    for (auto& nm : named) {
      KernelPair k;
      k.name = nm.first;
      k.mesh = nm.second;
      k.cgal = std::make_unique<CgalKernel>(k.mesh);
      k.eigen = std::make_unique<EigenKernel>(k.mesh);
      k.features = build_feature_graph(k.mesh);
      k.cgal->set_patches(k.features.face_patch, k.features.n_patches);
      k.eigen->set_patches(k.features.face_patch, k.features.n_patches);
      k.diag = (k.cgal->bbox_max() - k.cgal->bbox_min()).norm();
      k.dyadic = is_dyadic(k.mesh);
      out.push_back(std::move(k));
    }
    return out;
  }();
  return all;
}

/// Random points in the tool's box grown by 10%, and lattice points: coordinates lo + k/8 (hi -
/// lo) of the tool's own box, k in -1..9, exact when the box is dyadic (the box-like tools have
/// their faces, edges and vertices on them; other tools meet them by accident, if at all).
struct Sampler {
  std::mt19937 rng;
  Vec3 lo, hi, tlo, text;
  Sampler(const KernelPair& _k, unsigned _seed) : rng(_seed) {
    tlo = _k.cgal->bbox_min();
    text = _k.cgal->bbox_max() - tlo;
    lo = tlo - 0.1 * text;
    hi = _k.cgal->bbox_max() + 0.1 * text;
  }
  double u() { return std::uniform_real_distribution<double>(0, 1)(rng); }
  Vec3 point() { return lo + Vec3(u(), u(), u()).cwiseProduct(hi - lo); }
  Vec3 lattice() {
    std::uniform_int_distribution<int> I(-1, 9);
    return tlo + Vec3(I(rng), I(rng), I(rng)).cwiseProduct(text) / 8.0;
  }
};

/// Lattice mismatches allowed on a tool that is not dyadic: rounding-level near-degeneracies
/// (a vertex 1 ulp off a lattice plane) are decided exactly by CGAL and as "touching" here.
constexpr double lattice_slack = 0.02;

bool same_point(const Vec3& _a, const Vec3& _b, double _tol) { return (_a - _b).norm() <= _tol; }

/// Do the two segment sets agree (each segment of one matched by one of the other, either way round)?
/// Segments shorter than the tolerance are left out on both sides: they come from rounding-level
/// near-degeneracies (a tool vertex within rounding of the query plane), where CGAL's exact
/// construction of the rounded input gives a sliver of length ~1e-16 and EigenKernelT a point.
template <class HitA, class HitB>
bool same_segments(const std::vector<HitA>& _a0, const std::vector<HitB>& _b0, double _tol) {
  auto longer = [&](const auto& _v) {
    std::remove_const_t<std::remove_reference_t<decltype(_v)>> out;
    for (const auto& s : _v)
      if ((s.a - s.b).norm() > _tol) out.push_back(s);
    return out;
  };
  const auto _a = longer(_a0);
  const auto _b = longer(_b0);
  if (_a.size() != _b.size()) return false;
  std::vector<bool> used(_b.size(), false);
  for (const auto& s : _a) {
    bool found = false;
    for (std::size_t j = 0; j < _b.size() && !found; ++j) {
      if (used[j] || s.face != _b[j].face) continue;
      if ((same_point(s.a, _b[j].a, _tol) && same_point(s.b, _b[j].b, _tol)) ||
          (same_point(s.a, _b[j].b, _tol) && same_point(s.b, _b[j].a, _tol))) {
        used[j] = true;
        found = true;
      }
    }
    if (!found) return false;
  }
  return true;
}

/// The first few disagreeing queries of a tool, for the log.
struct Notes {
  std::string name;
  int n = 0;
  void add(const std::string& _what, std::initializer_list<Vec3> _pts) {
    if (++n > 4) return;
    std::ostringstream s;
    s.precision(17);
    s << name << ": " << _what << " differs at";
    for (const Vec3& p : _pts) s << " (" << p[0] << ", " << p[1] << ", " << p[2] << ")";
    MESSAGE(s.str());
  }
};

double ms_since(std::chrono::steady_clock::time_point _t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - _t0).count();
}

} // namespace

TEST_CASE("kernel agreement: side, inside, closest, hints, patches, within") {
  long n_side = 0, n_closest = 0, n_patch = 0, n_within = 0;
  double worst_rel = 0;
  for (auto& k : tools()) {
    CAPTURE(k.name);
    Notes notes{k.name};
    Sampler s(k, 1234);
    int bad_side = 0, bad_closest = 0, bad_hint = 0, bad_patch = 0, bad_within = 0, bad_lattice = 0;
    auto prev_e = k.eigen->closest(k.cgal->bbox_min());
    auto prev_c = k.cgal->closest(k.cgal->bbox_min());
    const int n = k.mesh.n_faces() > 50000 ? 800 : 2000;
    for (int i = 0; i < n; ++i) {
      const Vec3 p = s.point();
      const auto cc = k.cgal->closest(p);
      const auto ce = k.eigen->closest(p);
      const double dc = std::sqrt(cc.sq_dist), de = std::sqrt(ce.sq_dist);
      const double rel = std::abs(dc - de) / std::max(dc, 1e-300);
      worst_rel = std::max(worst_rel, rel);
      bad_closest += !(rel <= 1e-9);
      bad_closest += !(std::abs((ce.point - p).norm() - de) <= 1e-12 * k.diag);
      ++n_closest;
      // with a hint (the previous, unrelated answer of the same kernel)
      const auto he = k.eigen->closest(p, prev_e);
      const auto hc = k.cgal->closest(p, prev_c);
      bad_hint += !(std::abs(std::sqrt(he.sq_dist) - std::sqrt(hc.sq_dist)) <= 1e-9 * std::max(dc, 1e-300));
      prev_e = ce;
      prev_c = cc;
      if (dc > 1e-9 * k.diag) {
        bad_side += k.eigen->side(p) != k.cgal->side(p);
        bad_side += k.eigen->inside(p) != k.cgal->inside(p);
        ++n_side;
      }
      // on a random patch, and on the answer's own patch with it as the hint
      const int patch = int(s.u() * k.features.n_patches) % std::max(1, k.features.n_patches);
      const auto pc = k.cgal->closest_on_patch(p, patch);
      const auto pe = k.eigen->closest_on_patch(p, patch);
      bad_patch += !(std::abs(std::sqrt(pc.sq_dist) - std::sqrt(pe.sq_dist)) <= 1e-9 * std::sqrt(pc.sq_dist));
      const int own = k.features.face_patch[std::size_t(cc.face)];
      const auto oc = k.cgal->closest_on_patch(p, own, cc);
      const auto oe = k.eigen->closest_on_patch(p, own, ce);
      bad_patch += !(std::abs(std::sqrt(oc.sq_dist) - std::sqrt(oe.sq_dist)) <= 1e-9 * std::max(dc, 1e-300));
      ++n_patch;
      // within, away from the threshold
      const double r = s.u() * 0.3 * k.diag;
      if (std::abs(dc - r) > 1e-9 * k.diag) {
        bad_within += k.eigen->within(p, r) != k.cgal->within(p, r);
        ++n_within;
      }
    }
    // lattice points: on the box-like tools they lie on faces, edges, vertices and face planes;
    // both kernels must call the exactly-on ones 0 and agree on the rest
    for (int i = 0; i < 500; ++i) {
      const Vec3 p = s.lattice();
      const int sc = k.cgal->side(p), se = k.eigen->side(p);
      const double dc = std::sqrt(k.cgal->closest(p).sq_dist);
      if (sc != se && dc > k.eigen->tolerance()) {
        ++bad_lattice;
        notes.add("side " + std::to_string(sc) + " / " + std::to_string(se), {p});
      }
    }
    MESSAGE(k.name << ": " << k.mesh.n_faces() << " faces; mismatches: side " << bad_side << ", closest "
                   << bad_closest << ", hint " << bad_hint << ", patch " << bad_patch << ", within " << bad_within
                   << ", lattice side " << bad_lattice);
    CHECK(bad_side == 0);
    CHECK(bad_closest == 0);
    CHECK(bad_hint == 0);
    CHECK(bad_patch == 0);
    CHECK(bad_within == 0);
    if (k.dyadic) CHECK(bad_lattice == 0);
    else CHECK(bad_lattice <= lattice_slack * 500);
  }
  MESSAGE("compared " << n_side << " sides, " << n_closest << " closest (worst relative distance difference "
                      << worst_rel << "), " << n_patch << " patch queries, " << n_within << " within");
  CHECK(n_side > 10000);
}

TEST_CASE("kernel agreement: segment hits") {
  long n_seg = 0, n_hits = 0, n_lattice = 0, n_lattice_hits = 0;
  double worst_t = 0, worst_p = 0;
  for (auto& k : tools()) {
    CAPTURE(k.name);
    Notes notes{k.name};
    Sampler s(k, 99);
    int bad[2] = {0, 0};  // random, lattice
    const int n = k.mesh.n_faces() > 50000 ? 400 : 1000;
    auto compare = [&](const Vec3& _a, const Vec3& _b, int _lat) {
      const auto hc = k.cgal->segment_hits(_a, _b);
      const auto he = k.eigen->segment_hits(_a, _b);
      (_lat ? n_lattice_hits : n_hits) += long(hc.size());
      bool ok = hc.size() == he.size();
      for (std::size_t j = 0; ok && j < hc.size(); ++j) {
        if (!_lat) {
          worst_t = std::max(worst_t, std::abs(hc[j].t - he[j].t));
          worst_p = std::max(worst_p, (hc[j].point - he[j].point).norm() / k.diag);
        }
        ok = std::abs(hc[j].t - he[j].t) <= 1e-9 && same_point(hc[j].point, he[j].point, 1e-9 * k.diag);
      }
      if (!ok) notes.add("segment_hits (" + std::to_string(hc.size()) + " / " + std::to_string(he.size()) + ")", {_a, _b});
      const bool dc = k.cgal->do_intersect_segment(_a, _b), de = k.eigen->do_intersect_segment(_a, _b);
      if (dc != de) notes.add("do_intersect_segment", {_a, _b});
      bad[_lat] += !ok + (dc != de);
    };
    for (int i = 0; i < n; ++i) {
      const Vec3 a = s.point();
      // long segments across the tool, and short ones near it
      const Vec3 b = i % 2 ? s.point() : Vec3(a + 0.1 * k.diag * (Vec3(s.u(), s.u(), s.u()) - Vec3::Constant(0.5)));
      compare(a, b, 0);
      ++n_seg;
    }
    // lattice segments, axis-aligned and not: along faces, through edges and vertices
    for (int i = 0; i < 300; ++i) {
      const Vec3 a = s.lattice();
      Vec3 b = s.lattice();
      if (i % 2) {
        b = a;
        b[i % 3] = s.lattice()[i % 3];  // axis-aligned
      }
      if (a == b) continue;
      compare(a, b, 1);
      ++n_lattice;
    }
    MESSAGE(k.name << std::string(k.dyadic ? " (dyadic)" : "") << ": segment mismatches: random " << bad[0] << ", lattice " << bad[1]);
    CHECK(bad[0] == 0);
    if (k.dyadic) CHECK(bad[1] == 0);
    else CHECK(bad[1] <= lattice_slack * 300);
  }
  MESSAGE("compared " << n_seg << " random segments (" << n_hits << " hits), " << n_lattice << " lattice segments ("
                      << n_lattice_hits << " hits); random: worst |dt| " << worst_t << ", worst |dp|/diag " << worst_p);
  CHECK(n_hits > 1000);
}

TEST_CASE("kernel agreement: triangles and boxes") {
  long n_tri = 0, n_segs = 0, n_cop = 0, n_lat_segs = 0, n_lat_cop = 0, n_box = 0, n_box_hit = 0;
  for (auto& k : tools()) {
    CAPTURE(k.name);
    Notes notes{k.name};
    Sampler s(k, 7);
    int bad[2] = {0, 0}, bad_box[2] = {0, 0};  // random, lattice
    const int n = k.mesh.n_faces() > 50000 ? 300 : 800;
    auto compare = [&](const Vec3& _a, const Vec3& _b, const Vec3& _c, int _lat) {
      std::size_t cc = 0, ce = 0;
      const auto hc = k.cgal->triangle_hits(_a, _b, _c, &cc);
      const auto he = k.eigen->triangle_hits(_a, _b, _c, &ce);
      (_lat ? n_lat_segs : n_segs) += long(hc.size());
      (_lat ? n_lat_cop : n_cop) += long(cc);
      const bool same = same_segments(hc, he, 1e-9 * k.diag);
      if (!same) notes.add("triangle_hits", {_a, _b, _c});
      if (cc != ce) notes.add("coplanar count " + std::to_string(cc) + " / " + std::to_string(ce), {_a, _b, _c});
      // triangle_intersection is triangle_hits without the faces
      const auto pe = k.eigen->triangle_intersection(_a, _b, _c);
      const bool same_p = pe.size() == he.size();
      const bool dc = k.cgal->do_intersect_triangle(_a, _b, _c), de = k.eigen->do_intersect_triangle(_a, _b, _c);
      if (dc != de) notes.add("do_intersect_triangle", {_a, _b, _c});
      bad[_lat] += !same + (cc != ce) + !same_p + (dc != de);
    };
    auto compare_box = [&](const Vec3& _lo, const Vec3& _hi, int _lat) {
      const bool bc = k.cgal->do_intersect_box(_lo, _hi), be = k.eigen->do_intersect_box(_lo, _hi);
      if (bc != be) notes.add("do_intersect_box", {_lo, _hi});
      bad_box[_lat] += bc != be;
      if (!_lat) n_box_hit += bc;
    };
    for (int i = 0; i < n; ++i) {
      const Vec3 c = s.point();
      const double sz = (0.05 + 0.5 * s.u()) * k.diag;
      auto off = [&] { return Vec3(c + sz * (Vec3(s.u(), s.u(), s.u()) - Vec3::Constant(0.5))); };
      compare(off(), off(), off(), 0);
      ++n_tri;
      // a box round a random point
      const Vec3 h = (0.01 + 0.2 * s.u()) * k.diag * Vec3(s.u(), s.u(), s.u());
      compare_box(c - h, c + h, 0);
      ++n_box;
    }
    // lattice triangles (often in a face plane: coplanar overlaps, shared edge pieces) and boxes
    for (int i = 0; i < 300; ++i) {
      Vec3 a = s.lattice(), b = s.lattice(), c = s.lattice();
      if (i % 2) {
        b[i % 3] = a[i % 3];  // in a lattice plane
        c[i % 3] = a[i % 3];
      }
      compare(a, b, c, 1);
      Vec3 lo = s.lattice(), hi = s.lattice();
      for (int d = 0; d < 3; ++d)
        if (lo[d] > hi[d]) std::swap(lo[d], hi[d]);
      compare_box(lo, hi, 1);
    }
    MESSAGE(k.name << std::string(k.dyadic ? " (dyadic)" : "") << ": triangle mismatches: random " << bad[0] << ", lattice "
                   << bad[1] << "; box mismatches: random " << bad_box[0] << ", lattice " << bad_box[1]);
    CHECK(bad[0] == 0);
    CHECK(bad_box[0] == 0);
    if (k.dyadic) {
      CHECK(bad[1] == 0);
      CHECK(bad_box[1] == 0);
    } else {
      CHECK(bad[1] <= lattice_slack * 300);
      CHECK(bad_box[1] <= lattice_slack * 300);
    }
  }
  MESSAGE("compared " << n_tri << " random triangles (" << n_segs << " segments, " << n_cop << " coplanar), lattice "
                      << "triangles (" << n_lat_segs << " segments, " << n_lat_cop << " coplanar), " << n_box
                      << " random boxes (" << n_box_hit << " meeting)");
  CHECK(n_segs > 1000);
  CHECK(n_lat_cop > 0);
}

TEST_CASE("kernel agreement: special cases on the cube") {
  const ToolMesh m = to_mesh(make_cube());
  CgalKernel c(m);
  EigenKernel e(m);
  const double tol = 1e-12;
  // a segment in the top face's plane; along an edge
  for (const auto& ab : {std::make_pair(Vec3(-1, 0.5, 1), Vec3(2, 0.5, 1)), std::make_pair(Vec3(-1, 1, 1), Vec3(2, 1, 1)),
                         std::make_pair(Vec3(-1, 1, 0.5), Vec3(1, -1, 0.5)), std::make_pair(Vec3(0.25, 0.25, 1), Vec3(0.75, 0.75, 1))}) {
    CAPTURE(ab.first.transpose());
    const auto hc = c.segment_hits(ab.first, ab.second);
    const auto he = e.segment_hits(ab.first, ab.second);
    REQUIRE(hc.size() == he.size());
    for (std::size_t j = 0; j < hc.size(); ++j) {
      CHECK(same_point(hc[j].point, he[j].point, tol));
      CHECK(hc[j].face == he[j].face);
    }
  }
  // coplanar triangles: overlapping, sharing an edge piece, inside one face triangle
  const Vec3 tris[][3] = {{Vec3(-1, -1, 1), Vec3(3, -1, 1), Vec3(-1, 3, 1)},
                          {Vec3(1, 1, 0.2), Vec3(1, 2, 0.5), Vec3(1, 1, 0.8)},
                          {Vec3(0.6, 0.1, 1), Vec3(0.9, 0.1, 1), Vec3(0.9, 0.3, 1)},
                          {Vec3(1, 1, 1), Vec3(2, 2, 1.5), Vec3(2, 1.5, 2)},
                          {Vec3(0.5, 0.5, 0.5), Vec3(1.5, 0.5, 0.5), Vec3(0.5, 0.5, 1.5)}};
  for (const auto& t : tris) {
    CAPTURE(t[0].transpose());
    std::size_t cc = 0, ce = 0;
    const auto hc = c.triangle_hits(t[0], t[1], t[2], &cc);
    const auto he = e.triangle_hits(t[0], t[1], t[2], &ce);
    CHECK(cc == ce);
    CHECK(same_segments(hc, he, tol));
    CHECK(c.do_intersect_triangle(t[0], t[1], t[2]) == e.do_intersect_triangle(t[0], t[1], t[2]));
  }
}

TEST_CASE("kernel agreement: self-intersection") {
  std::vector<std::pair<std::string, ToolMesh>> bad;
  Soup two = make_cube(Vec3(0, 0, 0), Vec3(1, 1, 1));
  two.append(make_cube(Vec3(0.5, 0.25, 0.25), Vec3(1.5, 1.25, 1.25)));
  bad.emplace_back("two cubes", to_mesh(two));
  Soup touch = make_cube(Vec3(0, 0, 0), Vec3(1, 1, 1));
  touch.append(make_cube(Vec3(1, 0.25, 0.25), Vec3(2, 0.75, 0.75)));
  bad.emplace_back("touching cubes", to_mesh(touch));
  Soup fold = make_prism(8, 1.0, 1.0);
  fold.v[0] = Vec3(-1.5, 0.05, 0.45);  // through the far wall, off its edges
  bad.emplace_back("fold", to_mesh(fold));
  Soup spheres = make_sphere(2, 1.0);
  spheres.append(make_sphere(2, 1.0, Vec3(1.5, 0.1, 0.2)));
  bad.emplace_back("two spheres", to_mesh(spheres));
  for (const auto& b : bad) {
    CAPTURE(b.first);
    const auto mc = CgalKernel::self_intersection(b.second), me = EigenKernel::self_intersection(b.second);
    REQUIRE(mc);
    REQUIRE(me);
    MESSAGE(b.first << ": cgal \"" << *mc << "\", eigen \"" << *me << "\"");
    // the same count and the same first pair
    CHECK(mc->substr(0, mc->find(" at (")) == me->substr(0, me->find(" at (")));
  }
  for (auto& k : tools()) {
    CAPTURE(k.name);
    CHECK(!EigenKernel::self_intersection(k.mesh) == !CgalKernel::self_intersection(k.mesh));
  }
}

TEST_CASE("kernel agreement: speed of closest and side") {
  for (auto& k : tools()) {
    if (k.mesh.n_faces() < 5000) continue;
    Sampler s(k, 5);
    std::vector<Vec3> pts(20000);
    for (auto& p : pts) p = s.point();
    double sink = 0;
    auto t0 = std::chrono::steady_clock::now();
    for (const auto& p : pts) sink += k.cgal->closest(p).sq_dist;
    const double tc = ms_since(t0);
    t0 = std::chrono::steady_clock::now();
    for (const auto& p : pts) sink -= k.eigen->closest(p).sq_dist;
    const double te = ms_since(t0);
    // hinted: a node that moved a little since its last answer
    std::vector<CgalKernel::Closest> hc;
    std::vector<EigenKernel::Closest> he;
    for (const auto& p : pts) {
      hc.push_back(k.cgal->closest(p));
      he.push_back(k.eigen->closest(p));
    }
    const Vec3 nudge = 1e-3 * k.diag * Vec3(0.3, -0.2, 0.1);
    t0 = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < pts.size(); ++i) sink += k.cgal->closest(pts[i] + nudge, hc[i]).sq_dist;
    const double thc = ms_since(t0);
    t0 = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < pts.size(); ++i) sink -= k.eigen->closest(pts[i] + nudge, he[i]).sq_dist;
    const double the = ms_since(t0);
    int sides = 0;
    t0 = std::chrono::steady_clock::now();
    for (const auto& p : pts) sides += k.cgal->side(p);
    const double sc = ms_since(t0);
    t0 = std::chrono::steady_clock::now();
    for (const auto& p : pts) sides -= k.eigen->side(p);
    const double se = ms_since(t0);
    MESSAGE(k.name << " (" << k.mesh.n_faces() << " faces), 20000 queries, ms cgal / eigen: closest " << tc << " / "
                   << te << ", hinted closest " << thc << " / " << the << ", side " << sc << " / " << se
                   << " (checksums " << sink << ", " << sides << ")");
    CHECK(std::abs(sink) < 1e-6 * k.diag * k.diag);
  }
}
