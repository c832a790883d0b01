// The whole pipeline of the command line tool (read, topology build, cut stage by stage, write)
// on generated meshes of about 10k, 100k, 1M and 2M hexes, for three geometries:
//   BM_Plate_Hole/n    plate [0,1]^2 x [0,0.5] of 2n x 2n x n hexes, through hole (cylinder r 0.2
//                      at (0.51,0.48), 128 sides)
//   BM_Plate_Pocket/n  the same plate, spherical dimple in the top face (sphere r 0.3 at (0.5,0.5,0.5))
//   BM_Block_Notch/n   unit cube of n^3 hexes, corner notch (box from (0.63,0.61,0.58), off-grid planes)
// The generated mesh is written to a binary VTK file in /tmp (untimed) and freed, so the timed part
// holds what the CLI holds: read_mesh (read_s), to_mesh (topology_s), the cut (cut_s = the report's
// total, <stage>_s each stage), to_data + binary write_vtk of the result (write_s). The benchmark's
// time is all four. peak_rss_mb is the process's high-water mark, hence per case only with one
// instance per process (scripts/bench.sh runs them so). Instances are registered smallest first;
// BENCH_MAX_HEXES=N leaves out those above N hexes (quick runs).
#include <hexcut/Core/Generators.hh>
#include <hexcut/Core/HexMeshIO.hh>
#include <hexcut/Core/Memory.hh>
#include <hexcut/IO/ReadMesh.hh>
#include <hexcut/Kernel/Cgal/DefaultCutTraits.hh>
#include <hexcut/Tool/ToolGenerators.hh>

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>

namespace {

struct Geometry {
  const char* name;
  bool plate;   ///< plate [0,1]^2 x [0,0.5] of 2n x 2n x n hexes, else the unit cube of n^3
  int n[4];     ///< ~10k, ~100k, ~1M, ~2M hexes
  hexcut::ToolMesh (*tool)();
};

const Geometry geometries[] = {
    {"BM_Plate_Hole", true, {14, 29, 63, 79}, [] { return hexcut::make_cylinder_tool(0.51, 0.48, 0.2, -0.2, 0.7, 128); }},
    {"BM_Plate_Pocket", true, {14, 29, 63, 79},
     [] { return hexcut::make_sphere_tool(hexcut::Vec3(0.5, 0.5, 0.5), 0.3, 128, 65); }},
    {"BM_Block_Notch", false, {22, 47, 100, 126},
     [] { return hexcut::make_box_tool(hexcut::Vec3(0.63, 0.61, 0.58), hexcut::Vec3(1.3, 1.3, 1.3)); }},
};

double hexes_of(const Geometry& _g, int _n) { return (_g.plate ? 4.0 : 1.0) * _n * _n * _n; }

hexcut::MeshData mesh_of(const Geometry& _g, int _n) {
  if (_g.plate) return hexcut::make_grid(2 * _n, 2 * _n, _n, hexcut::Vec3(0, 0, 0), hexcut::Vec3(1, 1, 0.5));
  return hexcut::make_grid(_n, _n, _n);
}

double seconds_since(std::chrono::steady_clock::time_point _t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - _t0).count();
}

void run(benchmark::State& _s, const Geometry& _g) {
  const int n = int(_s.range(0));
  const std::string stem = "/tmp/hexcut_bench_stages_" + std::to_string(::getpid());
  const std::string in = stem + "_in.vtk", out = stem + "_out.vtk";
  std::size_t hexes = 0;
  {
    const hexcut::MeshData d = mesh_of(_g, n);
    hexes = d.hexes.size();
    hexcut::write_vtk(in, d, true);
  }
  const hexcut::ToolMesh tool = _g.tool();
  hexcut::CutReport rep;
  double read_s = 0, topology_s = 0, write_s = 0;
  std::size_t hexes_out = 0;
  for (auto _ : _s) {
    try {
      auto t = std::chrono::steady_clock::now();
      const hexcut::MeshData d = hexcut::read_mesh(in);  // kept, as the CLI keeps its input
      read_s = seconds_since(t);
      t = std::chrono::steady_clock::now();
      hexcut::HexMesh m = hexcut::to_mesh(d);
      topology_s = seconds_since(t);
      hexcut::HexCutter<> cutter;
      rep = cutter.cut(m, tool);
      t = std::chrono::steady_clock::now();
      hexcut::write_vtk(out, hexcut::to_data(m), true);
      write_s = seconds_since(t);
      hexes_out = m.n_cells();
    } catch (const std::exception& e) {
      _s.SkipWithError(e.what());
      break;
    }
  }
  std::remove(in.c_str());
  std::remove(out.c_str());
  const double peak = double(hexcut::peak_rss_bytes());
  _s.counters["hexes"] = double(hexes);
  _s.counters["hexes_out"] = double(hexes_out);
  _s.counters["read_s"] = read_s;
  _s.counters["topology_s"] = topology_s;
  for (const auto& st : rep.stages) _s.counters[st.name + "_s"] = st.seconds;
  _s.counters["cut_s"] = rep.seconds_total;
  _s.counters["write_s"] = write_s;
  _s.counters["cut_over_read_topo"] = read_s + topology_s > 0 ? rep.seconds_total / (read_s + topology_s) : 0;
  _s.counters["sj_min"] = rep.quality.min;
  _s.counters["sj_avg"] = rep.quality.avg;
  _s.counters["peak_rss_mb"] = peak / 1e6;
  _s.counters["bytes_per_hex"] = hexes ? peak / double(hexes) : 0;
  _s.SetItemsProcessed(std::int64_t(_s.iterations()) * std::int64_t(hexes));
}

}  // namespace

int main(int argc, char** argv) {
  const char* max = std::getenv("BENCH_MAX_HEXES");
  const double max_hexes = max && *max ? std::atof(max) : 1e300;
  for (int size = 0; size < 4; ++size)  // size-major, so a plain run goes smallest first
    for (const Geometry& g : geometries)
      if (hexes_of(g, g.n[size]) <= max_hexes)
        benchmark::RegisterBenchmark(g.name, [&g](benchmark::State& _s) { run(_s, g); })
            ->Arg(g.n[size])
            ->Iterations(1)
            ->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
