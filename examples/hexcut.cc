// hexcut INPUT TOOL -o OUTPUT [--report R.json] [--nages N.vtk] [--lambda L] [--a A]
//        [--pillow auto|always|never] [--binary] [--quiet]
//
// Cuts an all-hex mesh (.vtk legacy or .msh) by a closed triangulated tool (.stl .off .obj .ply):
// the output is mesh minus tool, whose new boundary matches the tool's corners, edges and faces.
// Bad input: exit code 2 and one line on stderr, no output file.
#include <hexcut/Cut/WriteNages.hh>
#include <hexcut/IO/WriteVTK.hh>
#include <hexcut/hexcut.hh>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>

namespace {

struct Args {
  std::string input, tool, output, report, nages;
  double lambda = 3.0, a = 3.0;
  hexcut::PillowMode pillow = hexcut::PillowMode::Auto;
  bool binary = false, quiet = false;
  int sweeps = -1;
};

[[noreturn]] void usage_error(const std::string& _msg) {
  std::fprintf(stderr, "hexcut: %s (usage: hexcut INPUT TOOL -o OUTPUT [--report R.json] [--nages N.vtk] [--lambda L] [--a A] [--pillow auto|always|never] [--binary] [--quiet])\n", _msg.c_str());
  std::exit(2);
}

double number(const char* _opt, const char* _s) {
  char* end = nullptr;
  double v = std::strtod(_s, &end);
  if (!end || *end || !std::isfinite(v) || v < 0) usage_error(std::string(_opt) + " needs a non-negative number, got '" + _s + "'");
  return v;
}

Args parse(int argc, char** argv) {
  Args a;
  std::vector<std::string> pos;
  for (int i = 1; i < argc; ++i) {
    std::string s = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) usage_error(s + " needs a value");
      return argv[++i];
    };
    if (s == "-o" || s == "--output") a.output = value();
    else if (s == "--report") a.report = value();
    else if (s == "--nages") a.nages = value();
    else if (s == "--lambda") a.lambda = number("--lambda", value());
    else if (s == "--a") a.a = number("--a", value());
    else if (s == "--pillow") {
      std::string m = value();
      if (m == "auto") a.pillow = hexcut::PillowMode::Auto;
      else if (m == "always") a.pillow = hexcut::PillowMode::Always;
      else if (m == "never") a.pillow = hexcut::PillowMode::Never;
      else usage_error("--pillow takes auto, always or never, got '" + m + "'");
    } else if (s == "--smooth-sweeps") a.sweeps = int(number("--smooth-sweeps", value()));
    else if (s == "--binary") a.binary = true;
    else if (s == "--quiet" || s == "-q") a.quiet = true;
    else if (s == "-h" || s == "--help") {
      std::printf("usage: hexcut INPUT TOOL -o OUTPUT [--report R.json] [--nages N.vtk] [--lambda L] [--a A] [--pillow auto|always|never] [--binary] [--quiet]\n");
      std::exit(0);
    } else if (!s.empty() && s[0] == '-') usage_error("unknown option " + s);
    else pos.push_back(s);
  }
  if (pos.size() != 2) usage_error("need INPUT and TOOL");
  a.input = pos[0];
  a.tool = pos[1];
  if (a.output.empty() && a.nages.empty()) usage_error("need -o OUTPUT (or --nages NAGES.vtk)");
  return a;
}

void write_text(const std::string& _path, const std::string& _text) {
  const std::string tmp = _path + ".tmp";
  {
    std::ofstream f(tmp);
    if (!(f << _text)) throw hexcut::IoError(_path, "", "cannot write the report");
  }
  if (std::rename(tmp.c_str(), _path.c_str()) != 0) throw hexcut::IoError(_path, "", "cannot write the report");
}

// --binary picks binary legacy VTK; other formats by extension.
void write_output(const Args& _a, const hexcut::MeshData& _d) {
  const std::string& p = _a.output;
  bool vtk = p.size() >= 4 && (p.compare(p.size() - 4, 4, ".vtk") == 0 || p.compare(p.size() - 4, 4, ".VTK") == 0);
  if (_a.binary && vtk) hexcut::write_vtk(p, _d, true);
  else hexcut::write_mesh(p, _d);
}

// The command line picks the weights at run time.
struct CliTraits : hexcut::DefaultCutTraits {
  using Weights = hexcut::RuntimeWeights;
};

}  // namespace

int main(int argc, char** argv) {
  Args args = parse(argc, argv);
  bool wrote_output = false, wrote_nages = false;
  try {
    // wall time of each step around the cut, for the report
    std::vector<std::pair<std::string, double>> io;
    auto t = std::chrono::steady_clock::now();
    auto lap = [&](const char* _name) {
      auto now = std::chrono::steady_clock::now();
      io.emplace_back(_name, std::chrono::duration<double>(now - t).count());
      t = now;
    };
    hexcut::MeshData in = hexcut::read_mesh(args.input);
    lap("read_mesh");
    hexcut::ToolMesh tool = hexcut::read_tool(args.tool);
    lap("read_tool");
    hexcut::check_tool(tool, args.tool);
    if (auto bad = hexcut::CgalKernelT<hexcut::ToolMesh>::self_intersection(tool))
      throw hexcut::ToolError(args.tool + ": " + *bad);
    lap("check_tool");
    hexcut::HexMesh mesh = hexcut::to_mesh(std::move(in));  // frees the file data before the topology build
    lap("topology");

    hexcut::CutOptions opt;
    opt.pillow = args.pillow;
    opt.stop_after_nages = args.output.empty();
    if (args.sweeps >= 0) opt.smoothing.max_sweeps = args.sweeps;
    if (!args.quiet && mesh.n_cells() >= 50000)
      opt.on_stage = [](const std::string& s) { std::fprintf(stderr, "hexcut: %s...\n", s.c_str()); };
    hexcut::HexCutterT<hexcut::HexMesh, CliTraits> cutter(hexcut::RuntimeWeights{args.lambda, args.a}, opt);
    const hexcut::CutReport& rep = cutter.cut(mesh, tool);
    lap("cut");

    if (!args.nages.empty()) { hexcut::write_nages_vtk(args.nages, cutter.nages(), tool); wrote_nages = true; }
    if (!args.output.empty()) {
      if (rep.unchanged) {
        if (!args.quiet) std::fprintf(stderr, "hexcut: notice: %s\n", rep.notice.c_str());
        write_output(args, hexcut::to_data(mesh));  // unchanged, but the reader's copy is gone
      } else {
        mesh.release_topology();  // not needed to write; keeps the peak memory down
        write_output(args, hexcut::to_data(mesh));
      }
      wrote_output = true;
    }
    lap("write");
    if (!args.report.empty()) {
      hexcut::CutReport with_io = rep;
      with_io.io_seconds = io;
      write_text(args.report, hexcut::to_json(with_io));
    }
    if (!args.quiet && !args.output.empty() && !rep.unchanged)
      std::printf("hexcut: %zu -> %zu hexes, scaled Jacobian min %.3f avg %.3f, %zu inverted, %.2f s\n", rep.n_hex_in,
                  rep.n_hex_out, rep.quality.min, rep.quality.avg, rep.quality.inverted, rep.seconds_total);
    return 0;
  } catch (const std::exception& e) {
    // never leave a result of a failed run
    if (wrote_output) std::remove(args.output.c_str());
    if (wrote_nages) std::remove(args.nages.c_str());
    std::string msg = e.what();
    for (auto& c : msg) if (c == '\n') c = ' ';
    std::fprintf(stderr, "hexcut: %s\n", msg.c_str());
    return 2;
  }
}
