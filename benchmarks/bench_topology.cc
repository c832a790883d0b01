// Topology build and garbage collection of HexMeshT on structured grids of ~10k, ~100k and 1M
// hexes (22^3, 47^3, 100^3). items/s = hexes per second.
#include <hexcut/Core/Generators.hh>
#include <hexcut/Core/HexMeshIO.hh>

#include <benchmark/benchmark.h>

#include <map>

namespace {

const hexcut::MeshData& grid(int _n) {
  static std::map<int, hexcut::MeshData> cache;
  auto it = cache.find(_n);
  if (it == cache.end()) it = cache.emplace(_n, hexcut::make_grid(_n, _n, _n)).first;
  return it->second;
}

void args(benchmark::internal::Benchmark* _b) {
  _b->ArgName("n")->Arg(22)->Arg(47)->Arg(100)->Unit(benchmark::kMillisecond);
}

/// to_mesh(): add vertices and cells, then update_topology() (faces, edges, adjacency, boundary).
void BM_ToMesh(benchmark::State& _s) {
  const hexcut::MeshData& d = grid(int(_s.range(0)));
  for (auto _ : _s) {
    hexcut::HexMesh m;
    hexcut::to_mesh(d, m);
    benchmark::DoNotOptimize(m.n_faces());
  }
  _s.SetItemsProcessed(_s.iterations() * int64_t(d.hexes.size()));
  _s.counters["hexes"] = double(d.hexes.size());
}
BENCHMARK(BM_ToMesh)->Apply(args);

/// update_topology() alone, on a mesh whose cells were added (untimed) just before.
void BM_UpdateTopology(benchmark::State& _s) {
  const hexcut::MeshData& d = grid(int(_s.range(0)));
  for (auto _ : _s) {
    _s.PauseTiming();
    hexcut::HexMesh m;
    m.reserve(d.points.size(), d.hexes.size());
    for (const auto& p : d.points) m.add_vertex(p);
    for (const auto& h : d.hexes) {
      hexcut::HexMesh::CellVertices cv;
      for (int i = 0; i < 8; ++i) cv[i] = hexcut::VertexHandle(h[i]);
      m.add_cell(cv);
    }
    _s.ResumeTiming();
    m.update_topology();
    benchmark::DoNotOptimize(m.n_faces());
    _s.PauseTiming();
    { hexcut::HexMesh gone = std::move(m); }  // free outside the timed region
    _s.ResumeTiming();
  }
  _s.SetItemsProcessed(_s.iterations() * int64_t(d.hexes.size()));
  _s.counters["hexes"] = double(d.hexes.size());
}
BENCHMARK(BM_UpdateTopology)->Apply(args);

/// garbage_collection() after deleting every 10th cell (10%): compaction + topology rebuild.
void BM_GarbageCollection(benchmark::State& _s) {
  const hexcut::MeshData& d = grid(int(_s.range(0)));
  for (auto _ : _s) {
    _s.PauseTiming();
    hexcut::HexMesh m = hexcut::to_mesh(d);  // HexMeshT is move-only: rebuild, untimed
    for (int c = 0; c < int(m.n_cells_storage()); c += 10) m.delete_cell(hexcut::CellHandle(c));
    _s.ResumeTiming();
    benchmark::DoNotOptimize(m.garbage_collection());
    _s.PauseTiming();
    { hexcut::HexMesh gone = std::move(m); }
    _s.ResumeTiming();
  }
  _s.SetItemsProcessed(_s.iterations() * int64_t(d.hexes.size()));
  _s.counters["hexes"] = double(d.hexes.size());
}
BENCHMARK(BM_GarbageCollection)->Apply(args);

} // namespace

BENCHMARK_MAIN();
