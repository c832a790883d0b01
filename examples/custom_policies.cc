// custom-policies [MESH] [TOOL] [OUT_DIR]
//
// Swapping a policy of the cut without touching the core: each traits bundle derives from
// hexcut::DefaultCutTraits (or hexcut::EigenCutTraits, the same without CGAL) and overrides one
// member: the path finder, the weights, the quality metric the cut optimises, the kernel. The same cut (default: the demo plate and
// cylinder of examples/data) runs with each bundle; the program prints the quality of each
// result and writes it to OUT_DIR (default /tmp) as custom_policies_<name>.vtk.
#include <hexcut/hexcut.hh>
#include <cstdio>
#include <fstream>
#include <string>

// examples/data/<file> from the repository root, else next to this source file.
static std::string demo_file(const std::string& _name) {
  const std::string rel = "examples/data/" + _name;
  if (std::ifstream(rel)) return rel;
  std::string src = __FILE__;
  return src.substr(0, src.find_last_of('/') + 1) + "data/" + _name;
}

// A plain Dijkstra shortest path instead of the paper's A* for edge matching.
struct PlainDijkstra : hexcut::DefaultCutTraits {
  template <class W> using PathFinder = hexcut::DijkstraPathFinder_for<W>;
};
// Other compile-time weights: lambda = 5 (A* stays closer to the curve), a = 2.
struct Heavy : hexcut::DefaultCutTraits {
  using Weights = hexcut::FixedWeightsT<5, 2>;
};
// Optimise the condition number (lower is better: hexes nearer to cubes) instead of the
// scaled Jacobian; the printed quality stays the scaled Jacobian.
struct Cubes : hexcut::DefaultCutTraits {
  using Quality = hexcut::ConditionNumber;
};
// The intersection kernel without CGAL (its own BVH): the same cut, no CGAL code involved.
struct NoCgal : hexcut::EigenCutTraits {};

template <class Traits>
bool run(const char* _name, const hexcut::MeshData& _in, const hexcut::ToolMesh& _tool, const std::string& _out_dir) {
  hexcut::HexMesh mesh = hexcut::to_mesh(_in);
  hexcut::HexCutterT<hexcut::HexMesh, Traits> cutter;
  const hexcut::CutReport& r = cutter.cut(mesh, _tool);
  const std::string out = _out_dir + "/custom_policies_" + _name + ".vtk";
  hexcut::write_mesh(out, r.unchanged ? _in : hexcut::to_data(mesh));
  std::printf("%-14s lambda %.1f a %.1f: %zu -> %zu hexes, scaled Jacobian min %.4f avg %.4f, %zu inverted, %.2f s -> %s\n",
              _name, cutter.weights().lambda(), cutter.weights().a(), r.n_hex_in, r.n_hex_out, r.quality.min,
              r.quality.avg, r.quality.inverted, r.seconds_total, out.c_str());
  return r.quality.inverted == 0;
}

int main(int argc, char** argv) {
  const std::string mesh_path = argc > 1 ? argv[1] : demo_file("plate.vtk");
  const std::string tool_path = argc > 2 ? argv[2] : demo_file("cylinder.stl");
  const std::string out_dir = argc > 3 ? argv[3] : "/tmp";
  try {
    const hexcut::MeshData in = hexcut::read_mesh(mesh_path);
    const hexcut::ToolMesh tool = hexcut::read_tool(tool_path);
    hexcut::check_tool(tool, tool_path);
    bool ok = run<hexcut::DefaultCutTraits>("default", in, tool, out_dir);
    ok = run<PlainDijkstra>("PlainDijkstra", in, tool, out_dir) && ok;
    ok = run<Heavy>("Heavy", in, tool, out_dir) && ok;
    ok = run<Cubes>("Cubes", in, tool, out_dir) && ok;
    ok = run<NoCgal>("NoCgal", in, tool, out_dir) && ok;
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "custom-policies: %s\n", e.what());
    return 2;
  }
}
