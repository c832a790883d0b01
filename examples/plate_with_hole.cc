// plate-with-hole [--d D] [--n N] [--out DIR] [--ccx PROGRAM] [--expect SIGMA --tol REL]
//
// The end-to-end check that a cut mesh is usable by a solver: cut a hole of diameter D (0.3) at
// (1.5, 0.5) through a structured plate W = 1 (y) by L = 3 (x) by t = 0.1 (z) of N (24) hexes
// across its width, write an Abaqus deck (DIR/plate.inp) with the cut's `cut_surface` set and
// the boundary-condition sets, run CalculiX (`ccx`) for linear static tension and print the peak
// nodal sigma_xx on the hole wall and the stress concentration factor Kt.
//
// Load case (the one the reference values below were converged for): E = 1, nu = 0.3, unit
// traction on x = 3, u_x = 0 on x = 0, u_y = 0 at (0, 0.5, 0) and u_z = 0 at (0, 0, 0) and
// (0, 1, 0), which remove the rigid-body modes and nothing else.
//
// With --expect SIGMA --tol REL the program exits 1 when the peak differs from SIGMA by more
// than REL (relative). Exit 2: bad usage, or ccx missing or failed; 3: the cut was not valid.
#include <hexcut/hexcut.hh>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/stat.h>

namespace {

struct Args {
  double d = 0.3;
  int n = 24;
  std::string out = "plate_with_hole";
  std::string ccx = "ccx";
  double expect = 0, tol = 0;
};

[[noreturn]] void fail(int _code, const std::string& _msg) {
  std::fprintf(stderr, "plate-with-hole: %s\n", _msg.c_str());
  std::exit(_code);
}

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    std::string s = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) fail(2, "option " + s + " needs a value");
      return argv[++i];
    };
    if (s == "--d") a.d = std::atof(value().c_str());
    else if (s == "--n") a.n = std::atoi(value().c_str());
    else if (s == "--out") a.out = value();
    else if (s == "--ccx") a.ccx = value();
    else if (s == "--expect") a.expect = std::atof(value().c_str());
    else if (s == "--tol") a.tol = std::atof(value().c_str());
    else fail(2, "unknown option " + s + " (usage: plate-with-hole [--d D] [--n N] [--out DIR] [--ccx PROGRAM] [--expect SIGMA --tol REL])");
  }
  if (!(a.d > 0 && a.d < 0.8)) fail(2, "--d must lie in (0, 0.8)");
  if (a.n < 4 || a.n > 200) fail(2, "--n must lie in [4, 200]");
  return a;
}

/// Structured plate [0, 3] x [0, 1] x [0, t]: n hexes across the width, square in plan.
hexcut::MeshData plate(int _n, double _t) {
  const int nx = 3 * _n, ny = _n, nz = std::max(2, int(std::lround(_t * _n)));
  hexcut::MeshData m;
  auto id = [&](int i, int j, int k) { return (k * (ny + 1) + j) * (nx + 1) + i; };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) m.points.emplace_back(3.0 * i / nx, 1.0 * j / ny, _t * k / nz);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        m.hexes.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
                           id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)});
  return m;
}

/// Closed, outward faceted cylinder along z through the plate (beyond both faces), 256 sides:
/// its facets stay within 2e-5 d of the round hole.
hexcut::ToolMesh cylinder(double _cx, double _cy, double _r, double _z0, double _z1) {
  hexcut::ToolMesh t;
  const int n = 256;
  std::vector<hexcut::ToolMesh::VertexHandle> lo, hi;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * i / n;
    lo.push_back(t.add_vertex({_cx + _r * std::cos(a), _cy + _r * std::sin(a), _z0}));
    hi.push_back(t.add_vertex({_cx + _r * std::cos(a), _cy + _r * std::sin(a), _z1}));
  }
  auto c0 = t.add_vertex({_cx, _cy, _z0}), c1 = t.add_vertex({_cx, _cy, _z1});
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    t.add_face(lo[i], lo[j], hi[j]);
    t.add_face(lo[i], hi[j], hi[i]);
    t.add_face(c0, lo[j], lo[i]);
    t.add_face(c1, hi[i], hi[j]);
  }
  return t;
}

/// Peak SXX over the given 0-based nodes, from the ASCII .frd of ccx (nodal stresses).
double peak_sxx(const std::string& _frd, const std::vector<int>& _nodes, std::size_t _n_nodes) {
  std::ifstream in(_frd);
  if (!in) fail(2, "ccx wrote no " + _frd);
  std::vector<double> sxx(_n_nodes, std::nan(""));
  std::string line;
  bool stress = false;
  while (std::getline(in, line)) {
    if (line.rfind(" -4  STRESS", 0) == 0) { stress = true; continue; }
    if (!stress) continue;
    if (line.rfind(" -3", 0) == 0) break;
    if (line.rfind(" -1", 0) != 0 || line.size() < 25) continue;
    const long id = std::atol(line.substr(3, 10).c_str());
    if (id >= 1 && std::size_t(id) <= _n_nodes) sxx[id - 1] = std::atof(line.substr(13, 12).c_str());
  }
  double best = -1e300;
  for (int v : _nodes) if (std::isfinite(sxx[v])) best = std::max(best, sxx[v]);
  if (best == -1e300) fail(2, "no nodal stress for the hole wall in " + _frd);
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  const Args a = parse(argc, argv);
  const double W = 1.0, t = 0.1;
  hexcut::MeshData in = plate(a.n, t);
  hexcut::HexMesh mesh = hexcut::to_mesh(in);
  hexcut::HexCutter<> cutter;
  cutter.options().throw_if_invalid = false;  // exit 3 below instead
  hexcut::CutReport rep;
  try {
    rep = cutter.cut(mesh, cylinder(1.5, 0.5, 0.5 * a.d, -t, 2 * t));
  } catch (const hexcut::Error& e) {
    fail(2, e.what());
  }
  if (!rep.valid) fail(3, "the cut did not reach a valid mesh");
  hexcut::MeshData out = hexcut::to_data(mesh);
  hexcut::add_cut_sets(out);  // cut_surface (side and node set), cut_face_k, cut_curve_k, pillow_layer

  // Boundary-condition sets; the plate's outer faces are untouched by the cut, so exact tests hold.
  auto nearest = [&](double x, double y, double z) {
    int best = 0;
    for (std::size_t i = 0; i < out.points.size(); ++i)
      if ((out.points[i] - hexcut::Vec3(x, y, z)).norm() < (out.points[best] - hexcut::Vec3(x, y, z)).norm()) best = int(i);
    return best;
  };
  hexcut::NodeSet x0{"fixed_x0", {}};
  for (std::size_t i = 0; i < out.points.size(); ++i) if (std::abs(out.points[i][0]) < 1e-9) x0.nodes.push_back(int(i));
  out.node_sets.push_back(x0);
  out.node_sets.push_back({"fix_y", {nearest(0, 0.5 * W, 0)}});
  out.node_sets.push_back({"fix_z", {nearest(0, 0, 0), nearest(0, W, 0)}});
  hexcut::SideSet load{"load_x3", {}};
  for (const auto& sd : hexcut::boundary_sides(out)) {
    bool all = true;
    for (int i : hexcut::hex_side_nodes()[sd[1]]) all = all && std::abs(out.points[out.hexes[sd[0]][i]][0] - 3.0) < 1e-9;
    if (all) load.sides.push_back(sd);
  }
  out.side_sets.push_back(load);
  const hexcut::NodeSet* wall = nullptr;
  for (const auto& s : out.node_sets) if (s.name == "cut_surface") wall = &s;
  if (!wall || wall->nodes.empty()) fail(3, "the cut has no cut_surface node set");

  ::mkdir(a.out.c_str(), 0777);
  hexcut::write_inp(a.out + "/mesh.inp", out);
  // written as every hexcut file is: a scratch file created exclusively, then renamed
  try {
    hexcut::write_text_file(a.out + "/plate.inp",
                            "*INCLUDE, INPUT=mesh.inp\n"
                            "*MATERIAL, NAME=UNIT\n*ELASTIC\n1.0, 0.3\n"
                            "*SOLID SECTION, ELSET=EALL, MATERIAL=UNIT\n"
                            "*STEP\n*STATIC\n"
                            "*BOUNDARY\nfixed_x0, 1, 1, 0.0\nfix_y, 2, 2, 0.0\nfix_z, 3, 3, 0.0\n"
                            "*DSLOAD\nload_x3, P, -1.0\n"  // negative pressure: unit traction outward
                            "*NODE FILE\nS\n*END STEP\n");
  } catch (const hexcut::IoError& e) {
    fail(2, e.what());
  }
  const std::string cmd = "cd '" + a.out + "' && '" + a.ccx + "' -i plate > ccx.log 2>&1";
  if (std::system(cmd.c_str()) != 0) fail(2, "ccx failed (see " + a.out + "/ccx.log)");
  const double peak = peak_sxx(a.out + "/plate.frd", wall->nodes, out.points.size());
  const double kt_net = peak * (W - a.d) / W;  // unit traction: nominal gross stress 1
  std::size_t wall_faces = 0;
  for (const auto& s : out.side_sets) if (s.name == "cut_surface") wall_faces = s.sides.size();
  std::printf("plate-with-hole: d = %g, %zu hexes (min scaled Jacobian %.3f), cut_surface %zu faces / %zu nodes\n",
              a.d, rep.n_hex_out, rep.quality.min, wall_faces, wall->nodes.size());
  std::printf("peak sigma_xx on the hole wall %.4f, Kt_gross %.4f, Kt_net %.4f\n", peak, peak, kt_net);
  if (a.expect > 0) {
    const double rel = peak / a.expect - 1.0;
    std::printf("reference %.4f: off %+.2f %% (tolerance %.2f %%)\n", a.expect, 100 * rel, 100 * a.tol);
    if (std::abs(rel) > a.tol) return 1;
  }
  return 0;
}
