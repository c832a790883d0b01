// hexcut INPUT TOOL [TOOL2 ...] [-t TOOL]... -o OUTPUT [--report R.json] [--nages N.vtk]
//        [--lambda L] [--a A] [--pillow auto|always|never] [--binary] [--keep-invalid] [--quiet]
//
// Cuts an all-hex mesh (.vtk legacy or .msh) by closed triangulated tools (.stl .off .obj .ply),
// one after the other: the output is mesh minus tools, whose new boundary matches the tools'
// corners, edges and faces.
// Exit codes: 0 a valid mesh was written; 2 bad input or usage (one line on stderr, no output
// file); 3 no valid mesh could be reached (one line naming where; no output file unless
// --keep-invalid, which writes it with the bad hexes flagged in the cell array hexcut_invalid).
#include <hexcut/Cut/WriteNages.hh>
#include <hexcut/IO/WriteVTK.hh>
#include <hexcut/hexcut.hh>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>

namespace {

struct Args {
  std::string input, output, report, nages;
  std::vector<std::string> tools;
  bool keep_invalid = false, relax = true, pillow_corners = true;
  double lambda = 3.0, a = 3.0;
  hexcut::PillowMode pillow = hexcut::PillowMode::Auto;
  bool binary = false, quiet = false;
  int sweeps = -1;
};

[[noreturn]] void usage_error(const std::string& _msg) {
  std::fprintf(stderr, "hexcut: %s (usage: hexcut INPUT TOOL [TOOL2 ...] [-t TOOL]... -o OUTPUT [--report R.json] [--nages N.vtk] [--lambda L] [--a A] [--pillow auto|always|never] [--binary] [--keep-invalid] [--quiet])\n", _msg.c_str());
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
    else if (s == "-t" || s == "--tool") a.tools.push_back(value());
    else if (s == "--keep-invalid") a.keep_invalid = true;
    else if (s == "--no-relax") a.relax = false;
    else if (s == "--no-pillow-corners") a.pillow_corners = false;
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
      std::printf("usage: hexcut INPUT TOOL [TOOL2 ...] [-t TOOL]... -o OUTPUT [--report R.json] [--nages N.vtk] [--lambda L] [--a A] [--pillow auto|always|never] [--binary] [--keep-invalid] [--quiet]\n");
      std::exit(0);
    } else if (!s.empty() && s[0] == '-') usage_error("unknown option " + s);
    else pos.push_back(s);
  }
  if (pos.empty()) usage_error("need INPUT and TOOL");
  a.input = pos[0];
  a.tools.insert(a.tools.begin(), pos.begin() + 1, pos.end());
  if (a.tools.empty()) usage_error("need INPUT and TOOL");
  if (!a.nages.empty() && a.tools.size() > 1) usage_error("--nages takes one tool");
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
    std::vector<hexcut::ToolMesh> tools;
    for (const auto& tp : args.tools) {
      tools.push_back(hexcut::read_tool(tp));
      lap("read_tool");
      hexcut::check_tool(tools.back(), tp);
      if (auto bad = hexcut::CgalKernelT<hexcut::ToolMesh>::self_intersection(tools.back()))
        throw hexcut::ToolError(tp + ": " + *bad);
      lap("check_tool");
    }
    hexcut::HexMesh mesh = hexcut::to_mesh(std::move(in));  // frees the file data before the topology build
    lap("topology");

    hexcut::CutOptions opt;
    opt.pillow = args.pillow;
    opt.stop_after_nages = args.output.empty();
    opt.check_tool = false;         // checked above, with the file names
    opt.throw_if_invalid = false;   // exit 3 below, or --keep-invalid
    opt.relax.enabled = args.relax;
    opt.pillow_corners = args.pillow_corners;
    if (std::getenv("HEXCUT_DEBUG")) opt.on_debug = [](const std::string& s) { std::fprintf(stderr, "%s\n", s.c_str()); };
    if (args.sweeps >= 0) opt.smoothing.max_sweeps = args.sweeps;
    if (!args.quiet && mesh.n_cells() >= 50000)
      opt.on_stage = [](const std::string& s) { std::fprintf(stderr, "hexcut: %s...\n", s.c_str()); };
    // several tools: one cut after the other, each on the result of the one before
    hexcut::CutReport rep;
    bool changed = false;
    std::vector<std::string> notices;
    for (std::size_t k = 0; k < tools.size(); ++k) {
      if (k > 0) mesh.update_topology();
      hexcut::HexCutterT<hexcut::HexMesh, CliTraits> cutter(hexcut::RuntimeWeights{args.lambda, args.a}, opt);
      hexcut::CutReport r = cutter.cut(mesh, tools[k]);
      lap("cut");
      if (!args.nages.empty()) { hexcut::write_nages_vtk(args.nages, cutter.nages(), tools[k]); wrote_nages = true; }
      if (!r.notice.empty()) notices.push_back(tools.size() > 1 ? args.tools[k] + ": " + r.notice : r.notice);
      changed = changed || !r.unchanged;
      if (k == 0) rep = std::move(r);
      else {
        r.n_hex_in = rep.n_hex_in;
        r.n_nodes_in = rep.n_nodes_in;
        r.quality_in = rep.quality_in;
        r.relaxed.insert(r.relaxed.begin(), rep.relaxed.begin(), rep.relaxed.end());
        r.seconds_total += rep.seconds_total;
        r.unchanged = r.unchanged && rep.unchanged;
        rep = std::move(r);
      }
      if (!rep.valid) break;  // a later cut would start from an invalid mesh
    }
    rep.unchanged = !changed;

    if (!args.output.empty()) {
      if (!args.quiet && rep.valid)  // an invalid run says one line, below
        for (const auto& n : notices) std::fprintf(stderr, "hexcut: notice: %s\n", n.c_str());
      if (rep.valid || args.keep_invalid) {
        mesh.release_topology();  // not needed to write; keeps the peak memory down
        hexcut::MeshData out = hexcut::to_data(mesh);
        if (!rep.valid) {
          hexcut::DataArray flag{"hexcut_invalid", 1, true, std::vector<double>(out.hexes.size(), 0.0)};
          for (int c : rep.invalid_cells) if (c >= 0 && std::size_t(c) < out.hexes.size()) flag.values[c] = 1.0;
          out.cell_data.push_back(std::move(flag));
        }
        write_output(args, out);
        wrote_output = true;
      }
    }
    lap("write");
    if (!args.report.empty()) {
      hexcut::CutReport with_io = rep;
      with_io.io_seconds = io;
      write_text(args.report, hexcut::to_json(with_io));
    }
    if (!rep.valid) {
      std::fprintf(stderr, "hexcut: %s%s\n", rep.invalid_reason.c_str(),
                   args.keep_invalid && !args.output.empty() ? " (written with --keep-invalid; bad hexes flagged in hexcut_invalid)" : "");
      return 3;
    }
    if (!args.quiet && !args.output.empty() && !rep.unchanged)
      std::printf("hexcut: %zu -> %zu hexes, scaled Jacobian min %.3f avg %.3f, %zu inverted, %zu relaxed, %.2f s\n",
                  rep.n_hex_in, rep.n_hex_out, rep.quality.min, rep.quality.avg, rep.quality.inverted, rep.relaxed.size(),
                  rep.seconds_total);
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
