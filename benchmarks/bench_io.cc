// read_vtk() of legacy VTK ASCII and BINARY files of structured grids of ~10k, ~100k and 1M
// hexes (22^3, 47^3, 100^3), written once to /tmp before timing. items/s = hexes per second,
// bytes/s = file bytes per second.
#include <hexcut/Core/Generators.hh>
#include <hexcut/IO/ReadVTK.hh>
#include <hexcut/IO/WriteVTK.hh>

#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <string>
#include <unistd.h>

namespace {

/// Path of the test file for an n^3 grid, written on first use (removed at exit).
const std::string& vtk_file(int _n, bool _binary) {
  struct Files {
    std::map<std::pair<int, bool>, std::string> paths;
    ~Files() { for (auto& [k, p] : paths) std::filesystem::remove(p); }
  };
  static Files files;
  auto key = std::make_pair(_n, _binary);
  auto it = files.paths.find(key);
  if (it == files.paths.end()) {
    const std::string p = "/tmp/hexcut_bench_" + std::to_string(::getpid()) + "_" + std::to_string(_n) +
                          (_binary ? "_binary" : "_ascii") + ".vtk";
    hexcut::write_vtk(p, hexcut::make_grid(_n, _n, _n), _binary);
    it = files.paths.emplace(key, p).first;
  }
  return it->second;
}

void read(benchmark::State& _s, bool _binary) {
  const int n = int(_s.range(0));
  const std::string& path = vtk_file(n, _binary);
  const auto bytes = std::filesystem::file_size(path);
  std::size_t hexes = 0;
  for (auto _ : _s) {
    hexcut::MeshData d = hexcut::read_vtk(path);
    hexes = d.hexes.size();
    benchmark::DoNotOptimize(d.points.data());
  }
  _s.SetItemsProcessed(_s.iterations() * int64_t(hexes));
  _s.SetBytesProcessed(_s.iterations() * int64_t(bytes));
  _s.counters["hexes"] = double(hexes);
  _s.counters["MB"] = double(bytes) / 1e6;
}

void BM_ReadVtkAscii(benchmark::State& _s) { read(_s, false); }
void BM_ReadVtkBinary(benchmark::State& _s) { read(_s, true); }

void args(benchmark::internal::Benchmark* _b) {
  _b->ArgName("n")->Arg(22)->Arg(47)->Arg(100)->Unit(benchmark::kMillisecond);
}
BENCHMARK(BM_ReadVtkAscii)->Apply(args);
BENCHMARK(BM_ReadVtkBinary)->Apply(args);

} // namespace

BENCHMARK_MAIN();
