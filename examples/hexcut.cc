// hexcut INPUT TOOL [TOOL2 ...] [-t TOOL]... -o OUTPUT [options]   (hexcut --help lists them)
//
// Cuts an all-hex mesh (.vtk legacy, .vtu, .msh, .inp or .exo) by closed triangulated tools (.stl .off .obj .ply),
// one after the other: the output is mesh minus tools, whose new boundary matches the tools'
// corners, edges and faces.
// Exit codes: 0 a valid mesh was written; 1 it was, but its least scaled Jacobian is below
// --min-sj; 2 bad input, usage or paths, or a failed write (one
// line on stderr, no file replaced); 3 no valid mesh could be reached (one line naming where; no output file unless
// --keep-invalid, which writes it with the bad hexes flagged in the cell array hexcut_invalid).
#include <hexcut/Cut/internal/WriteNages.hh>
#include <hexcut/IO/WriteVTK.hh>
#include <hexcut/hexcut.hh>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <new>
#include <unistd.h>

namespace {

struct Args {
  std::string input, output, report, nages;
  std::vector<std::string> tools;
  bool keep_invalid = false, relax = true, pillow_corners = true, provenance = true, refine = true;
  double lambda = 3.0, a = 3.0;
  hexcut::PillowMode pillow = hexcut::PillowMode::Auto;
  bool binary = false, quiet = false;
  int sweeps = -1;
  double delete_depth = -1;
  double thin_wall = -1;
  double min_feature = -1;
  double work_per_node = -1;
  double min_sj = -1;  ///< --min-sj: exit 1 when the output's least scaled Jacobian is below it
};

const char* const help_text =
    "usage: hexcut INPUT TOOL [TOOL2 ...] [-t TOOL]... -o OUTPUT [options]\n"
    "\n"
    "Cuts the all-hex mesh INPUT by the closed tool surfaces, one after the other: OUTPUT is the\n"
    "mesh minus the tools, its new boundary on the tools' corners, edges and faces.\n"
    "\n"
    "Files:\n"
    "  INPUT, -o OUTPUT     hex mesh: .vtk (legacy, ASCII or binary), .vtu (VTK XML, binary\n"
    "                       appended, uncompressed; sets as hexcut_nset:/hexcut_elset:/\n"
    "                       hexcut_sideset: arrays), .msh (2.2 or 4.1) or .inp (Abaqus/CalculiX\n"
    "                       C3D8 deck with *NSET, *ELSET, *SURFACE) or .exo/.e (Exodus II:\n"
    "                       blocks, node, side and element sets, variables); the output's sets add\n"
    "                       cut_surface, cut_face_K, cut_curve_K, pillow_layer\n"
    "  TOOL, -t TOOL        closed, outward, not self-intersecting triangle surface:\n"
    "                       .stl (ASCII or binary), .off, .obj or .ply; repeatable\n"
    "  --report R.json      the cut report: stage times and counts, quality, what was relaxed\n"
    "  --nages N.vtk        the new geometry entities (points, curves, faces) as VTK polydata;\n"
    "                       one tool only; without -o the run stops after them\n"
    "Options:\n"
    "  --lambda L           A* weight on the distance to the curve (default 3)\n"
    "  --a A                face score base, fe = |1 - 2 theta/pi| a^-dis (default 3)\n"
    "  --pillow MODE        auto (default), always or never: the layer along the new boundary\n"
    "  --no-pillow-corners  no extra pillows where a boundary quad has 3 nodes on one curve\n"
    "  --smooth-sweeps N    at most N smoothing sweeps (default: until settled)\n"
    "  --delete-depth D     a hex goes when a node lies deeper than D h in a tool (default 0.05)\n"
    "  --thin-wall W        ... but stays when its centre lies in a wall thinner than W h between\n"
    "                       two tool faces (default 2; 0 turns it off)\n"
    "  --min-feature F      let go tool faces narrower than F h, listed in the report\n"
    "                       (default 0.5; 0 keeps every face)\n"
    "  --work-per-node W    smoothing work bound, evaluations per movable node (default\n"
    "                       6000; 0: none); a cut that spends it without a valid mesh exits 3\n"
    "  --min-sj Q           exit 1 (the output still written) when its least scaled Jacobian\n"
    "                       is below Q, 0 to 1\n"
    "  --no-relax           no validity fallback (the report then shows the first result)\n"
    "  --no-refine          no local 3-refinement where the tool curves more tightly than the\n"
    "                       cells can follow (radius under 2.5 cell sizes)\n"
    "  --keep-invalid       write OUTPUT even when no valid mesh was reached, the bad hexes\n"
    "                       flagged in the cell array hexcut_invalid (still exit 3)\n"
    "  --no-provenance      no hexcut_* arrays (origin, changed, sj per hex; origin, entity per\n"
    "                       node), and point data copied, not interpolated, at moved nodes\n"
    "  --binary             binary legacy VTK (.vtk output only)\n"
    "  -q, --quiet          no summary line and no notices\n"
    "  --version, -h/--help\n"
    "Output paths may not name an input or each other; every file is written under a temporary\n"
    "name and renamed only when all of them are complete.\n"
    "Exit codes: 0 a valid mesh was written; 1 it was, but below --min-sj (one line); 2 bad\n"
    "input, bad usage or a failed write (one line on stderr, no file replaced); 3 no valid mesh\n"
    "could be reached (one line naming where).\n"
    "On a terminal, runs longer than a second print each stage and the time since the start.\n"
    "HEXCUT_DEBUG=1 prints the matching and the bad hexes on stderr.\n";

[[noreturn]] void usage_error(const std::string& _msg) {
  std::fprintf(stderr, "hexcut: %s (usage: hexcut INPUT TOOL [TOOL2 ...] [-t TOOL]... -o OUTPUT [options]; hexcut --help lists them)\n", _msg.c_str());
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
    else if (s == "--no-refine") a.refine = false;
    else if (s == "--no-pillow-corners") a.pillow_corners = false;
    else if (s == "--no-provenance") a.provenance = false;
    else if (s == "--lambda") a.lambda = number("--lambda", value());
    else if (s == "--a") a.a = number("--a", value());
    else if (s == "--pillow") {
      std::string m = value();
      if (m == "auto") a.pillow = hexcut::PillowMode::Auto;
      else if (m == "always") a.pillow = hexcut::PillowMode::Always;
      else if (m == "never") a.pillow = hexcut::PillowMode::Never;
      else usage_error("--pillow takes auto, always or never, got '" + m + "'");
    } else if (s == "--smooth-sweeps") a.sweeps = int(number("--smooth-sweeps", value()));
    else if (s == "--delete-depth") a.delete_depth = number("--delete-depth", value());
    else if (s == "--thin-wall") a.thin_wall = number("--thin-wall", value());
    else if (s == "--min-feature") a.min_feature = number("--min-feature", value());
    else if (s == "--work-per-node") a.work_per_node = number("--work-per-node", value());
    else if (s == "--min-sj") {
      a.min_sj = number("--min-sj", value());
      if (a.min_sj > 1) usage_error("--min-sj needs a number from 0 to 1, got '" + std::string(argv[i]) + "'");
    }
    else if (s == "--binary") a.binary = true;
    else if (s == "--quiet" || s == "-q") a.quiet = true;
    else if (s == "-h" || s == "--help") {
      std::fputs(help_text, stdout);
      std::exit(0);
    } else if (s == "--version") {
      std::printf("hexcut %s\n", HEXCUT_VERSION_STRING);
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

namespace fs = std::filesystem;



// Two names for one file: the same inode when both exist (hard and symbolic links included),
// else the same normalised absolute path.
bool same_file(const std::string& _a, const std::string& _b) {
  std::error_code ea, eb;
  if (fs::exists(_a, ea) && fs::exists(_b, eb)) {
    bool eq = fs::equivalent(_a, _b, ea);
    if (!ea) return eq;
  }
  fs::path ca = fs::weakly_canonical(fs::absolute(_a, ea), ea), cb = fs::weakly_canonical(fs::absolute(_b, eb), eb);
  return !ea && !eb ? ca == cb : fs::absolute(_a).lexically_normal() == fs::absolute(_b).lexically_normal();
}

// Every output path is checked before any work: it may not name an input or another output
// (the run would destroy it), a folder or a special file, nor lie in a folder that is missing.
void check_paths(const Args& _a) {
  auto refuse = [](const std::string& _msg) {
    std::fprintf(stderr, "hexcut: %s\n", _msg.c_str());
    std::exit(2);
  };
  std::vector<std::pair<std::string, std::string>> ins{{"INPUT", _a.input}}, outs;
  for (const auto& t : _a.tools) ins.emplace_back("TOOL", t);
  if (!_a.output.empty()) outs.emplace_back("-o", _a.output);
  if (!_a.report.empty()) outs.emplace_back("--report", _a.report);
  if (!_a.nages.empty()) outs.emplace_back("--nages", _a.nages);
  for (std::size_t i = 0; i < outs.size(); ++i) {
    const auto& [opt, path] = outs[i];
    std::error_code ec;
    auto st = fs::status(path, ec);
    if (fs::is_directory(st)) refuse(opt + " '" + path + "' is a folder, not a file");
    if (fs::exists(st) && !fs::is_regular_file(st)) refuse(opt + " '" + path + "' is a special file, not a regular file");
    fs::path dir = fs::path(path).parent_path();
    if (!dir.empty() && !fs::is_directory(dir, ec)) refuse(opt + " '" + path + "': folder '" + dir.string() + "' does not exist");
    for (const auto& [what, in] : ins)
      if (same_file(path, in)) refuse(opt + " '" + path + "' is the " + what + " file; the run would overwrite it");
    for (std::size_t j = 0; j < i; ++j)
      if (same_file(path, outs[j].second)) refuse(opt + " and " + outs[j].first + " name the same file '" + path + "'");
  }
  if (!_a.output.empty()) {
    const std::string ext = hexcut::detail::mesh_extension(_a.output);
    if (ext != ".vtk" && ext != ".vtu" && ext != ".msh" && ext != ".inp" && ext != ".exo" && ext != ".e")
      refuse("-o '" + _a.output + "': unknown output format '" + ext + "' (expected .vtk, .vtu, .msh, .inp or .exo)");
    if ((ext == ".exo" || ext == ".e") && !hexcut::exodus_available())
      refuse("-o '" + _a.output + "': Exodus II support was not built (install libexodusii-dev and rebuild)");
    if (_a.binary && ext != ".vtk") refuse("--binary applies to .vtk output only");
  }
  if (!_a.nages.empty()) {
    if (hexcut::detail::mesh_extension(_a.nages) != ".vtk") refuse("--nages '" + _a.nages + "': NAGES are written as .vtk");
  }
}

// --binary picks binary legacy VTK; other formats by extension.
void write_output(const Args& _a, const hexcut::MeshData& _d) {
  // check_paths() has allowed --binary with .vtk only
  if (_a.binary) hexcut::write_vtk(_a.output, _d, true);
  else hexcut::write_mesh(_a.output, _d);
}

// The command line picks the weights at run time.
struct CliTraits : hexcut::DefaultCutTraits {
  using Weights = hexcut::RuntimeWeights;
};

}  // namespace

int main(int argc, char** argv) {
  const auto t_start = std::chrono::steady_clock::now();
  Args args = parse(argc, argv);
  check_paths(args);
  hexcut::remove_temp_files_on_signal();  // an interrupted run leaves no *.tmp-XXXXXX
  // OpenMesh prints on its own streams (add_face on a non-manifold spot); the run reports in
  // its own lines
  const hexcut::detail::QuietOpenMesh quiet;
  // the file the run is at and what it does with it, for the message when memory runs out
  std::string at_file = args.input, at_doing = "while reading it";
  try {
    // Every file of the run is written to a temporary and renamed only when all are written: a
    // failure anywhere replaces no file and removes the temporaries.
    hexcut::detail::CommitGroup files;
    // wall time of each step around the cut, for the report
    std::vector<std::pair<std::string, double>> io;
    auto t = std::chrono::steady_clock::now();
    auto lap = [&](const char* _name) {
      auto now = std::chrono::steady_clock::now();
      io.emplace_back(_name, std::chrono::duration<double>(now - t).count());
      t = now;
    };
    hexcut::MeshData in = hexcut::read_mesh(args.input);
    at_doing = "while checking its hexes";
    // mirrored hexes (all nine scaled Jacobians negative) are turned over; any other inverted,
    // flat or degenerate hex refuses the run, by number
    const hexcut::InputHexCheck hexes_in = hexcut::check_input_hexes(in);
    if (const auto& bad = hexes_in.unusable)
      throw hexcut::IoError(args.input, "hex " + std::to_string(bad->cell) + " (counted from 0)",
                            bad->what + ": the mesh cannot be cut until it is repaired");
    hexcut::reorient_hexes(in, hexes_in.mirrored);
    const std::size_t mirrored = hexes_in.mirrored.size();
    lap("read_mesh");
    std::vector<hexcut::ToolMesh> tools;
    std::vector<std::string> tool_names;  // per cut: the file, and the shell when split
    for (const auto& tp : args.tools) {
      at_file = tp;
      at_doing = "while reading it";
      hexcut::ToolMesh t = hexcut::read_tool(tp);
      at_doing = "while checking it";
      lap("read_tool");
      // shells of one file that overlap one another mean their union: one cut after the other
      for (auto& s : hexcut::sound_tools<hexcut::CgalKernelT<hexcut::ToolMesh>>(std::move(t), tp, &tool_names))
        tools.push_back(std::move(s));
      lap("check_tool");
    }
    const std::vector<hexcut::GroupName> group_names = in.group_names;  // the mesh keeps no names
    const std::string element_type = in.element_type;                     // nor the deck's hex type
    at_file = args.input;
    at_doing = "while building its topology";
    hexcut::HexMesh mesh = hexcut::to_mesh(std::move(in));  // frees the file data before the topology build
    lap("topology");

    hexcut::CutOptions opt;
    opt.pillow = args.pillow;
    opt.stop_after_nages = args.output.empty();
    opt.check_tool = false;         // checked above, with the file names
    opt.throw_if_invalid = false;   // exit 3 below, or --keep-invalid
    opt.relax.enabled = args.relax;
    opt.refinement.enabled = args.refine;
    opt.pillow_corners = args.pillow_corners;
    opt.provenance = args.provenance;
    if (std::getenv("HEXCUT_DEBUG")) opt.on_debug = [](const std::string& s) { std::fprintf(stderr, "%s\n", s.c_str()); };
    if (args.sweeps >= 0) opt.smoothing.max_sweeps = args.sweeps;
    if (args.delete_depth >= 0) opt.delete_depth = args.delete_depth;
    if (args.thin_wall >= 0) opt.thin_wall = args.thin_wall;
    if (args.min_feature >= 0) opt.min_feature = args.min_feature;
    if (args.work_per_node >= 0) opt.work_per_node = args.work_per_node;
    // progress on a terminal: each stage with the time since the start, once the run has taken
    // a second (scripts reading stderr keep their one line)
    if (!args.quiet && isatty(2))
      opt.on_stage = [t_start](const std::string& s) {
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
        if (el >= 1.0) std::fprintf(stderr, "hexcut: %.1f s: %s\n", el, s.c_str());
      };
    // several tools: one cut after the other, each on the result of the one before
    hexcut::CutReport rep;
    bool changed = false;
    std::vector<std::string> notices;
    for (std::size_t k = 0; k < tools.size(); ++k) {
      at_doing = "while cutting it with " + tool_names[k];
      if (k > 0) mesh.update_topology();
      hexcut::HexCutterT<hexcut::HexMesh, CliTraits> cutter(hexcut::RuntimeWeights{args.lambda, args.a}, opt);
      hexcut::CutReport r = cutter.cut(mesh, tools[k]);
      lap("cut");
      if (!args.nages.empty()) hexcut::write_nages_vtk(args.nages, cutter.nages(), tools[k]);
      if (!r.notice.empty()) notices.push_back(tools.size() > 1 ? tool_names[k] + ": " + r.notice : r.notice);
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
    if (mirrored) {
      const std::string m = std::to_string(mirrored) + " mirrored input hexes reoriented (bottom and top quads swapped)";
      notices.insert(notices.begin(), m);
      rep.notice = rep.notice.empty() ? m : m + "; " + rep.notice;
    }

    if (!args.output.empty()) {
      if (!args.quiet && rep.valid)  // an invalid run says one line, below
        for (const auto& n : notices) std::fprintf(stderr, "hexcut: notice: %s\n", n.c_str());
      if (rep.valid || args.keep_invalid) {
        at_file = args.output;
        at_doing = "while writing it";
        mesh.release_topology();  // not needed to write; keeps the peak memory down
        hexcut::MeshData out = hexcut::to_data(mesh);
        out.group_names = group_names;
        out.element_type = element_type;
        // the new boundary as sets: cut_surface, cut_face_<k>, cut_curve_<k>, pillow_layer
        if (args.provenance) hexcut::add_cut_sets(out);
        if (!rep.valid) {
          hexcut::DataArray flag{"hexcut_invalid", 1, true, std::vector<double>(out.hexes.size(), 0.0)};
          for (int c : rep.invalid_cells) if (c >= 0 && std::size_t(c) < out.hexes.size()) flag.values[c] = 1.0;
          out.cell_data.push_back(std::move(flag));
        }
        write_output(args, out);
      }
    }
    lap("write");
    if (!args.report.empty()) {
      hexcut::CutReport with_io = rep;
      with_io.io_seconds = io;
      hexcut::write_text_file(args.report, hexcut::to_json(with_io));
    }
    files.commit_all();
    if (!rep.valid) {
      std::fprintf(stderr, "hexcut: %s%s\n", rep.invalid_reason.c_str(),
                   args.keep_invalid && !args.output.empty() ? " (written with --keep-invalid; bad hexes flagged in hexcut_invalid)" : "");
      return 3;
    }
    if (!args.quiet && !args.output.empty() && !rep.unchanged)
      std::printf("hexcut: %zu -> %zu hexes, scaled Jacobian min %.3f avg %.3f, %zu inverted, %zu relaxed, %.2f s\n",
                  rep.n_hex_in, rep.n_hex_out, rep.quality.min, rep.quality.avg, rep.quality.inverted, rep.relaxed.size(),
                  rep.seconds_total);
    if (args.min_sj >= 0 && !args.output.empty() && rep.quality.count > 0 && rep.quality.min < args.min_sj) {
      std::fprintf(stderr, "hexcut: the least scaled Jacobian %.4g is below --min-sj %g (%s written)\n", rep.quality.min,
                   args.min_sj, args.output.c_str());
      return 1;
    }
    return 0;
  } catch (const std::bad_alloc&) {
    // one line naming the file, not the exception's name
    std::fprintf(stderr, "hexcut: %s: out of memory %s\n", at_file.c_str(), at_doing.c_str());
    return 2;
  } catch (const std::exception& e) {
    // the commit group has removed the temporaries; no file was replaced
    const std::string msg = hexcut::detail::one_line(e.what());  // a file's bytes may be in it
    std::fprintf(stderr, "hexcut: %s\n", msg.c_str());
    return 2;
  }
}
