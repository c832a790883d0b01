// The two intersection kernels side by side (issue 11): CgalKernelT (exact predicates, CGAL's
// AABB tree) and EigenKernelT (its own BVH, double predicates with error bounds), on the same
// tool (a 128-sided cylinder, 512 triangles, and a UV sphere of 96 x 49, about 9000) and the same fixed-seed queries:
// closest point, inside test, segment hits. Then the whole cut of a plate with a through hole
// under DefaultCutTraits and EigenCutTraits. Read the ratios off one run (cgal / eigen).
#include <benchmark/benchmark.h>
#include <hexcut/Core/Generators.hh>
#include <hexcut/Core/HexMeshIO.hh>
#include <hexcut/Kernel/Cgal/DefaultCutTraits.hh>
#include <hexcut/Kernel/Eigen/EigenCutTraits.hh>
#include <hexcut/Tool/ToolGenerators.hh>

#include <random>
#include <vector>

namespace {

hexcut::ToolMesh tool_of(int _which) {
  return _which == 0 ? hexcut::make_cylinder_tool(0.51, 0.48, 0.2, -0.2, 0.7, 128)
                     : hexcut::make_sphere_tool(hexcut::Vec3(0.5, 0.5, 0.5), 0.3, 96, 49);
}
std::vector<hexcut::Vec3> queries(std::size_t _n) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.1, 1.1);
  std::vector<hexcut::Vec3> q(_n);
  for (auto& p : q) p = hexcut::Vec3(u(rng), u(rng), u(rng));
  return q;
}

template <class Kernel>
void BM_Closest(benchmark::State& _s) {
  const hexcut::ToolMesh tool = tool_of(int(_s.range(0)));
  const Kernel k(tool);
  const auto q = queries(10000);
  for (auto _ : _s)
    for (const auto& p : q) benchmark::DoNotOptimize(k.closest(p).sq_dist);
  _s.SetItemsProcessed(std::int64_t(_s.iterations()) * std::int64_t(q.size()));
}
template <class Kernel>
void BM_Inside(benchmark::State& _s) {
  const hexcut::ToolMesh tool = tool_of(int(_s.range(0)));
  const Kernel k(tool);
  const auto q = queries(10000);
  for (auto _ : _s)
    for (const auto& p : q) benchmark::DoNotOptimize(k.inside(p));
  _s.SetItemsProcessed(std::int64_t(_s.iterations()) * std::int64_t(q.size()));
}
template <class Kernel>
void BM_SegmentHits(benchmark::State& _s) {
  const hexcut::ToolMesh tool = tool_of(int(_s.range(0)));
  const Kernel k(tool);
  const auto q = queries(10000);
  for (auto _ : _s)
    for (std::size_t i = 1; i < q.size(); ++i) benchmark::DoNotOptimize(k.segment_hits(q[i - 1], q[i]).size());
  _s.SetItemsProcessed(std::int64_t(_s.iterations()) * std::int64_t(q.size() - 1));
}
template <class Traits>
void BM_CutThroughHole(benchmark::State& _s) {
  const int n = int(_s.range(0));
  const hexcut::MeshData data = hexcut::make_grid(2 * n, 2 * n, n, hexcut::Vec3(0, 0, 0), hexcut::Vec3(1, 1, 0.5));
  const hexcut::ToolMesh tool = tool_of(0);
  hexcut::CutReport last;
  for (auto _ : _s) {
    _s.PauseTiming();
    hexcut::HexMesh m = hexcut::to_mesh(data);
    hexcut::HexCutterT<hexcut::HexMesh, Traits> cutter;
    _s.ResumeTiming();
    last = cutter.cut(m, tool);
    benchmark::DoNotOptimize(m.n_cells());
  }
  _s.counters["hexes"] = double(data.hexes.size());
  _s.counters["sj_min"] = last.quality.min;
  _s.counters["hex_out"] = double(last.n_hex_out);
}

using Cgal = hexcut::CgalKernelT<hexcut::ToolMesh>;
using Eigen3 = hexcut::EigenKernelT<hexcut::ToolMesh>;
BENCHMARK_TEMPLATE(BM_Closest, Cgal)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_Closest, Eigen3)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_Inside, Cgal)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_Inside, Eigen3)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_SegmentHits, Cgal)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_SegmentHits, Eigen3)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_CutThroughHole, hexcut::DefaultCutTraits)->Arg(17)->Arg(37)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_TEMPLATE(BM_CutThroughHole, hexcut::EigenCutTraits)->Arg(17)->Arg(37)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
