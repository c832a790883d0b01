// The readers' bounds and the writers' scratch files (issue 27): Exodus dimensions, counts and
// data checked against the file before anything is allocated, and never a line printed by the
// netCDF or Exodus libraries; deck *INCLUDEs inside the deck's folder only; set, surface and
// data-block amplification refused; scratch files created exclusively, whatever is planted at
// the names a writer may try.
#include <doctest/doctest.h>

#include <hexcut/Core/Generators.hh>
#include <hexcut/Core/HexMeshIO.hh>
#include <hexcut/Cut/internal/BoundaryModel.hh>
#include <hexcut/IO/ReadMesh.hh>

#include <csignal>
#include <cstdio>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#if defined(HEXCUT_WITH_EXODUS)
#include <netcdf.h>
#endif

namespace fs = std::filesystem;
using hexcut::IoError;
using hexcut::MeshData;

namespace {

fs::path bounds_dir() {
  struct Dir {
    fs::path path;
    Dir() {
      std::random_device rd;
      path = fs::temp_directory_path() / ("hexcut_test_bounds_" + std::to_string(rd()));
      fs::create_directories(path);
    }
    ~Dir() {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  };
  static Dir dir;
  return dir.path;
}
std::string at(const std::string& _name) { return (bounds_dir() / _name).string(); }
std::string put(const std::string& _name, const std::string& _text) {
  const std::string p = at(_name);
  fs::create_directories(fs::path(p).parent_path());
  std::ofstream(p, std::ios::binary) << _text;
  return p;
}
std::string slurp(const std::string& _path) {
  std::ifstream f(_path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}
/// The message of the IoError `_f` throws ("" when it throws none).
std::string error_of(const std::function<void()>& _f) {
  try {
    _f();
  } catch (const IoError& e) {
    return e.what();
  }
  return "";
}
/// What `_f` writes on file descriptor 2 (C libraries print there, not on std::cerr).
std::string stderr_of(const std::function<void()>& _f) {
  const std::string p = at("stderr.txt");
  std::fflush(stderr);
  const int saved = ::dup(2);
  const int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  ::dup2(fd, 2);
  ::close(fd);
  auto restore = [&] { std::fflush(stderr); ::dup2(saved, 2); ::close(saved); };
  try {
    _f();
  } catch (...) {
    restore();
    throw;
  }
  restore();
  return slurp(p);
}
/// Files in `_dir`, names only, sorted.
std::vector<std::string> listing(const fs::path& _dir) {
  std::vector<std::string> v;
  for (const auto& e : fs::directory_iterator(_dir)) v.push_back(e.path().filename().string());
  std::sort(v.begin(), v.end());
  return v;
}

const char* const unit_cube_nodes = "*NODE\n1, 0, 0, 0\n2, 1, 0, 0\n3, 1, 1, 0\n4, 0, 1, 0\n5, 0, 0, 1\n6, 1, 0, 1\n7, 1, 1, 1\n8, 0, 1, 1\n";
const char* const one_hex = "*ELEMENT, TYPE=C3D8, ELSET=EALL\n1, 1, 2, 3, 4, 5, 6, 7, 8\n";

}  // namespace

// --- Exodus ------------------------------------------------------------------------------------

#if defined(HEXCUT_WITH_EXODUS)
namespace {
/// A small netCDF file in Exodus's layout, written with the netCDF API: `_dims` (name, length),
/// then every variable of `_ints` and `_reals` (name, dimension names, values: none written when
/// empty, which HDF5 then reads as fill), with elem_type HEX8 on connectK.
struct NcVar {
  std::string name;
  std::vector<std::string> dims;
  std::vector<long long> ints;
  std::vector<double> reals;
  bool real = false;
};
std::string write_nc(const std::string& _name, int _format, const std::vector<std::pair<std::string, std::size_t>>& _dims,
                     const std::vector<NcVar>& _vars) {
  const std::string p = at(_name);
  int id = -1;
  REQUIRE(nc_create(p.c_str(), _format | NC_CLOBBER, &id) == NC_NOERR);
  std::map<std::string, int> dim;
  for (const auto& [n, len] : _dims) REQUIRE(nc_def_dim(id, n.c_str(), len, &dim[n]) == NC_NOERR);
  std::vector<int> ids;
  for (const auto& v : _vars) {
    std::vector<int> d;
    for (const auto& n : v.dims) d.push_back(dim.at(n));
    int vid = -1;
    REQUIRE(nc_def_var(id, v.name.c_str(), v.real ? NC_DOUBLE : NC_INT, int(d.size()), d.data(), &vid) == NC_NOERR);
    if (v.name.rfind("connect", 0) == 0) REQUIRE(nc_put_att_text(id, vid, "elem_type", 4, "HEX8") == NC_NOERR);
    ids.push_back(vid);
  }
  REQUIRE(nc_enddef(id) == NC_NOERR);
  for (std::size_t k = 0; k < _vars.size(); ++k) {
    if (!_vars[k].ints.empty()) REQUIRE(nc_put_var_longlong(id, ids[k], _vars[k].ints.data()) == NC_NOERR);
    if (!_vars[k].reals.empty()) REQUIRE(nc_put_var_double(id, ids[k], _vars[k].reals.data()) == NC_NOERR);
  }
  REQUIRE(nc_close(id) == NC_NOERR);
  return p;
}
/// The unit cube as one HEX8 block, with `_connect_len` as its element count dimension.
std::string cube_nc(const std::string& _name, int _format, std::size_t _nodes_dim = 8, std::size_t _connect_len = 1) {
  const std::vector<double> x = {0, 1, 1, 0, 0, 1, 1, 0}, y = {0, 0, 1, 1, 0, 0, 1, 1}, z = {0, 0, 0, 0, 1, 1, 1, 1};
  const bool data = _nodes_dim == 8 && _connect_len == 1;
  std::vector<long long> conn = {1, 2, 3, 4, 5, 6, 7, 8};
  return write_nc(_name, _format,
                  {{"num_dim", 3}, {"num_nodes", _nodes_dim}, {"num_elem", 1}, {"num_el_blk", 1},
                   {"num_el_in_blk1", _connect_len}, {"num_nod_per_el1", 8}},
                  {{"coordx", {"num_nodes"}, {}, _nodes_dim == 8 ? x : std::vector<double>{}, true},
                   {"coordy", {"num_nodes"}, {}, _nodes_dim == 8 ? y : std::vector<double>{}, true},
                   {"coordz", {"num_nodes"}, {}, _nodes_dim == 8 ? z : std::vector<double>{}, true},
                   {"eb_prop1", {"num_el_blk"}, {1}, {}, false},
                   {"connect1", {"num_el_in_blk1", "num_nod_per_el1"}, data ? conn : std::vector<long long>{}, {}, false}});
}
}  // namespace

TEST_CASE("io: Exodus through netCDF: the cube reads in every netCDF format") {
  for (int format : {NC_CLASSIC_MODEL, NC_64BIT_OFFSET, NC_64BIT_DATA, NC_NETCDF4}) {
    CAPTURE(format);
    const std::string p = cube_nc("cube_" + std::to_string(format) + ".exo", format);
    const MeshData m = hexcut::read_mesh(p);
    CHECK(m.points.size() == 8);
    REQUIRE(m.hexes.size() == 1);
    CHECK(m.hexes[0] == std::array<int, 8>{0, 1, 2, 3, 4, 5, 6, 7});
    CHECK(m.group_names.size() == 1);
  }
}

TEST_CASE("io: Exodus dimensions beyond an int are refused before any read (once a SIGSEGV)") {
  // netCDF-4 keeps a dimension of 2^32 + 5 without its data: the Exodus library's int count
  // became 5 and its read of the whole variable overran the buffer
  const std::string p = cube_nc("huge_block.exo", NC_NETCDF4, 8, (std::size_t(1) << 32) + 5);
  std::string msg;
  const std::string printed = stderr_of([&] { msg = error_of([&] { hexcut::read_mesh(p); }); });
  CHECK(msg == p + ": dimension num_el_in_blk1: 4294967301 is too large (hexcut indexes with int)");
  CHECK(printed == "");
}

TEST_CASE("io: Exodus data a file declares but cannot hold is refused before it is allocated") {
  // 2^26 nodes declared, no coordinate written: HDF5 would read 1.5 GB of fill values
  const std::string p = cube_nc("fill_nodes.exo", NC_NETCDF4, std::size_t(1) << 26, 1);
  const std::string size = std::to_string(fs::file_size(p));
  CHECK(error_of([&] { hexcut::read_mesh(p); }) ==
        p + ": variable coordx: 536870912 bytes of data (67108864 values), more than the file's " + size + " bytes can hold");
  // a classic file declaring blocks without their ids
  const std::string q = write_nc("no_ids.exo", NC_64BIT_OFFSET, {{"num_dim", 3}, {"num_el_blk", 2147483647}}, {});
  CHECK(error_of([&] { hexcut::read_mesh(q); }) ==
        q + ": blocks: no variable eb_prop1 for the ids of the 2147483647 blocks of dimension num_el_blk");
}

TEST_CASE("io: a classic netCDF header is walked with every count bounded by the bytes left") {
  // CDF-1, no records, a dimension list claiming 2^31 - 1 dimensions in a 16-byte file
  const std::string p = put("lying_header.exo", std::string("CDF\x01\0\0\0\0\0\0\0\x0A\x7f\xff\xff\xff", 16));
  CHECK(error_of([&] { hexcut::read_mesh(p); }) ==
        p + ": header byte 16: bad netCDF header: dimension count 2147483647 cannot fit in the 0 bytes left");
  const std::string q = put("not_netcdf.exo", "hello, world\n");
  CHECK(error_of([&] { hexcut::read_mesh(q); }) == q + ": open: not an Exodus II file (neither netCDF classic nor netCDF-4/HDF5)");
  const std::string r = put("short_hdf5.exo", std::string("\x89HDF", 4));
  CHECK(error_of([&] { hexcut::read_mesh(r); }) == r + ": open: truncated netCDF-4 (HDF5) file");
  const std::string e = put("empty.exo", "");
  CHECK(error_of([&] { hexcut::read_mesh(e); }) == e + ": open: empty file");
}

TEST_CASE("io: the netCDF and Exodus libraries never print: one IoError line is all") {
  // a netCDF-4 file cut short: the Exodus library printed three lines of its own (one of them
  // wrong: "a netcdf library that does not support netcdf-4") before hexcut's
  const std::string whole = slurp(cube_nc("to_cut.exo", NC_NETCDF4));
  for (std::size_t keep : {std::size_t(4), std::size_t(8), std::size_t(100), whole.size() / 2}) {
    CAPTURE(keep);
    const std::string p = put("cut_nc4.exo", whole.substr(0, keep));
    std::string msg;
    CHECK(stderr_of([&] { msg = error_of([&] { hexcut::read_mesh(p); }); }) == "");
    CHECK(msg.rfind(p + ": ", 0) == 0);
    CHECK(msg.find('\n') == std::string::npos);
  }
}

TEST_CASE("io: a netCDF-4 file is read in a child process: its crash, its hang and its refusal are one IoError here") {
  const std::string p = at("child.exo");
  CHECK(error_of([&] {
    hexcut::detail::read_in_child(p, 10, [] {
      std::raise(SIGSEGV);
      return MeshData{};
    });
  }) == p + ": open: corrupt netCDF-4 (HDF5) file: the HDF5 library crashed reading it (signal 11)");
  CHECK(error_of([&] {
    hexcut::detail::read_in_child(p, 1, [] {
      ::sleep(5);
      return MeshData{};
    });
  }) == p + ": open: corrupt netCDF-4 (HDF5) file: the HDF5 library did not finish reading it in 1 s");
  CHECK(error_of([&] { hexcut::detail::read_in_child(p, 10, [&]() -> MeshData { throw IoError(p, "block 3", "why"); }); }) ==
        p + ": block 3: why");
  // the mesh comes back whole: points, hexes, arrays, names, sets, the element type
  MeshData m = hexcut::make_grid(2, 2, 1);
  m.point_data = {{"T", 1, false, std::vector<double>(m.points.size(), 0.5)}};
  m.cell_data = {{"gmsh:physical", 1, true, {1, 2, 1, 2}}, {"s", 2, false, {1, 2, 3, 4, 5, 6, 7, 8}}};
  m.group_names = {{3, 1, "steel"}, {2, -4, ""}};
  m.node_sets = {{"n", {0, 5}}};
  m.element_sets = {{"e", {3}}};
  m.side_sets = {{"s", {{0, 0}, {3, 5}}}};
  m.element_type = "C3D8R";
  const MeshData r = hexcut::detail::read_in_child(p, 10, [&] { return m; });
  CHECK(r.points == m.points);
  CHECK(r.hexes == m.hexes);
  REQUIRE(r.cell_data.size() == 2);
  CHECK((r.cell_data[1].name == "s" && r.cell_data[1].n_components == 2 && r.cell_data[1].values == m.cell_data[1].values));
  CHECK(r.cell_data[0].integral);
  REQUIRE(r.group_names.size() == 2);
  CHECK((r.group_names[1].dim == 2 && r.group_names[1].tag == -4 && r.group_names[1].name.empty()));
  CHECK(r.node_sets[0].nodes == m.node_sets[0].nodes);
  CHECK(r.element_sets[0].cells == m.element_sets[0].cells);
  CHECK(r.side_sets[0].sides == m.side_sets[0].sides);
  CHECK(r.element_type == "C3D8R");
  // and bytes cut short are refused, not read past
  const std::string wire = hexcut::detail::MeshDataWire::pack(m);
  CHECK(error_of([&] { hexcut::detail::MeshDataWire::unpack(p, wire.substr(0, wire.size() / 2)); }) ==
        p + ": open: the child process that read the file sent a malformed mesh");
}

TEST_CASE("io: Exodus nodal variables of meshio's layout (time, nodes, components) read as one array") {
  const std::vector<double> x = {0, 1, 1, 0, 0, 1, 1, 0}, y = {0, 0, 1, 1, 0, 0, 1, 1}, z = {0, 0, 0, 0, 1, 1, 1, 1};
  std::vector<double> u;
  for (int i = 0; i < 8; ++i) for (int k = 0; k < 3; ++k) u.push_back(10 * i + k);
  const std::string p = write_nc("meshio_vector.exo", NC_NETCDF4,
                                 {{"num_dim", 3}, {"num_nodes", 8}, {"num_elem", 1}, {"num_el_blk", 1}, {"num_el_in_blk1", 1},
                                  {"num_nod_per_el1", 8}, {"time_step", 1}, {"num_nod_var", 1}, {"three", 3}},
                                 {{"coordx", {"num_nodes"}, {}, x, true}, {"coordy", {"num_nodes"}, {}, y, true},
                                  {"coordz", {"num_nodes"}, {}, z, true}, {"eb_prop1", {"num_el_blk"}, {4}, {}, false},
                                  {"connect1", {"num_el_in_blk1", "num_nod_per_el1"}, {1, 2, 3, 4, 5, 6, 7, 8}, {}, false},
                                  {"vals_nod_var1", {"time_step", "num_nodes", "three"}, {}, u, true}});
  const MeshData m = hexcut::read_mesh(p);
  REQUIRE(m.point_data.size() == 1);
  CHECK(m.point_data[0].name == "nodal_1");
  CHECK(m.point_data[0].n_components == 3);
  CHECK(m.point_data[0].values == u);
}
#endif

// --- scratch files -----------------------------------------------------------------------------

TEST_CASE("io: every writer creates its scratch files exclusively: links at every name it may try change nothing") {
  MeshData m = hexcut::make_grid(2, 1, 1);
  std::vector<std::string> exts = {".vtk", ".vtu", ".msh", ".inp"};
  if (hexcut::exodus_available()) exts.push_back(".exo");
  for (const std::string& ext : exts) {
    for (int planted : {hexcut::detail::scratch_attempts, hexcut::detail::scratch_attempts / 2}) {
      CAPTURE(ext);
      CAPTURE(planted);
      const fs::path dir = bounds_dir() / ("scratch" + ext + std::to_string(planted));
      fs::create_directories(dir);
      const std::string out = (dir / ("out" + ext)).string(), victim = (dir / "victim.txt").string();
      std::ofstream(victim) << "VICTIM\n";
      // the names the writer will try: reseed, and draw the same numbers from a copy
      hexcut::detail::scratch_random().seed(20240627);
      std::mt19937_64 next = hexcut::detail::scratch_random();
      std::vector<std::string> links;
      for (int i = 0; i < planted; ++i) {
        const std::uint64_t r = next();
        for (const char* tag : {".tmp-", ".exo-tmp-"}) {
          const std::string n = hexcut::detail::scratch_name(out, tag, r);
          fs::create_symlink(victim, n);
          links.push_back(fs::path(n).filename().string());
        }
      }
      links.push_back("victim.txt");
      std::sort(links.begin(), links.end());
      const std::string msg = error_of([&] { hexcut::write_mesh(out, m); });
      CHECK(slurp(victim) == "VICTIM\n");
      if (planted == hexcut::detail::scratch_attempts) {  // every name taken: refused, nothing written
        CHECK(msg == out + ": open: " +
                         (ext == ".exo" ? "cannot create a scratch file beside it: every name tried was taken"
                                        : "cannot create temporary file: File exists"));
        CHECK(listing(dir) == links);
      } else {  // the first free name is used, and only the output is left
        CHECK(msg == "");
        links.push_back("out" + ext);
        std::sort(links.begin(), links.end());
        CHECK(listing(dir) == links);
        CHECK(hexcut::read_mesh(out).hexes.size() == m.hexes.size());
      }
    }
  }
}

// --- decks -------------------------------------------------------------------------------------

TEST_CASE("io: INP *INCLUDE is read in place from the deck's folder, nested, whatever the working folder") {
  put("deck/main.inp", std::string("*HEADING\n") + unit_cube_nodes + "*INCLUDE, INPUT=elements.inp\n*INCLUDE, INPUT=sub/sets.inp\n");
  put("deck/elements.inp", one_hex);
  put("deck/sub/sets.inp", "*NSET, NSET=bottom\n1, 2, 3, 4\n*INCLUDE, INPUT=sub/surface.inp\n");
  put("deck/sub/surface.inp", "*SURFACE, NAME=base, TYPE=ELEMENT\nEALL, S1\n");
  const MeshData m = hexcut::read_mesh(at("deck/main.inp"));
  REQUIRE(m.hexes.size() == 1);
  REQUIRE(m.node_sets.size() == 1);
  CHECK(m.node_sets[0].name == "bottom");
  CHECK(m.node_sets[0].nodes == std::vector<int>{0, 1, 2, 3});
  REQUIRE(m.side_sets.size() == 1);
  CHECK(m.side_sets[0].sides == std::vector<std::array<int, 2>>{{0, 0}});
  // an error inside an included file names that file and its line
  put("deck/bad_main.inp", std::string(unit_cube_nodes) + "*INCLUDE, INPUT=bad_part.inp\n");
  put("deck/bad_part.inp", "*ELEMENT, TYPE=C3D8\n1, 1, 2, 3, 4, 5, 6, 7, 9\n");
  const std::string part = (fs::canonical(bounds_dir()) / "deck" / "bad_part.inp").string();
  CHECK(error_of([&] { hexcut::read_mesh(at("deck/bad_main.inp")); }) == part + ": line 2: element 1: node 9 is not defined");
}

TEST_CASE("io: INP *INCLUDE outside the deck's folder, in a cycle, too deep or from memory is refused with the line") {
  const std::string folder = fs::canonical(bounds_dir()).string() + "/inc";
  put("outside.inp", one_hex);
  put("inc/up.inp", std::string(unit_cube_nodes) + "*INCLUDE, INPUT=../outside.inp\n");
  CHECK(error_of([&] { hexcut::read_mesh(at("inc/up.inp")); }) ==
        at("inc/up.inp") + ": line 10: *INCLUDE, INPUT=../outside.inp: resolves to " + fs::canonical(bounds_dir()).string() +
            "/outside.inp, outside the deck's folder " + folder + "; refused");
  put("inc/system.inp", std::string(unit_cube_nodes) + "*INCLUDE, INPUT=/etc/passwd\n");
  CHECK(error_of([&] { hexcut::read_mesh(at("inc/system.inp")); }) ==
        at("inc/system.inp") + ": line 10: *INCLUDE, INPUT=/etc/passwd: resolves to /etc/passwd, outside the deck's folder " + folder +
            "; refused");
  // a link inside the folder to a file outside it: refused after the link is followed
  fs::create_symlink(at("outside.inp"), at("inc/link.inp"));
  put("inc/via_link.inp", std::string(unit_cube_nodes) + "*INCLUDE, INPUT=link.inp\n");
  CHECK(error_of([&] { hexcut::read_mesh(at("inc/via_link.inp")); }).find("outside the deck's folder") != std::string::npos);
  // a cycle: a.inp includes b.inp includes a.inp
  put("inc/a.inp", std::string(unit_cube_nodes) + one_hex + "*INCLUDE, INPUT=b.inp\n");
  put("inc/b.inp", "*INCLUDE, INPUT=a.inp\n");
  CHECK(error_of([&] { hexcut::read_mesh(at("inc/a.inp")); }) ==
        folder + "/b.inp: line 1: *INCLUDE, INPUT=a.inp: includes " + folder + "/a.inp, which is already being read (a cycle)");
  // nine deep
  for (int k = 0; k < 10; ++k) put("inc/d" + std::to_string(k) + ".inp", "*INCLUDE, INPUT=d" + std::to_string(k + 1) + ".inp\n");
  CHECK(error_of([&] { hexcut::read_mesh(at("inc/d0.inp")); }) ==
        folder + "/d8.inp: line 1: *INCLUDE, INPUT=d9.inp: includes nested more than 8 deep");
  CHECK(error_of([&] { hexcut::read_inp_data("mem.inp", std::string(unit_cube_nodes) + "*INCLUDE, INPUT=x.inp\n"); }) ==
        "mem.inp: line 10: *INCLUDE, INPUT=x.inp: a deck read from memory has no folder to include from");
  CHECK(error_of([&] { hexcut::read_mesh(at("inc/missing_include.inp")); }).find("no such file") != std::string::npos);
  put("inc/missing.inp", std::string(unit_cube_nodes) + "*INCLUDE, INPUT=nowhere.inp\n");
  CHECK(error_of([&] { hexcut::read_mesh(at("inc/missing.inp")); }) ==
        at("inc/missing.inp") + ": line 10: *INCLUDE, INPUT=nowhere.inp: cannot open file: no such file");
}

TEST_CASE("io: INP hexahedra are the C3D8 family: C3D8, C3D8R, C3D8H, C3D8RH, C3D8I, C3D8IH, kept on output") {
  for (const char* type : {"C3D8", "C3D8R", "C3D8H", "C3D8RH", "C3D8I", "C3D8IH"}) {
    CAPTURE(type);
    const std::string p = put(std::string("type_") + type + ".inp", std::string(unit_cube_nodes) + "*ELEMENT, TYPE=" + type + "\n1, 1, 2, 3, 4, 5, 6, 7, 8\n");
    const MeshData m = hexcut::read_mesh(p);
    CHECK(m.element_type == type);
    const std::string q = at(std::string("type_") + type + "_out.inp");
    hexcut::write_mesh(q, m);
    CHECK(slurp(q).find(std::string("*ELEMENT, TYPE=") + type + ",") != std::string::npos);
  }
  const std::string p = put("type_c3d8t.inp", std::string(unit_cube_nodes) + "*ELEMENT, TYPE=C3D8T\n1, 1, 2, 3, 4, 5, 6, 7, 8\n");
  CHECK(error_of([&] { hexcut::read_mesh(p); }) ==
        p + ": line 10: element type 'C3D8T' is not a hexahedron (C3D8, C3D8R, C3D8H, C3D8RH, C3D8I, C3D8IH)");
}

TEST_CASE("io: INP surfaces and sets that repeat a whole set cannot grow past the deck's size") {
  // A line naming a whole element set adds all of it: a short deck repeating such lines grew
  // to gigabytes. All sets and surfaces together hold at most 64 entries per node and element
  // and 2^20 besides: here 1049152, the ELSET=EALL entry and 1049151 of the surface lines
  std::string deck = std::string(unit_cube_nodes) + one_hex + "*SURFACE, NAME=s, TYPE=ELEMENT\n";
  for (int k = 0; k < 1049200; ++k) deck += "EALL, S1\n";
  const std::string p = put("amp.inp", deck);
  CHECK(error_of([&] { hexcut::read_mesh(p); }) ==
        p + ": line 1049164: the deck's sets and surfaces grow too large: more than 1049152 entries for 8 nodes and 1 elements");
}

// --- the other readers -------------------------------------------------------------------------

TEST_CASE("io: a mesh without hexahedra is refused in every format") {
  // gmsh 2-D triangles (meshio's ex17 is such a file): no hexes, not an empty cut
  const std::string msh = put("triangles.msh",
                              "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n$EndNodes\n"
                              "$Elements\n2\n1 2 2 0 1 1 2 3\n2 2 2 0 1 1 3 4\n$EndElements\n");
  CHECK(error_of([&] { hexcut::read_mesh(msh); }) == msh + ": no hexahedra in the mesh");
  const std::string vtk = put("no_cells.vtk", "# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 1 double\n0 0 0\n"
                                              "CELLS 0 0\nCELL_TYPES 0\n");
  CHECK(error_of([&] { hexcut::read_mesh(vtk); }) == vtk + ": no hexahedra in the mesh");
}

TEST_CASE("io: MSH data blocks spread over every entity cannot multiply the file's size") {
  // 1000 $NodeData blocks of one entry and 1000 components each: 8 nodes x 10^6 values
  std::string f = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n8\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n5 0 0 1\n6 1 0 1\n7 1 1 1\n8 0 1 1\n"
                  "$EndNodes\n$Elements\n1\n1 5 2 0 1 1 2 3 4 5 6 7 8\n$EndElements\n";
  std::string one = " 1";
  for (int k = 0; k < 1000; ++k) one += " 0";
  for (int b = 0; b < 1000; ++b) f += "$NodeData\n1\n\"d" + std::to_string(b) + "\"\n0\n3\n0\n1000\n1\n" + one + "\n$EndNodeData\n";
  const std::string p = put("spread.msh", f);
  const std::string msg = error_of([&] { hexcut::read_mesh(p); });
  CHECK(msg.find("the data blocks spread over") != std::string::npos);
  CHECK(msg.find("more than the file's " + std::to_string(f.size()) + " bytes can hold") != std::string::npos);
}

TEST_CASE("io: VTU appended arrays cannot share bytes to multiply the file's size") {
  // two point arrays at the same offset of an appended block that holds one
  std::string head =
      "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt32\">\n"
      "<UnstructuredGrid><Piece NumberOfPoints=\"8\" NumberOfCells=\"1\">\n"
      "<PointData><DataArray type=\"Float64\" Name=\"a\" format=\"appended\" offset=\"0\"/>"
      "<DataArray type=\"Float64\" Name=\"b\" format=\"appended\" offset=\"0\"/></PointData>\n"
      "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1</DataArray></Points>\n"
      "<Cells><DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 1 2 3 4 5 6 7</DataArray>"
      "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">8</DataArray>"
      "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">12</DataArray></Cells>\n"
      "</Piece></UnstructuredGrid>\n<AppendedData encoding=\"raw\">_";
  std::string block(4 + 64, '\0');
  block[0] = 64;
  const std::string p = put("shared_bytes.vtu", head + block + "\n</AppendedData></VTKFile>\n");
  CHECK(error_of([&] { hexcut::read_mesh(p); }).find(": b: the appended arrays take 136 bytes, more than the 95 of the appended block") !=
        std::string::npos);
}

TEST_CASE("io: integral arrays beyond an int keep their values through the mesh") {
  // an Exodus variable of whole numbers up to 2e10 (fuzz_exodus): cast to an int property, UB
  MeshData m = hexcut::make_grid(2, 1, 1);
  m.cell_data = {{"id", 1, true, {2.147483648e10, 7}}, {"small", 1, true, {-3, 4}}};
  const MeshData r = hexcut::to_data(hexcut::to_mesh(m));
  REQUIRE(r.cell_data.size() == 2);
  for (const auto& a : r.cell_data) {
    CAPTURE(a.name);
    CHECK(a.values == (a.name == "id" ? std::vector<double>{2.147483648e10, 7} : std::vector<double>{-3, 4}));
    CHECK(a.integral == (a.name == "small"));
  }
}

TEST_CASE("io: the boundary model of a mesh with a non-manifold spot prints nothing (OpenMesh would)") {
  // two hexes sharing one edge only: their boundary triangles cannot all be linked
  MeshData d;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) d.points.emplace_back(i, j, k);
  auto id = [](int i, int j, int k) { return i + 3 * j + 9 * k; };
  d.hexes.push_back({id(0, 0, 0), id(1, 0, 0), id(1, 1, 0), id(0, 1, 0), id(0, 0, 1), id(1, 0, 1), id(1, 1, 1), id(0, 1, 1)});
  d.hexes.push_back({id(1, 1, 0), id(2, 1, 0), id(2, 2, 0), id(1, 2, 0), id(1, 1, 1), id(2, 1, 1), id(2, 2, 1), id(1, 2, 1)});
  const hexcut::HexMesh m = hexcut::to_mesh(d);
  std::size_t n = 0;
  CHECK(stderr_of([&] { n = hexcut::build_boundary_model(m).surface.n_faces(); }) == "");
  CHECK(n == 24);
}
