// readme-example [MESH] [TOOL] [OUT_PREFIX]: mesh minus tool, with the default policies and
// with one policy swapped (a Dijkstra path finder), each result written and its quality printed.
#include <hexcut/hexcut.hh>
#include <cstdio>
#include <string>

struct MyTraits : hexcut::DefaultCutTraits {  // override one member, keep the rest
  template <class W> using PathFinder = hexcut::DijkstraPathFinder_for<W>;
};

template <class Traits>
void cut(const hexcut::MeshData& in, const hexcut::ToolMesh& tool, const std::string& out) {
  hexcut::HexMesh mesh = hexcut::to_mesh(in);
  hexcut::HexCutterT<hexcut::HexMesh, Traits> cutter;
  const hexcut::CutReport& r = cutter.cut(mesh, tool);  // throws hexcut::Error if the tool swallows it
  hexcut::write_mesh(out, r.unchanged ? in : hexcut::to_data(mesh));
  std::printf("%s: %zu hexes, scaled Jacobian min %.3f avg %.3f, %zu inverted\n", out.c_str(), r.n_hex_out,
              r.quality.min, r.quality.avg, r.quality.inverted);
}

int main(int argc, char** argv) {
  hexcut::MeshData in = hexcut::read_mesh(argc > 1 ? argv[1] : "examples/data/plate.vtk");
  hexcut::ToolMesh tool = hexcut::read_tool(argc > 2 ? argv[2] : "examples/data/cylinder.stl");
  std::string prefix = argc > 3 ? argv[3] : "/tmp/hexcut_readme";
  cut<hexcut::DefaultCutTraits>(in, tool, prefix + "_default.vtk");
  cut<MyTraits>(in, tool, prefix + "_dijkstra.vtk");
}
