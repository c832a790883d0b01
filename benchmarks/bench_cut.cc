// The whole cut and its stages, on generated plates [0,1]^2 x [0,0.5] with a through hole
// (cylinder r 0.2, 128 sides) at about 20k, 200k, 1M and 2M hexes. Stage times are counters
// (seconds) taken from the cut report; the topology build of the input is timed separately
// so the ratio cut / (topology) can be read off one run.
#include <benchmark/benchmark.h>
#include <hexcut/Core/Generators.hh>
#include <hexcut/Core/HexMeshIO.hh>
#include <hexcut/Kernel/Cgal/DefaultCutTraits.hh>
#include <hexcut/Tool/ToolGenerators.hh>

namespace {

void BM_CutThroughHole(benchmark::State& _s) {
  const int n = int(_s.range(0));  // plate of 2n x 2n x n hexes
  const hexcut::MeshData data = hexcut::make_grid(2 * n, 2 * n, n, hexcut::Vec3(0, 0, 0), hexcut::Vec3(1, 1, 0.5));
  const hexcut::ToolMesh tool = hexcut::make_cylinder_tool(0.51, 0.48, 0.2, -0.2, 0.7, 128);
  hexcut::CutReport last;
  double topo = 0;
  for (auto _ : _s) {
    _s.PauseTiming();
    auto t0 = std::chrono::steady_clock::now();
    hexcut::HexMesh m = hexcut::to_mesh(data);
    topo = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    hexcut::HexCutter<> cutter;
    _s.ResumeTiming();
    last = cutter.cut(m, tool);
    benchmark::DoNotOptimize(m.n_cells());
  }
  _s.counters["hexes"] = double(data.hexes.size());
  _s.counters["to_mesh_s"] = topo;
  _s.counters["cut_s"] = last.seconds_total;
  _s.counters["cut_over_to_mesh"] = topo > 0 ? last.seconds_total / topo : 0;
  for (const auto& st : last.stages) _s.counters[st.name + "_s"] = st.seconds;
  _s.counters["sj_min"] = last.quality.min;
  _s.SetItemsProcessed(std::int64_t(_s.iterations()) * std::int64_t(data.hexes.size()));
}
BENCHMARK(BM_CutThroughHole)->Arg(17)->Arg(37)->Arg(63)->Arg(79)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
