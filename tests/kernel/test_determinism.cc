// The cut gives the same mesh whatever the number of threads. With HEXCUT_WITH_TBB the parallel
// loops (Core/Parallel.hh: node depth, far-node freezing, quality, validity, coloured smoothing)
// run on oneTBB; each case is cut under tbb::global_control max_allowed_parallelism k = 1, 2 and
// 4 (4 may oversubscribe the machine: that is the point, it changes how the ranges are split and
// stolen) and every output is compared bit for bit with the k = 1 one: cell and node counts,
// every cell's 8 node indices, every coordinate (doubles with ==), the report's quality (min,
// avg, std, histogram, worst hexes, validity) and the per-stage counts and qualities. A
// fingerprint of the mesh and of the NAGES is also taken at the start of every stage
// (CutOptions::on_stage), so a difference is pinned to the first stage whose output differs.
//
// At these sizes (~11k hexes) and the library's grain (1024 indices per task) only the quality
// loops are split across threads: node depth and far-node freezing run 256-node blocks (split
// from ~262k nodes on), and a smoothing colour holds a few hundred nodes. Every loop was also run
// out of tree with a grain of 1 (every index its own task, so all of them split): same bits.
//
// Without HEXCUT_WITH_TBB the library is serial: each case is cut once and checked for sanity.
#include <doctest/doctest.h>

#include <hexcut/Core/Generators.hh>
#include <hexcut/Tool/ToolGenerators.hh>
#include <hexcut/hexcut.hh>

#ifdef HEXCUT_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <chrono>
#include <cstdint>
#include <cstring>
#include <functional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using namespace hexcut;

namespace {

/// FNV-1a over raw bytes: bit-exact fingerprints of doubles and indices.
struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  void bytes(const void* _p, std::size_t _n) {
    const auto* c = static_cast<const unsigned char*>(_p);
    for (std::size_t i = 0; i < _n; ++i) { h ^= c[i]; h *= 1099511628211ull; }
  }
  void d(double _x) { bytes(&_x, sizeof _x); }
  void i(long long _x) { bytes(&_x, sizeof _x); }
  void v(const Vec3& _p) { d(_p.x()); d(_p.y()); d(_p.z()); }
};

std::uint64_t mesh_fingerprint(const HexMesh& _m) {
  Fnv f;
  f.i((long long)_m.n_vertices());
  f.i((long long)_m.n_cells());
  for (VertexHandle v : _m.vertices()) f.v(_m.point(v));
  for (CellHandle c : _m.cells())
    for (VertexHandle v : _m.cell_vertices(c)) f.i(v.idx());
  return f.h;
}

std::uint64_t nages_fingerprint(const Nages& _n) {
  Fnv f;
  f.i((long long)_n.points.size());
  for (const auto& p : _n.points) { f.v(p.p); f.i(int(p.kind)); f.i(p.mesh_curve); f.i(p.tool_vertex); }
  f.i((long long)_n.edges.size());
  for (const auto& e : _n.edges) {
    f.i(int(e.kind)); f.i(e.p0); f.i(e.p1); f.i(e.tool_patch); f.i(e.mesh_patch);
    f.d(e.spline_deviation);
    f.d(e.curve.length());
  }
  f.i((long long)_n.faces.size());
  for (const auto& x : _n.faces) f.i(x.tool_patch);
  return f.h;
}

void quality_fingerprint(Fnv& _f, const QualityStats& _q) {
  _f.i((long long)_q.count); _f.d(_q.avg); _f.d(_q.std); _f.d(_q.min); _f.d(_q.max);
  _f.i((long long)_q.below_0_2); _f.i((long long)_q.inverted);
}

/// Everything one run produced.
struct Run {
  std::size_t n_cells = 0, n_vertices = 0;
  std::vector<Vec3> points;
  std::vector<std::array<int, 8>> cells;
  CutReport report;
  /// (stage name, fingerprint of the mesh and NAGES when that stage started) in call order,
  /// then ("end", final mesh)
  std::vector<std::pair<std::string, std::uint64_t>> at_stage;
  double seconds = 0;
};

struct Case {
  const char* name;
  MeshData (*grid)();
  ToolMesh (*tool)();
};

// The benchmark geometries (benchmarks/bench_stages.cc) at ~11k hexes.
const Case cases[] = {
    {"plate with a through hole", [] { return make_grid(28, 28, 14, Vec3(0, 0, 0), Vec3(1, 1, 0.5)); },
     [] { return make_cylinder_tool(0.51, 0.48, 0.2, -0.2, 0.7, 128); }},
    {"block with a corner notch", [] { return make_grid(22, 22, 22); },
     [] { return make_box_tool(Vec3(0.63, 0.61, 0.58), Vec3(1.3, 1.3, 1.3)); }},
    {"plate with a spherical pocket", [] { return make_grid(28, 28, 14, Vec3(0, 0, 0), Vec3(1, 1, 0.5)); },
     [] { return make_sphere_tool(Vec3(0.5, 0.5, 0.5), 0.3, 128, 65); }},
};

Run run_case(const Case& _c) {
  Run r;
  HexMesh m = to_mesh(_c.grid());
  const ToolMesh tool = _c.tool();
  HexCutter<> cutter;
  cutter.options().on_stage = [&](const std::string& _stage) {
    Fnv f;
    f.i((long long)mesh_fingerprint(m));
    f.i((long long)nages_fingerprint(cutter.nages()));
    r.at_stage.emplace_back(_stage, f.h);
  };
  const auto t0 = std::chrono::steady_clock::now();
  r.report = cutter.cut(m, tool);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.at_stage.emplace_back("end", mesh_fingerprint(m));
  r.n_cells = m.n_cells();
  r.n_vertices = m.n_vertices();
  for (VertexHandle v : m.vertices()) r.points.push_back(m.point(v));
  for (CellHandle c : m.cells()) {
    std::array<int, 8> ids{};
    const auto& cv = m.cell_vertices(c);
    for (int k = 0; k < 8; ++k) ids[k] = cv[k].idx();
    r.cells.push_back(ids);
  }
  return r;
}

/// The stage's counts and quality, bit-exact (times and memory left out).
std::uint64_t stage_fingerprint(const StageReport& _s) {
  Fnv f;
  for (const auto& [k, v] : _s.counts) { f.bytes(k.data(), k.size()); f.d(v); }
  f.i(_s.has_quality);
  if (_s.has_quality) quality_fingerprint(f, _s.quality);
  return f.h;
}

std::string stage_text(const StageReport& _s) {
  std::ostringstream o;
  o.precision(17);
  for (const auto& [k, v] : _s.counts) o << " " << k << "=" << v;
  if (_s.has_quality) o << " sj(min " << _s.quality.min << " avg " << _s.quality.avg << " n " << _s.quality.count << ")";
  return o.str();
}

/// Bitwise equal statistics (quality_in was compared on min and avg only before; all fields now).
void check_same_stats(const QualityStats& _a, const QualityStats& _b) {
  CHECK(_a.min == _b.min);
  CHECK(_a.avg == _b.avg);
  CHECK(_a.std == _b.std);
  CHECK(_a.max == _b.max);
  CHECK(_a.inverted == _b.inverted);
}

/// CHECKs that `_b` (run with `_k` threads) equals `_a` (one thread) bit for bit.
void compare(const std::string& _case, const Run& _a, const Run& _b, int _k) {
  INFO(_case << ": 1 thread vs " << _k << " threads");

  // where the runs first part: stage i produced the fingerprint taken at the start of stage i + 1
  // (the last one at the end of the cut) and its report
  CHECK(_a.at_stage.size() == _b.at_stage.size());
  REQUIRE(_a.report.stages.size() == _b.report.stages.size());
  std::string first_diff;
  for (std::size_t i = 0; i < _a.report.stages.size(); ++i) {
    const StageReport &sa = _a.report.stages[i], &sb = _b.report.stages[i];
    INFO("stage '" << sa.name << "'");
    CHECK(sa.name == sb.name);
    const bool same_report = stage_fingerprint(sa) == stage_fingerprint(sb);
    bool same_output = true;
    if (i + 1 < _a.at_stage.size() && i + 1 < _b.at_stage.size()) {
      CHECK(_a.at_stage[i + 1].first == _b.at_stage[i + 1].first);
      same_output = _a.at_stage[i + 1].second == _b.at_stage[i + 1].second;
    }
    if (!same_report)
      MESSAGE(_case << ": stage '" << sa.name << "' report differs with " << _k << " threads:\n  1 thread :" << stage_text(sa)
                    << "\n  " << _k << " threads:" << stage_text(sb));
    if (!same_output) MESSAGE(_case << ": stage '" << sa.name << "' left a different mesh or NAGES with " << _k << " threads");
    if ((!same_report || !same_output) && first_diff.empty()) first_diff = sa.name;
    CHECK(same_report);
    CHECK(same_output);
  }
  if (!first_diff.empty()) MESSAGE(_case << ": with " << _k << " threads the first stage that differs is '" << first_diff << "'");

  // the output mesh
  CHECK(_a.n_cells == _b.n_cells);
  CHECK(_a.n_vertices == _b.n_vertices);
  REQUIRE(_a.cells.size() == _b.cells.size());
  REQUIRE(_a.points.size() == _b.points.size());
  std::size_t cells_differ = 0, points_differ = 0, first_cell = 0, first_point = 0;
  for (std::size_t c = 0; c < _a.cells.size(); ++c)
    if (_a.cells[c] != _b.cells[c] && cells_differ++ == 0) first_cell = c;
  for (std::size_t v = 0; v < _a.points.size(); ++v) {
    const Vec3 &p = _a.points[v], &q = _b.points[v];
    if (!(p.x() == q.x() && p.y() == q.y() && p.z() == q.z()) && points_differ++ == 0) first_point = v;
  }
  if (cells_differ) MESSAGE(_case << ": " << cells_differ << " cells differ, the first is " << first_cell);
  if (points_differ) {
    std::ostringstream o;
    o.precision(17);
    const Vec3 &p = _a.points[first_point], &q = _b.points[first_point];
    o << _case << ": " << points_differ << " points differ, the first is node " << first_point << ": (" << p.x() << ", "
      << p.y() << ", " << p.z() << ") vs (" << q.x() << ", " << q.y() << ", " << q.z() << ")";
    MESSAGE(o.str());
  }
  CHECK(cells_differ == 0);
  CHECK(points_differ == 0);

  // the report
  const CutReport &ra = _a.report, &rb = _b.report;
  CHECK(ra.n_hex_out == rb.n_hex_out);
  CHECK(ra.n_nodes_out == rb.n_nodes_out);
  CHECK(ra.h == rb.h);
  CHECK(ra.nages_gp == rb.nages_gp);
  CHECK(ra.nages_ip == rb.nages_ip);
  CHECK(ra.nages_ge == rb.nages_ge);
  CHECK(ra.nages_il == rb.nages_il);
  CHECK(ra.nages_f == rb.nages_f);
  check_same_stats(ra.quality, rb.quality);
  check_same_stats(ra.quality_in, rb.quality_in);
  CHECK(ra.histogram == rb.histogram);
  CHECK(ra.worst_cells == rb.worst_cells);
  CHECK(ra.worst_values == rb.worst_values);
  CHECK(ra.validity.checked == rb.validity.checked);
  CHECK(ra.validity.twisted == rb.validity.twisted);
  CHECK(ra.validity.undecided == rb.validity.undecided);
  CHECK(ra.validity.min_sampled == rb.validity.min_sampled);
}

void check_case(const Case& _c) {
#ifdef HEXCUT_WITH_TBB
  std::vector<Run> runs;
  for (int k : {1, 2, 4}) {
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism, std::size_t(k));
    REQUIRE(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism) == std::size_t(k));
    runs.push_back(run_case(_c));
    const Run& r = runs.back();
    MESSAGE(std::string(_c.name) << ", " << k << " thread(s): " << r.report.n_hex_in << " -> " << r.n_cells << " hexes, "
                    << r.n_vertices << " nodes, SJ min " << r.report.quality.min << " avg " << r.report.quality.avg
                    << ", cut " << r.seconds << " s");
  }
  REQUIRE(!runs[0].report.unchanged);
  compare(_c.name, runs[0], runs[1], 2);
  compare(_c.name, runs[0], runs[2], 4);
#else
  MESSAGE("HEXCUT_WITH_TBB is off: the cut is serial, " << std::string(_c.name) << " is cut once");
  Run r = run_case(_c);
  CHECK(!r.report.unchanged);
  CHECK(r.n_cells == r.report.n_hex_out);
  CHECK(r.report.quality.inverted == 0);
#endif
}

}  // namespace

TEST_CASE("determinism: plate with a through hole, 1/2/4 threads") { check_case(cases[0]); }
TEST_CASE("determinism: block with a corner notch, 1/2/4 threads") { check_case(cases[1]); }
TEST_CASE("determinism: plate with a spherical pocket, 1/2/4 threads") { check_case(cases[2]); }
