// hexcut-info MESH [TOOL] [--json]
//
// Counts, bounding box, mean edge length h, scaled Jacobian statistics and histogram (a row for
// inverted and one for degenerate hexes, 20 bins on (0, 1]) of a hex mesh; for a
// tool surface also its closedness, feature curves and corners. Bad input: exit 2, one line.
#include <hexcut/hexcut.hh>
#include <algorithm>
#include <cstdio>
#include <new>
#include <string>

namespace {
std::string vec(const hexcut::Vec3& _v) {
  std::string s;
  s += "[";
  for (int i = 0; i < 3; ++i) { if (i) s += ", "; hexcut::detail::json_number(s, _v[i]); }
  return s + "]";
}
}  // namespace

int main(int argc, char** argv) {
  std::string mesh_path, tool_path;
  bool json = false;
  for (int i = 1; i < argc; ++i) {
    std::string s = argv[i];
    if (s == "--json") json = true;
    else if (s == "-h" || s == "--help") { std::printf("usage: hexcut-info MESH [TOOL] [--json]\n"); return 0; }
    else if (!s.empty() && s[0] == '-') { std::fprintf(stderr, "hexcut-info: unknown option %s (usage: hexcut-info MESH [TOOL] [--json])\n", s.c_str()); return 2; }
    else if (mesh_path.empty()) mesh_path = s;
    else if (tool_path.empty()) tool_path = s;
    else { std::fprintf(stderr, "hexcut-info: too many arguments (usage: hexcut-info MESH [TOOL] [--json])\n"); return 2; }
  }
  if (mesh_path.empty()) { std::fprintf(stderr, "hexcut-info: need a MESH (usage: hexcut-info MESH [TOOL] [--json])\n"); return 2; }
  const hexcut::detail::QuietOpenMesh quiet;  // the run reports in its own lines
  std::string at_file = mesh_path;             // for the message when memory runs out
  try {
    hexcut::MeshData d = hexcut::read_mesh(mesh_path);
    hexcut::HexMesh m = hexcut::to_mesh(d);
    hexcut::Vec3 lo = hexcut::Vec3::Constant(0), hi = lo;
    if (!d.points.empty()) { lo = hi = d.points[0]; }
    for (auto& p : d.points) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
    const double h = hexcut::mean_edge_length(m);
    std::vector<double> sj;
    sj.reserve(m.n_cells());
    for (hexcut::CellHandle c : m.cells()) sj.push_back(hexcut::ScaledJacobian::evaluate(m.cell_points(c)));
    const hexcut::QualityStats st = hexcut::quality_stats_from_values(sj);

    std::string tool_json;
    hexcut::ToolReport tr{};
    if (!tool_path.empty()) {
      at_file = tool_path;
      hexcut::ToolMesh tool = hexcut::read_tool(tool_path);
      // refused as hexcut would refuse it (overlapping shells pass: hexcut cuts them in turn)
      (void)hexcut::sound_tools<hexcut::CgalKernelT<hexcut::ToolMesh>>(tool, tool_path);
      tr = hexcut::inspect_tool(tool);
      std::string s = "{\"n_vertices\": " + std::to_string(tr.n_vertices) + ", \"n_faces\": " + std::to_string(tr.n_faces) +
                      ", \"closed\": " + (tr.closed ? "true" : "false") + ", \"volume\": ";
      hexcut::detail::json_number(s, tr.volume);
      s += ", \"feature_edges\": " + std::to_string(tr.n_feature_edges) + ", \"feature_curves\": " +
           std::to_string(tr.n_feature_curves) + ", \"corners\": " + std::to_string(tr.n_corners) + "}";
      tool_json = s;
    }
    if (json) {
      std::string s = "{\"file\": \"" + mesh_path + "\", \"n_hex\": " + std::to_string(m.n_cells()) +
                      ", \"n_nodes\": " + std::to_string(m.n_vertices()) + ", \"n_faces\": " + std::to_string(m.n_faces()) +
                      ", \"n_edges\": " + std::to_string(m.n_edges()) +
                      ", \"n_boundary_faces\": " + std::to_string(m.boundary_faces().size()) + ", \"bbox\": [" + vec(lo) +
                      ", " + vec(hi) + "], \"h\": ";
      hexcut::detail::json_number(s, h);
      s += ", \"sj\": " + hexcut::to_json(st);
      if (!tool_json.empty()) s += ", \"tool\": " + tool_json;
      std::printf("%s}\n", s.c_str());
    } else {
      std::printf("%s: %zu hexes, %zu nodes, %zu faces (%zu on the boundary), %zu edges\n", mesh_path.c_str(), m.n_cells(),
                  m.n_vertices(), m.n_faces(), m.boundary_faces().size(), m.n_edges());
      std::printf("  bbox [%g %g %g] - [%g %g %g], mean edge length h = %.6g\n", lo.x(), lo.y(), lo.z(), hi.x(), hi.y(), hi.z(), h);
      std::printf("  scaled Jacobian: avg %.6f std %.6f min %.6f max %.6f, %zu below 0.2, %zu inverted, %zu degenerate\n", st.avg,
                  st.std, st.min, st.max, st.below_0_2, st.inverted, st.degenerate);
      // scaled Jacobian histogram: a row for inverted (<= 0) and degenerate hexes, 20 bins on (0, 1]
      {
        std::vector<double> positive;
        std::size_t inverted = 0, degenerate = 0;
        for (double q : sj) {
          if (q > 1e29) ++degenerate;
          else if (!(q > 0)) ++inverted;
          else positive.push_back(std::min(q, 1.0));  // 1 + an ulp of round-off is 1
        }
        const auto bins = hexcut::histogram(positive, 20, 0.0, 1.0);
        std::size_t most = std::max(inverted, degenerate);
        for (std::size_t b : bins) most = std::max(most, b);
        auto row = [&](const std::string& _label, std::size_t _n) {
          const int bar = most ? int((40 * _n + most - 1) / most) : 0;
          std::printf("    %-16s %9zu%s%s\n", _label.c_str(), _n, bar ? " " : "", std::string(std::size_t(bar), '#').c_str());
        };
        std::printf("  scaled Jacobian histogram (20 bins on [0, 1]):\n");
        row("inverted (<= 0)", inverted);
        row("degenerate", degenerate);
        for (int i = 0; i < 20; ++i) {
          char label[32];
          std::snprintf(label, sizeof label, "%s%.2f, %.2f%s", i ? "[" : "(", i * 0.05, (i + 1) * 0.05, i == 19 ? "]" : ")");
          row(label, bins[std::size_t(i)]);
        }
      }
      const hexcut::InputHexCheck check = hexcut::check_input_hexes(d);
      if (!check.mirrored.empty())
        std::printf("  %zu mirrored hexes (bottom and top quads swapped; hexcut reorients them), the first is %zu\n",
                    check.mirrored.size(), check.mirrored.front());
      if (const auto& bad = check.unusable)
        std::printf("  first unusable hex: %zu (counted from 0), %s: hexcut refuses this mesh\n", bad->cell, bad->what.c_str());
      if (!tool_path.empty())
        std::printf("%s: %zu triangles, closed, volume %.6g, %zu feature edges in %zu curves, %zu corners\n", tool_path.c_str(),
                    tr.n_faces, tr.volume, tr.n_feature_edges, tr.n_feature_curves, tr.n_corners);
    }
    return 0;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "hexcut-info: %s: out of memory while reading it\n", at_file.c_str());
    return 2;
  } catch (const std::exception& e) {
    const std::string msg = hexcut::detail::one_line(e.what());  // a file's bytes may be in it
    std::fprintf(stderr, "hexcut-info: %s\n", msg.c_str());
    return 2;
  }
}
