// Mesh file readers and writers: round trips, hand-written files, and every kind of bad input.
#include <doctest/doctest.h>

#include <hexcut/IO/ReadMesh.hh>

#include "../shared_data.hh"

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <sstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using hexcut::DataArray;
using hexcut::IoError;
using hexcut::MeshData;
using hexcut::Vec3;

namespace {

/// A fresh directory for this run's files, removed when the test program exits.
fs::path io_dir() {
  struct Dir {
    fs::path path;
    Dir() {
      std::random_device rd;
      path = fs::temp_directory_path() / ("hexcut_test_io_" + std::to_string(rd()));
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

std::string io_path(const std::string& _name) { return (io_dir() / _name).string(); }

std::string put(const std::string& _name, const std::string& _content) {
  std::string p = io_path(_name);
  std::ofstream f(p, std::ios::binary);
  f.write(_content.data(), std::streamsize(_content.size()));
  return p;
}

std::string slurp(const std::string& _path) {
  std::ifstream f(_path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

/// nx*ny*nz hexes on a grid with awkward coordinates (non-representable decimals, -0, a
/// subnormal, huge and tiny magnitudes) so that round trips really test bit-exactness.
MeshData make_grid(int _nx, int _ny, int _nz) {
  MeshData m;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> jitter(-1e-3, 1e-3);
  auto id = [&](int i, int j, int k) { return (k * (_ny + 1) + j) * (_nx + 1) + i; };
  for (int k = 0; k <= _nz; ++k)
    for (int j = 0; j <= _ny; ++j)
      for (int i = 0; i <= _nx; ++i)
        m.points.emplace_back(i / 3.0 + jitter(rng), j * 0.1 + jitter(rng), k * 3.141592653589793 + jitter(rng));
  m.points[0] = Vec3(-0.0, 4.9406564584124654e-324, 1e-300);
  m.points[1][1] = 1.7976931348623157e308 / 1e10;
  for (int k = 0; k < _nz; ++k)
    for (int j = 0; j < _ny; ++j)
      for (int i = 0; i < _nx; ++i)
        m.hexes.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
                           id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)});
  const size_t np = m.points.size(), nc = m.hexes.size();
  DataArray pid{"node id", 1, true, {}}, disp{"displacement", 3, false, {}};
  for (size_t i = 0; i < np; ++i) {
    pid.values.push_back(double(i) * 1000 - 7);
    for (int k = 0; k < 3; ++k) disp.values.push_back(std::sqrt(double(i + 1) * (k + 2)) * 1e-7);
  }
  DataArray region{"region", 1, true, {}}, temp{"temperature", 1, false, {}};
  DataArray big{"big ids", 2, true, {}};
  for (size_t c = 0; c < nc; ++c) {
    region.values.push_back(double(c % 4) - 1);
    temp.values.push_back(293.15 + double(c) / 7.0);
    big.values.push_back(5e9 + double(c));
    big.values.push_back(-double(c));
  }
  m.point_data = {pid, disp};
  m.cell_data = {region, temp, big};
  return m;
}

bool same_bits(const std::vector<Vec3>& _a, const std::vector<Vec3>& _b) {
  if (_a.size() != _b.size()) return false;
  for (size_t i = 0; i < _a.size(); ++i)
    if (std::memcmp(_a[i].data(), _b[i].data(), 3 * sizeof(double)) != 0) return false;
  return true;
}
bool same_bits(const std::vector<double>& _a, const std::vector<double>& _b) {
  if (_a.size() != _b.size()) return false;
  for (size_t i = 0; i < _a.size(); ++i)
    if (std::memcmp(&_a[i], &_b[i], sizeof(double)) != 0) {
      INFO("value " << i << ": " << _a[i] << " vs " << _b[i]);
      CHECK(false);
      return false;
    }
  return true;
}

const DataArray* find(const std::vector<DataArray>& _arrays, const std::string& _name) {
  for (const auto& a : _arrays)
    if (a.name == _name) return &a;
  return nullptr;
}

void check_same_arrays(const std::vector<DataArray>& _want, const std::vector<DataArray>& _got) {
  for (const auto& w : _want) {
    const DataArray* g = find(_got, w.name);
    INFO("array " << w.name);
    REQUIRE(g != nullptr);
    CHECK(g->n_components == w.n_components);
    CHECK(g->integral == w.integral);
    if (w.integral) CHECK(g->values == w.values);  // integers: -0 comes back as 0
    else CHECK(same_bits(g->values, w.values));
  }
}

/// `_f` must throw an IoError naming `_path`, whose location starts with `_where` ("line ",
/// "byte ", "open", or an exact "line 5"), and whose reason contains `_reason`.
void check_io_error(const std::function<void()>& _f, const std::string& _path, const std::string& _where,
                    const std::string& _reason) {
  try {
    _f();
    FAIL("no IoError for " << _path << " (expected " << _where << ": " << _reason << ")");
  } catch (const IoError& e) {
    INFO("message: " << std::string(e.what()));
    CHECK(e.file() == _path);
    CHECK(std::string(e.what()).rfind(_path + ": ", 0) == 0);
    if (_where.back() == ' ') {
      CHECK(e.where().rfind(_where, 0) == 0);
      CHECK(e.where().size() > _where.size());
    } else CHECK(e.where() == _where);
    CHECK(e.reason().find(_reason) != std::string::npos);
    CHECK(std::string(e.what()).find('\n') == std::string::npos);
  }
}

/// Reads `_content` as a file named `_name` and expects the given error.
void bad_vtk(const std::string& _name, const std::string& _content, const std::string& _where,
             const std::string& _reason) {
  std::string p = put(_name, _content);
  check_io_error([&] { hexcut::read_vtk(p); }, p, _where, _reason);
}
void bad_msh(const std::string& _name, const std::string& _content, const std::string& _where,
             const std::string& _reason) {
  std::string p = put(_name, _content);
  check_io_error([&] { hexcut::read_msh(p); }, p, _where, _reason);
}

// One unit cube, hand-written in each format; the pieces let tests break one thing at a time.
const char* k_cube_points =
    "POINTS 8 double\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n";
const char* k_vtk_head = "# vtk DataFile Version 3.0\ncube\nASCII\nDATASET UNSTRUCTURED_GRID\n";

std::string vtk_cube(const std::string& _cells = "CELLS 1 9\n8 0 1 2 3 4 5 6 7\n",
                     const std::string& _types = "CELL_TYPES 1\n12\n", const std::string& _tail = "") {
  return std::string(k_vtk_head) + k_cube_points + _cells + _types + _tail;
}

std::string msh41_cube(const std::string& _elements) {
  return "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
         "$Nodes\n1 8 1 8\n3 1 0 8\n1\n2\n3\n4\n5\n6\n7\n8\n"
         "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n$EndNodes\n" +
         _elements;
}

// Big-endian binary pieces for hand-built binary VTK files.
template <class T>
void be(std::string& _s, T _v) {
  hexcut::detail::append_be<T>(_s, _v);
}

/// The 8 corners of the unit cube as big-endian floats: the POINTS data of the hand-built
/// binary VTK files.
void append_unit_cube_be(std::string& _s) {
  const float xyz[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  for (const auto& x : xyz)
    for (float v : x) be<float>(_s, v);
}

} // namespace

TEST_SUITE("io") {

TEST_CASE("io: VTK ASCII round trip is bit-exact, with data arrays") {
  MeshData m = make_grid(3, 2, 2);
  std::string p = io_path("rt_ascii.vtk");
  hexcut::write_vtk(p, m);
  MeshData r = hexcut::read_vtk(p);
  CHECK(same_bits(r.points, m.points));
  CHECK(r.hexes == m.hexes);
  check_same_arrays(m.point_data, r.point_data);
  check_same_arrays(m.cell_data, r.cell_data);
  CHECK(slurp(p).find("\n12\n") != std::string::npos);  // cell type 12
  // No temporary file left behind.
  for (const auto& e : fs::directory_iterator(io_dir()))
    CHECK(e.path().string().find(".tmp-") == std::string::npos);
}

TEST_CASE("io: VTK BINARY round trip is bit-exact, with data arrays") {
  MeshData m = make_grid(2, 3, 2);
  std::string p = io_path("rt_binary.vtk");
  hexcut::write_vtk(p, m, true);
  CHECK(slurp(p).find("BINARY\n") != std::string::npos);
  MeshData r = hexcut::read_vtk(p);
  CHECK(same_bits(r.points, m.points));
  CHECK(r.hexes == m.hexes);
  check_same_arrays(m.point_data, r.point_data);
  check_same_arrays(m.cell_data, r.cell_data);
}

TEST_CASE("io: MSH 4.1 round trip is bit-exact, with data arrays and physical tags") {
  MeshData m = make_grid(3, 3, 1);
  DataArray phys{"gmsh:physical", 1, true, {}};
  for (size_t c = 0; c < m.hexes.size(); ++c) phys.values.push_back(c % 3 == 0 ? 7 : 12);
  m.cell_data.push_back(phys);
  // named groups: the used volume ones are written, an unused one and a surface one are not
  m.group_names = {{3, 7, "steel core"}, {3, 12, "rubber"}, {3, 99, "unused"}, {2, 7, "fixed_bottom"}};
  DataArray id{"cell_id", 1, true, {}};
  for (size_t c = 0; c < m.hexes.size(); ++c) id.values.push_back(double(c));
  m.cell_data.push_back(id);
  std::string p = io_path("rt.msh");
  hexcut::write_msh(p, m);
  std::string text = slurp(p);
  CHECK(text.rfind("$MeshFormat\n4.1 0 8\n", 0) == 0);
  // Element tags count up in file order (meshio takes elements in file order and data by
  // position; gmsh goes by tag): the cells come back grouped by entity, each with its data.
  {
    std::istringstream in(text.substr(text.find("$Elements\n")));
    std::string line;
    std::getline(in, line);
    std::getline(in, line);
    long long next = 1;
    bool in_order = true;
    while (std::getline(in, line) && line != "$EndElements") {
      std::istringstream ls(line);
      long long a = 0, b = 0, c = 0, d = 0;
      ls >> a >> b >> c;
      if (ls >> d && ls.peek() != EOF) { in_order = in_order && a == next; ++next; }  // an element line (9 numbers)
    }
    CHECK(in_order);
    CHECK(next - 1 == (long long)m.hexes.size());
  }
  MeshData r = hexcut::read_msh(p);
  CHECK(same_bits(r.points, m.points));
  std::vector<size_t> order;  // entity 1 (physical 7) first, each in input order
  for (size_t c = 0; c < m.hexes.size(); ++c) if (c % 3 == 0) order.push_back(c);
  for (size_t c = 0; c < m.hexes.size(); ++c) if (c % 3 != 0) order.push_back(c);
  REQUIRE(r.hexes.size() == m.hexes.size());
  for (size_t k = 0; k < order.size(); ++k) CHECK(r.hexes[k] == m.hexes[order[k]]);
  check_same_arrays(m.point_data, r.point_data);
  CHECK(text.find("$PhysicalNames\n2\n3 7 \"steel core\"\n3 12 \"rubber\"\n$EndPhysicalNames\n$Entities") != std::string::npos);
  REQUIRE(r.group_names.size() == 2);
  CHECK(r.group_names[0].name == "steel core");
  CHECK(r.group_names[1].tag == 12);
  const DataArray* rp = find(r.cell_data, "gmsh:physical");
  REQUIRE(rp);
  for (size_t k = 0; k < order.size(); ++k) CHECK(rp->values[k] == phys.values[order[k]]);
  const DataArray* rid = find(r.cell_data, "cell_id");  // $ElementData, keyed by tag
  REQUIRE(rid);
  for (size_t k = 0; k < order.size(); ++k) CHECK(rid->values[k] == double(order[k]));
  // One volume entity per physical tag; the reader adds the entity tags.
  const DataArray* geo = find(r.cell_data, "gmsh:geometrical");
  REQUIRE(geo);
  for (size_t k = 0; k < order.size(); ++k) CHECK(geo->values[k] == (order[k] % 3 == 0 ? 1 : 2));
  // Writing it again keeps those entities (geometrical tags consistent with physical ones).
  std::string p2 = io_path("rt2.msh");
  hexcut::write_msh(p2, r);
  MeshData r2 = hexcut::read_msh(p2);
  CHECK(same_bits(r2.points, m.points));
  check_same_arrays(r.cell_data, r2.cell_data);
}

TEST_CASE("io: read_mesh and write_mesh dispatch on the extension") {
  MeshData m = make_grid(1, 1, 2);
  for (std::string ext : {".vtk", ".msh", ".VTK"}) {
    std::string p = io_path("dispatch" + ext);
    hexcut::write_mesh(p, m);
    MeshData r = hexcut::read_mesh(p);
    CHECK(same_bits(r.points, m.points));
    CHECK(r.hexes == m.hexes);
  }
  CHECK(slurp(io_path("dispatch.msh")).rfind("$MeshFormat", 0) == 0);
  CHECK(slurp(io_path("dispatch.vtk")).rfind("# vtk DataFile", 0) == 0);
  std::string p = put("dispatch.stl", "solid x\nendsolid x\n");
  check_io_error([&] { hexcut::read_mesh(p); }, p, "file name", "unknown extension '.stl'");
  check_io_error([&] { hexcut::write_mesh(io_path("noext"), m); }, io_path("noext"), "file name",
                 "no extension");
  CHECK(!fs::exists(io_path("noext")));
}

TEST_CASE("io: VTK 5.1 layout, SCALARS/VECTORS/FIELD, types and METADATA") {
  std::string s = "# vtk DataFile Version 5.1\nvtk output\nASCII\nDATASET UNSTRUCTURED_GRID\n"
                  "POINTS 8 float\n0 0 0 1 0 0 1 1 0 0 1 0\n0 0 1 1 0 1 1 1 1 0 1 1\n"
                  "CELLS 2 8\nOFFSETS vtktypeint64\n0 8\nCONNECTIVITY vtktypeint64\n0 1 2 3 4 5 6 7\n"
                  "CELL_TYPES 1\n12\n\n"
                  "CELL_DATA 1\nSCALARS mat%20id int 1\nLOOKUP_TABLE default\n5\n"
                  "VECTORS flux double\n1.5 -2 3e-3\n"
                  "METADATA\nINFORMATION 0\n\n"
                  "POINT_DATA 8\nSCALARS t float\nLOOKUP_TABLE default\n0 1 2 3 4 5 6 7.5\n"
                  "FIELD FieldData 2\nflags 1 8 unsigned_char\n1 0 1 0 1 0 1 255\n"
                  "ids 2 8 vtkIdType\n0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15\n";
  std::string p = put("io_v51.vtk", s);
  MeshData m = hexcut::read_vtk(p);
  REQUIRE(m.points.size() == 8);
  REQUIRE(m.hexes.size() == 1);
  CHECK(m.hexes[0] == std::array<int, 8>{0, 1, 2, 3, 4, 5, 6, 7});
  CHECK(m.points[6] == Vec3(1, 1, 1));
  REQUIRE(m.cell_data.size() == 2);
  CHECK(m.cell_data[0].name == "mat id");
  CHECK(m.cell_data[0].integral);
  CHECK(m.cell_data[0].values == std::vector<double>{5});
  CHECK(m.cell_data[1].name == "flux");
  CHECK(!m.cell_data[1].integral);
  CHECK(m.cell_data[1].n_components == 3);
  CHECK(m.cell_data[1].values == std::vector<double>{1.5, -2, 3e-3});
  REQUIRE(m.point_data.size() == 3);
  CHECK(m.point_data[0].values[7] == 7.5);
  CHECK(m.point_data[1].name == "flags");
  CHECK(m.point_data[1].integral);
  CHECK(m.point_data[1].values[7] == 255);
  CHECK(m.point_data[2].n_components == 2);
  CHECK(m.point_data[2].values[15] == 15);
}

TEST_CASE("io: binary VTK 5.1 layout built by hand") {
  std::string s = "# vtk DataFile Version 5.1\nx\nBINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS 8 float\n";
  append_unit_cube_be(s);
  s += "\nCELLS 2 8\nOFFSETS vtktypeint64\n";
  be<int64_t>(s, 0);
  be<int64_t>(s, 8);
  s += "\nCONNECTIVITY vtktypeint64\n";
  for (int64_t i : {4, 5, 6, 7, 0, 1, 2, 3}) be<int64_t>(s, i);
  s += "\nCELL_TYPES 1\n";
  be<int32_t>(s, 12);
  s += "\nCELL_DATA 1\nSCALARS id long 1\nLOOKUP_TABLE default\n";
  be<int64_t>(s, -3);
  s += "\n";
  std::string p = put("io_v51_bin.vtk", s);
  MeshData m = hexcut::read_vtk(p);
  REQUIRE(m.hexes.size() == 1);
  CHECK(m.hexes[0] == std::array<int, 8>{4, 5, 6, 7, 0, 1, 2, 3});
  CHECK(m.points[5] == Vec3(1, 0, 1));
  REQUIRE(m.cell_data.size() == 1);
  CHECK(m.cell_data[0].values == std::vector<double>{-3});
  CHECK(m.cell_data[0].integral);
}

TEST_CASE("io: binary CELLS whose size is too small for its count never read past the file") {
  // 2 cells but CELLS size 9: one cell's numbers, and the file ends right after them (the
  // reader used to read the second count beyond the buffer)
  std::string s = "# vtk DataFile Version 3.0\nx\nBINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS 8 float\n";
  append_unit_cube_be(s);
  s += "\nCELLS 2 9\n";
  for (int32_t i : {8, 0, 1, 2, 3, 4, 5, 6, 7}) be<int32_t>(s, i);
  bad_vtk("io_cells_short.vtk", s, "byte ", "cell 1: the CELLS size 9 is used up by the 1 cell before it");
}

TEST_CASE("io: MSH 2.2 written by hand") {
  // Sparse node tags, boundary elements (point, line, triangle, quad) skipped, physical and
  // elementary tags, elements out of tag order.
  std::string s = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n"
                  "$PhysicalNames\n1\n3 9 \"steel\"\n$EndPhysicalNames\n"
                  "$Nodes\n12\n"
                  "10 0 0 0\n20 1 0 0\n30 1 1 0\n40 0 1 0\n50 0 0 1\n60 1 0 1\n70 1 1 1\n80 0 1 1\n"
                  "90 0 0 2\n100 1 0 2\n110 1 1 2\n120 0 1 2\n$EndNodes\n"
                  "$Elements\n6\n"
                  "1 15 2 0 1 10\n"
                  "2 1 2 0 1 10 20\n"
                  "3 2 2 0 1 10 20 30\n"
                  "4 3 2 4 1 10 20 30 40\n"
                  "9 5 2 9 3 50 60 70 80 90 100 110 120\n"
                  "7 5 3 8 2 0 10 20 30 40 50 60 70 80\n"
                  "$EndElements\n"
                  "$ElementData\n1\n\"heat\"\n1\n0.0\n3\n0\n1\n2\n9 2.5\n7 -1\n$EndElementData\n";
  std::string p = put("io_hand22.msh", s);
  MeshData m = hexcut::read_msh(p);
  REQUIRE(m.points.size() == 12);
  CHECK(m.points[1] == Vec3(1, 0, 0));  // node tag 20 -> index 1
  CHECK(m.points[11] == Vec3(0, 1, 2));
  REQUIRE(m.hexes.size() == 2);
  CHECK(m.hexes[0] == std::array<int, 8>{0, 1, 2, 3, 4, 5, 6, 7});  // element 7 comes first
  CHECK(m.hexes[1] == std::array<int, 8>{4, 5, 6, 7, 8, 9, 10, 11});
  const DataArray* phys = find(m.cell_data, "gmsh:physical");
  const DataArray* geo = find(m.cell_data, "gmsh:geometrical");
  const DataArray* heat = find(m.cell_data, "heat");
  REQUIRE(phys);
  REQUIRE(geo);
  REQUIRE(heat);
  CHECK(phys->integral);
  CHECK(phys->values == std::vector<double>{8, 9});
  CHECK(geo->values == std::vector<double>{2, 3});
  REQUIRE(m.group_names.size() == 1);  // $PhysicalNames
  CHECK(m.group_names[0].dim == 3);
  CHECK(m.group_names[0].tag == 9);
  CHECK(m.group_names[0].name == "steel");
  CHECK(heat->values == std::vector<double>{-1, 2.5});
  CHECK(!heat->integral);
}

TEST_CASE("io: MSH 4.1 written by hand") {
  std::string s = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
                  "$Entities\n0 0 1 2\n"
                  "1 0 0 0 1 1 0 1 3 0\n"
                  "5 0 0 0 1 1 1 1 42 1 1\n"
                  "6 0 0 1 1 1 2 0 0\n"
                  "$EndEntities\n"
                  "$Nodes\n2 12 1 120\n"
                  "2 1 0 4\n10\n20\n30\n40\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
                  "3 5 0 8\n50\n60\n70\n80\n90\n100\n110\n120\n"
                  "0 0 1\n1 0 1\n1 1 1\n0 1 1\n0 0 2\n1 0 2\n1 1 2\n0 1 2\n$EndNodes\n"
                  "$Elements\n3 3 1 3\n"
                  "2 1 3 1\n1 10 20 30 40\n"
                  "3 5 5 1\n2 10 20 30 40 50 60 70 80\n"
                  "3 6 5 1\n3 50 60 70 80 90 100 110 120\n"
                  "$EndElements\n"
                  "$NodeData\n1\n\"u\"\n1\n0\n3\n0\n3\n2\n10 1 2 3\n120 4 5 6\n$EndNodeData\n";
  std::string p = put("io_hand41.msh", s);
  MeshData m = hexcut::read_msh(p);
  REQUIRE(m.points.size() == 12);
  REQUIRE(m.hexes.size() == 2);
  CHECK(m.hexes[1] == std::array<int, 8>{4, 5, 6, 7, 8, 9, 10, 11});
  const DataArray* phys = find(m.cell_data, "gmsh:physical");
  const DataArray* geo = find(m.cell_data, "gmsh:geometrical");
  REQUIRE(phys);
  REQUIRE(geo);
  CHECK(phys->values == std::vector<double>{42, 0});
  CHECK(geo->values == std::vector<double>{5, 6});
  REQUIRE(m.point_data.size() == 1);
  CHECK(m.point_data[0].n_components == 3);
  CHECK(m.point_data[0].integral);  // every value an integer: MSH has no types
  CHECK(m.point_data[0].values[0] == 1);
  CHECK(m.point_data[0].values[33] == 4);
  CHECK(m.point_data[0].values[3] == 0);  // nodes without a value get 0
}

TEST_CASE("io: binary MSH 2.2 and 4.1 built by hand") {
  auto raw = [](std::string& _s, auto _v) { _s.append(reinterpret_cast<const char*>(&_v), sizeof _v); };
  const double xyz[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  {
    std::string s = "$MeshFormat\n2.2 1 8\n";
    raw(s, int32_t(1));
    s += "\n$EndMeshFormat\n$Nodes\n8\n";
    for (int i = 0; i < 8; ++i) {
      raw(s, int32_t(i + 1));
      for (double v : xyz[i]) raw(s, v);
    }
    s += "\n$EndNodes\n$Elements\n2\n";
    for (int32_t v : {3, 1, 2, 1, 4, 1, 1, 2, 3, 4}) raw(s, v);  // a quad: type 3, 1 element, 2 tags
    for (int32_t v : {5, 1, 2, 2, 11, 1, 1, 2, 3, 4, 5, 6, 7, 8}) raw(s, v);
    s += "\n$EndElements\n";
    std::string p = put("io_bin22.msh", s);
    MeshData m = hexcut::read_msh(p);
    REQUIRE(m.hexes.size() == 1);
    CHECK(m.hexes[0] == std::array<int, 8>{0, 1, 2, 3, 4, 5, 6, 7});
    CHECK(m.points[6] == Vec3(1, 1, 1));
    CHECK(find(m.cell_data, "gmsh:physical")->values == std::vector<double>{11});
    // Cut inside the binary node data.
    std::string pc = put("io_bin22_cut.msh", s.substr(0, 100));
    check_io_error([&] { hexcut::read_msh(pc); }, pc, "byte ", "cannot fit");
  }
  {
    std::string s = "$MeshFormat\n4.1 1 8\n";
    raw(s, int32_t(1));
    s += "\n$EndMeshFormat\n$Entities\n";
    for (uint64_t v : {0, 0, 0, 1}) raw(s, v);
    raw(s, int32_t(3));
    for (int k = 0; k < 6; ++k) raw(s, double(k > 2));
    raw(s, uint64_t(1));
    raw(s, int32_t(77));
    raw(s, uint64_t(0));
    s += "\n$EndEntities\n$Nodes\n";
    for (uint64_t v : {1, 8, 1, 8}) raw(s, v);
    for (int32_t v : {3, 3, 0}) raw(s, v);
    raw(s, uint64_t(8));
    for (uint64_t i = 1; i <= 8; ++i) raw(s, i);
    for (const auto& x : xyz)
      for (double v : x) raw(s, v);
    s += "\n$EndNodes\n$Elements\n";
    for (uint64_t v : {1, 1, 1, 1}) raw(s, v);
    for (int32_t v : {3, 3, 5}) raw(s, v);
    raw(s, uint64_t(1));
    for (uint64_t v : {1, 8, 7, 6, 5, 4, 3, 2, 1}) raw(s, v);
    s += "\n$EndElements\n";
    std::string p = put("io_bin41.msh", s);
    MeshData m = hexcut::read_msh(p);
    REQUIRE(m.hexes.size() == 1);
    CHECK(m.hexes[0] == std::array<int, 8>{7, 6, 5, 4, 3, 2, 1, 0});
    CHECK(find(m.cell_data, "gmsh:physical")->values == std::vector<double>{77});
    CHECK(find(m.cell_data, "gmsh:geometrical")->values == std::vector<double>{3});
    // Absurd node count in binary: fails at once.
    std::string a = s;
    size_t at = a.find("$Nodes\n") + 7 + 8;
    uint64_t huge = 999999999999ull;
    std::memcpy(&a[at], &huge, 8);
    std::string pa = put("io_bin41_huge.msh", a);
    check_io_error([&] { hexcut::read_msh(pa); }, pa, "byte ", "node count 999999999999");
  }
}

TEST_CASE("io: missing and empty files") {
  std::string missing = io_path("does_not_exist.vtk");
  check_io_error([&] { hexcut::read_vtk(missing); }, missing, "open", "cannot open file");
  check_io_error([&] { hexcut::read_msh(missing); }, missing, "open", "cannot open file");
  check_io_error([&] { hexcut::read_mesh(missing); }, missing, "open", "cannot open file");
  std::string dir = io_dir().string();
  check_io_error([&] { hexcut::read_vtk(dir); }, dir, "open", "not a regular file");
  bad_vtk("empty.vtk", "", "line 1", "empty file");
  bad_msh("empty.msh", "", "line 1", "empty file");
  bad_vtk("blank.vtk", "\n\n", "line 1", "not a legacy VTK file");
  bad_msh("blank.msh", "   \n\n", "line 3", "not a gmsh MSH file");
}

TEST_CASE("io: truncated files fail at every cut") {
  MeshData m = make_grid(3, 3, 3);
  std::string pa = io_path("full_ascii.vtk"), pb = io_path("full_binary.vtk"), pm = io_path("full.msh");
  hexcut::write_vtk(pa, m);
  hexcut::write_vtk(pb, m, true);
  hexcut::write_msh(pm, m);
  struct Case { std::string full; const char* loc; bool msh; };
  for (const Case& c : {Case{slurp(pa), "line ", false}, Case{slurp(pb), "byte ", false}, Case{slurp(pm), "line ", true}}) {
    std::vector<size_t> cuts = {1, 20, 40, 60, 70, 75};
    for (int k = 1; k < 20; ++k) cuts.push_back(c.full.size() * size_t(k) / 20);
    for (size_t cut : cuts) {
      // A cut just before a section keyword leaves a valid, shorter file (the data sections are
      // optional): move such cuts back into the data.
      size_t eol = c.full.find('\n', cut);
      if (eol != std::string::npos && eol + 1 < c.full.size() &&
          ((c.full[eol + 1] >= 'A' && c.full[eol + 1] <= 'Z') || c.full[eol + 1] == '$'))
        cut -= std::min<size_t>(cut, 50);
      REQUIRE(cut + 30 < c.full.size());
      std::string name = std::string("cut_") + (c.msh ? "m" : c.loc[0] == 'b' ? "b" : "a") + std::to_string(cut) +
                         (c.msh ? ".msh" : ".vtk");
      std::string p = put(name, c.full.substr(0, cut));
      auto t0 = std::chrono::steady_clock::now();
      try {
        c.msh ? (void)hexcut::read_msh(p) : (void)hexcut::read_vtk(p);
        FAIL("file cut at byte " << cut << " was accepted: " << p);
      } catch (const IoError& e) {
        INFO(std::string(e.what()));
        CHECK(e.file() == p);
        // Until its third line says BINARY, a binary file is located by lines.
        const bool header = cut < c.full.find("DATASET");
        CHECK(e.where().rfind(header ? "line " : c.loc, 0) == 0);
        CHECK(!e.reason().empty());
      }
      CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(1));
    }
  }
  // Cut inside the binary point data: the exact message.
  std::string full = slurp(pb);
  size_t data = full.find("double\n") + 7;
  std::string pos = "byte " + std::to_string(full.find("POINTS 64"));
  bad_vtk("cut_points.vtk", full.substr(0, data + 100), pos,
          "POINTS count 64 cannot fit in the rest of the file (100 bytes remain)");
  size_t cells = full.find("CELLS 27 243\n");
  bad_vtk("cut_cells.vtk", full.substr(0, cells + 13 + 500), "byte " + std::to_string(cells),
          "CELLS size 243 cannot fit in the rest of the file (500 bytes remain)");
}

TEST_CASE("io: binary garbage") {
  std::mt19937 rng(3);
  for (int t = 0; t < 20; ++t) {
    std::string g(200 + 50 * size_t(t), '\0');
    for (char& ch : g) ch = char(rng());
    std::string pv = put("garbage" + std::to_string(t) + ".vtk", g);
    std::string pm = put("garbage" + std::to_string(t) + ".msh", g);
    try {
      hexcut::read_vtk(pv);
      FAIL("garbage accepted");
    } catch (const IoError& e) {
      CHECK(e.file() == pv);
      CHECK(e.where() == "line 1");
      CHECK(e.reason().find("not a legacy VTK file") != std::string::npos);
    }
    try {
      hexcut::read_msh(pm);
      FAIL("garbage accepted");
    } catch (const IoError& e) {
      CHECK(e.file() == pm);
      CHECK(e.where().rfind("line ", 0) == 0);
      CHECK(e.reason().find("not a gmsh MSH file") != std::string::npos);
    }
  }
  // Garbage after a valid header.
  std::string g = std::string(k_vtk_head) + "POINTS 8 double\n\x01\x02\xff garbage" + std::string(60, ' ') + "\n";
  bad_vtk("garbage_points.vtk", g, "line 6", "expected point coordinate (a number), got '\\x01\\x02\\xff'");
  std::string gb = "# vtk DataFile Version 3.0\nx\nBINARY\nDATASET UNSTRUCTURED_GRID\n\xde\xad\xbe\xef\n";
  bad_vtk("garbage_binary.vtk", gb, "byte 62", "unexpected keyword '\\xde\\xad\\xbe\\xef'");
}

TEST_CASE("io: NaN and infinite coordinates") {
  std::string v = vtk_cube();
  std::string nan = v;
  nan.replace(nan.find("1 1 1\n"), 5, "1 nan 1");
  bad_vtk("nan.vtk", nan, "line 12", "point 6 has a non-finite coordinate");
  std::string inf = v;
  inf.replace(inf.find("0 0 1\n"), 5, "0 0 -inf");
  bad_vtk("inf.vtk", inf, "line 10", "point 4 has a non-finite coordinate");
  std::string huge = v;
  huge.replace(huge.find("1 0 1\n"), 5, "1 0 1e999");
  bad_vtk("overflow.vtk", huge, "line 11", "point 5 has a non-finite coordinate");
  // Binary NaN.
  MeshData m = make_grid(1, 1, 1);
  m.point_data.clear();
  m.cell_data.clear();
  std::string p = io_path("nan_bin.vtk");
  hexcut::write_vtk(p, m, true);
  std::string b = slurp(p);
  size_t data = b.find("double\n") + 7;
  double q = std::numeric_limits<double>::quiet_NaN();
  std::string nanbytes;
  be<double>(nanbytes, q);
  b.replace(data + 3 * 8 * 2 + 8, 8, nanbytes);  // y of point 2
  bad_vtk("nan_bin.vtk", b, "byte " + std::to_string(data + 48), "point 2 has a non-finite coordinate");
  // MSH.
  std::string s = msh41_cube("$Elements\n1 1 1 1\n3 1 5 1\n1 1 2 3 4 5 6 7 8\n$EndElements\n");
  std::string sn = s;
  sn.replace(sn.find("1 1 0\n"), 5, "1 NaN 0");
  bad_msh("nan.msh", sn, "line 17", "point 2 has a non-finite coordinate");
  CHECK_NOTHROW(hexcut::read_msh(put("nan_ok.msh", s)));
  // The writers refuse them too, and leave nothing behind.
  m.points[3][2] = std::numeric_limits<double>::infinity();
  std::string pw = io_path("never_written.vtk");
  check_io_error([&] { hexcut::write_vtk(pw, m); }, pw, "point 3", "non-finite coordinate");
  check_io_error([&] { hexcut::write_msh(pw, m); }, pw, "point 3", "non-finite coordinate");
  CHECK(!fs::exists(pw));
}

TEST_CASE("io: cell indices out of range and repeated") {
  bad_vtk("range.vtk", vtk_cube("CELLS 1 9\n8 0 1 2 3 4 5 6 8\n"), "line 15",
          "cell 0: point index 8 out of range (the file has 8 points)");
  bad_vtk("negidx.vtk", vtk_cube("CELLS 1 9\n8 0 1 2 3 4 5 -6 7\n"), "line 15", "negative point index -6");
  bad_vtk("bigidx.vtk", vtk_cube("CELLS 1 9\n8 0 1 2 3 4 5 6 99999999999\n"), "line 15", "point index 99999999999 out of range");
  bad_vtk("repeat.vtk", vtk_cube("CELLS 1 9\n8 0 1 2 3 4 5 6 2\n"), "line 15",
          "cell 0: point index 2 repeated (nodes 2 and 7)");
  bad_vtk("range51.vtk",
          vtk_cube("CELLS 2 8\nOFFSETS vtktypeint64\n0 8\nCONNECTIVITY vtktypeint64\n0 1 2 3\n4 5 6 70\n"),
          "line 18", "point index 70 out of range");
  // Binary: the location is the byte where the cell starts.
  MeshData m = make_grid(2, 1, 1);
  m.hexes[1][3] = m.hexes[1][5];
  m.cell_data.clear();
  m.point_data.clear();
  std::string p = io_path("repeat_bin.vtk");
  {
    MeshData ok = make_grid(2, 1, 1);
    ok.cell_data.clear();
    ok.point_data.clear();
    hexcut::write_vtk(p, ok, true);
  }
  std::string b = slurp(p);
  size_t cells = b.find("CELLS 2 18\n") + 11;
  std::string v;
  be<int32_t>(v, m.hexes[1][3]);
  b.replace(cells + 36 + 4 + 12, 4, v);
  bad_vtk("repeat_bin.vtk", b, "byte " + std::to_string(cells + 36), "cell 1: point index");
  // MSH: unknown node tag, repeated node.
  bad_msh("range.msh", msh41_cube("$Elements\n1 1 1 1\n3 1 5 1\n1 1 2 3 4 5 6 7 9\n$EndElements\n"), "line 27",
          "element 1 references node tag 9, which is not in $Nodes");
  bad_msh("repeat.msh", msh41_cube("$Elements\n1 1 1 1\n3 1 5 1\n1 1 2 3 4 5 6 1 8\n$EndElements\n"), "line 27",
          "point index 0 repeated (nodes 0 and 6)");
  std::string dup = msh41_cube("$Elements\n1 1 1 1\n3 1 5 1\n1 1 2 3 4 5 6 7 8\n$EndElements\n");
  dup.replace(dup.find("\n8\n"), 3, "\n7\n");
  bad_msh("dupnode.msh", dup, "line 14", "node tag 7 appears twice");
  const std::string fmt = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";
  bad_msh("name_unquoted.msh", fmt + "$PhysicalNames\n1\n3 9 steel\n$EndPhysicalNames\n", "line 6",
          "physical name must be a quoted string on its line, got 'steel'");
  bad_msh("name_dim.msh", fmt + "$PhysicalNames\n1\n4 9 \"x\"\n$EndPhysicalNames\n", "line 6",
          "physical dimension 4 is not 0 to 3");
  bad_msh("name_count.msh", fmt + "$PhysicalNames\n99999\n3 9 \"x\"\n$EndPhysicalNames\n", "line 5",
          "physical name count 99999 cannot fit in the rest of the file");
  // Writers refuse bad indices.
  MeshData w = make_grid(1, 1, 1);
  w.hexes[0][2] = 100;
  std::string pw = io_path("bad_index_out.msh");
  check_io_error([&] { hexcut::write_msh(pw, w); }, pw, "cell 0", "point index 100 out of range");
}

TEST_CASE("io: cells that are not hexahedra") {
  bad_vtk("tets.vtk",
          vtk_cube("CELLS 4 24\n4 0 1 2 4\n4 1 2 3 5\n8 0 1 2 3 4 5 6 7\n4 4 5 6 7\n",
                   "CELL_TYPES 4\n10\n10\n12\n10\n"),
          "line 20", "3 cells of VTK type 10 (tetra); hexcut needs hexahedra (type 12)");
  bad_vtk("mixed.vtk",
          vtk_cube("CELLS 3 16\n4 0 1 2 3\n8 0 1 2 3 4 5 6 7\n1 5\n", "CELL_TYPES 3\n12\n9\n1\n"),
          "line 20", "1 cell of VTK type 1 (vertex), 1 cell of VTK type 9 (quad); hexcut needs hexahedra (type 12)");
  bad_vtk("voxel.vtk", vtk_cube("CELLS 1 9\n8 0 1 3 2 4 5 7 6\n", "CELL_TYPES 1\n11\n"), "line 17",
          "1 cell of VTK type 11 (voxel)");
  bad_vtk("hex7.vtk", vtk_cube("CELLS 1 8\n7 0 1 2 3 4 5 6\n", "CELL_TYPES 1\n12\n"), "line 15",
          "cell 0 is a hexahedron (type 12) with 7 points; a hexahedron has 8");
  bad_msh("tets.msh",
          msh41_cube("$Elements\n3 4 1 4\n2 1 3 1\n1 1 2 3 4\n3 1 4 2\n2 1 2 3 5\n3 1 2 3 6\n"
                     "3 1 6 1\n4 1 2 3 5 6 7\n$EndElements\n"),
          "line 29",
          "2 elements of gmsh type 4 (4-node tetrahedron), 1 element of gmsh type 6 (6-node prism); "
          "hexcut needs hexahedra (gmsh type 5)");
  bad_msh("hex20.msh",
          "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n1 0 0 0\n$EndNodes\n$Elements\n1\n"
          "1 17 0 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1\n$EndElements\n",
          "line 10", "1 element of gmsh type 17 (20-node hexahedron)");
}

TEST_CASE("io: negative counts") {
  bad_vtk("negpoints.vtk", std::string(k_vtk_head) + "POINTS -5 double\n", "line 5", "negative POINTS count -5");
  bad_vtk("negcells.vtk", vtk_cube("CELLS -1 9\n"), "line 14", "negative CELLS count -1");
  bad_vtk("negsize.vtk", vtk_cube("CELLS 1 -9\n"), "line 14", "negative CELLS size -9");
  bad_vtk("negtypes.vtk", vtk_cube("CELLS 1 9\n8 0 1 2 3 4 5 6 7\n", "CELL_TYPES -3\n"), "line 16",
          "negative CELL_TYPES count -3");
  bad_vtk("negcount.vtk", vtk_cube("CELLS 1 9\n-8 0 1 2 3 4 5 6 7\n"), "line 15", "negative point count -8");
  bad_vtk("negdata.vtk", vtk_cube() + "CELL_DATA -1\n", "line 18", "negative CELL_DATA count -1");
  bad_msh("negnodes.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n-1\n$EndNodes\n", "line 5",
          "negative node count -1");
  bad_msh("negelems.msh", msh41_cube("$Elements\n1 -1 1 1\n$EndElements\n"), "line 25", "negative element count -1");
}

TEST_CASE("io: absurd counts fail fast") {
  auto t0 = std::chrono::steady_clock::now();
  bad_vtk("hugepoints.vtk", std::string(k_vtk_head) + "POINTS 999999999999 double\n0 0 0\n", "line 5",
          "POINTS count 999999999999 is too large");
  bad_vtk("manypoints.vtk", std::string(k_vtk_head) + "POINTS 100000000 double\n0 0 0\n", "line 5",
          "POINTS count 100000000 cannot fit in the rest of the file (6 bytes remain)");
  bad_vtk("hugecells.vtk", vtk_cube("CELLS 2000000000 2000000000\n"), "line 14", "cannot fit");
  bad_vtk("hugetypes.vtk", vtk_cube("CELLS 1 9\n8 0 1 2 3 4 5 6 7\n", "CELL_TYPES 1500000000\n12\n"), "line 16",
          "cannot fit");
  bad_vtk("hugeints.vtk", std::string(k_vtk_head) + "POINTS 99999999999999999999999 double\n", "line 5",
          "out of range");
  bad_vtk("hugefield.vtk", vtk_cube() + "CELL_DATA 1\nFIELD f 1\nx 1000000 100000000 double\n1\n", "line 20",
          "FIELD array tuple count 100000000 cannot fit");
  bad_vtk("hugebin.vtk", "# vtk DataFile Version 3.0\nx\nBINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS 50000000 float\nabc",
          "byte 62", "POINTS count 50000000 cannot fit in the rest of the file (3 bytes remain)");
  bad_msh("hugenodes.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n999999999999\n1 0 0 0\n$EndNodes\n",
          "line 5", "node count 999999999999 is too large");
  bad_msh("hugeblocks.msh", "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1000000 1 1 1\n", "line 5",
          "node block count 1000000 cannot fit");
  CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(2));
}

TEST_CASE("io: other malformed VTK") {
  bad_vtk("polydata.vtk", "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\n", "line 4",
          "DATASET POLYDATA not supported; hexcut reads UNSTRUCTURED_GRID");
  bad_vtk("format.vtk", "# vtk DataFile Version 3.0\nx\nTEXT\n", "line 3", "line 3 must be ASCII or BINARY");
  bad_vtk("badtype.vtk", std::string(k_vtk_head) + "POINTS 8 quad_float\n", "line 5", "unsupported data type 'quad_float'");
  bad_vtk("nocells.vtk", std::string(k_vtk_head) + k_cube_points, "line 14", "no CELLS section");
  bad_vtk("notypes.vtk", vtk_cube("CELLS 1 9\n8 0 1 2 3 4 5 6 7\n", ""), "line 16", "no CELL_TYPES section");
  bad_vtk("typecount.vtk", vtk_cube("CELLS 1 9\n8 0 1 2 3 4 5 6 7\n", "CELL_TYPES 2\n12 12\n"), "line 16",
          "CELL_TYPES has 2 entries but CELLS has 1");
  bad_vtk("cellsize.vtk", vtk_cube("CELLS 1 10\n8 0 1 2 3 4 5 6 7\n"), "line 14", "CELLS size says 10 numbers");
  bad_vtk("overrun.vtk", vtk_cube("CELLS 1 9\n9 0 1 2 3 4 5 6 7 8\n"), "line 15", "overruns the CELLS size 9");
  bad_vtk("keyword.vtk", vtk_cube() + "BOGUS 3\n", "line 18", "unexpected keyword 'BOGUS'");
  bad_vtk("pointdata.vtk", vtk_cube() + "POINT_DATA 7\nSCALARS s float\n1 2 3 4 5 6 7\n", "line 18",
          "POINT_DATA 7 does not match the 8 points");
  bad_vtk("shortdata.vtk", vtk_cube() + "CELL_DATA 1\nVECTORS v float\n1 2\n", "line 20",
          "VECTORS v: 3 values cannot fit in the rest of the file (4 bytes remain)");
  bad_vtk("shortdata2.vtk", vtk_cube() + "CELL_DATA 1\nVECTORS v float\n1 2          \n", "line 21",
          "unexpected end of file, expected VECTORS v value");
  bad_vtk("badnum.vtk", vtk_cube("CELLS 1 9\n8 0 1 2 3 4 5 6 7.5\n"), "line 15",
          "expected point index (an integer), got '7.5'");
  bad_vtk("offsets.vtk", vtk_cube("CELLS 2 8\nOFFSETS vtktypeint64\n0 9\nCONNECTIVITY vtktypeint64\n0 1 2 3 4 5 6 7\n"),
          "line 16", "offset 9 beyond the connectivity size 8");
}

TEST_CASE("io: other malformed MSH") {
  bad_msh("v40.msh", "$MeshFormat\n4 0 8\n$EndMeshFormat\n", "line 2", "MSH version 4.0 not supported");
  bad_msh("v3.msh", "$MeshFormat\n3.0 0 8\n$EndMeshFormat\n", "line 2", "MSH version '3.0' not supported");
  bad_msh("noend.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n1 0 0 0\n", "line 7",
          "unexpected end of file, expected $EndNodes");
  bad_msh("noelems.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n1 0 0 0\n$EndNodes\n", "line 8",
          "no $Elements section");
  bad_msh("unclosed.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Comments\nhello\n", "line 4",
          "section $Comments has no $EndComments");
  bad_msh("blocks.msh", msh41_cube("$Elements\n1 2 1 2\n3 1 5 1\n1 1 2 3 4 5 6 7 8\n$EndElements\n"), "line 24",
          "$Elements announces 2 elements, its blocks hold 1");
  bad_msh("dupelem.msh",
          msh41_cube("$Elements\n1 2 1 2\n3 1 5 2\n1 1 2 3 4 5 6 7 8\n1 8 7 6 5 4 3 2 1\n$EndElements\n"), "line 28",
          "element tag 1 appears twice");
}

TEST_CASE("io: a failed write leaves no file behind") {
  MeshData m = make_grid(1, 1, 1);
  std::string nodir = (io_dir() / "no_such_dir" / "x.vtk").string();
  check_io_error([&] { hexcut::write_vtk(nodir, m); }, nodir, "open", "cannot create temporary file");
  check_io_error([&] { hexcut::write_msh(nodir, m); }, nodir, "open", "cannot create temporary file");
  // Inconsistent data: the existing file stays as it was, and no temporary is left.
  std::string p = io_path("keep.vtk");
  hexcut::write_vtk(p, m);
  std::string before = slurp(p);
  MeshData bad = m;
  bad.cell_data[0].values.pop_back();
  check_io_error([&] { hexcut::write_vtk(p, bad); }, p, "cell array 'region'", "0 values, expected 1 x 1");
  bad = m;
  bad.point_data[1].n_components = 0;
  check_io_error([&] { hexcut::write_msh(p, bad); }, p, "point array 'displacement'", "n_components 0");
  CHECK(slurp(p) == before);
  for (const auto& e : fs::directory_iterator(io_dir()))
    CHECK(e.path().string().find(".tmp-") == std::string::npos);
}

TEST_CASE("io: a commit group replaces no file unless every write of it succeeded") {
  MeshData m = make_grid(1, 1, 2);
  const std::string a = io_path("group_a.vtk"), b = io_path("group_b.msh");
  auto temps = [] {
    int n = 0;
    for (const auto& e : fs::directory_iterator(io_dir())) n += e.path().string().find(".tmp-") != std::string::npos;
    return n;
  };
  auto registered = [] {
    int n = 0;
    auto& r = hexcut::detail::temp_registry();
    for (int i = 0; i < hexcut::detail::TempRegistry::slots; ++i) n += r.used[i] != 0;
    return n;
  };
  hexcut::write_text_file(a, "earlier a");
  {  // the second write fails: the first file stays as it was, and both temporaries go
    hexcut::detail::CommitGroup g;
    hexcut::write_vtk(a, m);
    CHECK(registered() == 1);  // the written temporary waits for the group, removable on a signal
    MeshData bad = m;
    bad.cell_data[0].values.pop_back();
    CHECK_THROWS_AS(hexcut::write_msh(b, bad), IoError);
  }
  CHECK(slurp(a) == "earlier a");
  CHECK(!fs::exists(b));
  CHECK(temps() == 0);
  CHECK(registered() == 0);
  {  // both succeed: nothing is renamed before commit_all()
    hexcut::detail::CommitGroup g;
    hexcut::write_vtk(a, m);
    hexcut::write_msh(b, m);
    CHECK(slurp(a) == "earlier a");
    CHECK(!fs::exists(b));
    CHECK(temps() == 2);
    g.commit_all();
  }
  CHECK(hexcut::read_vtk(a).hexes.size() == 2);
  CHECK(hexcut::read_msh(b).hexes.size() == 2);
  CHECK(temps() == 0);
  CHECK(registered() == 0);
}

TEST_CASE("shared: io: the public test cases read") {
  HEXCUT_NEEDS_SHARED("cases");
  const fs::path cases = fs::path(HEXCUT_SHARED_DIR) / "cases";
  const std::pair<const char*, size_t> expect[] = {
      {"block_corner", 8000}, {"through_hole", 6912}, {"sphere_pocket", 6912}, {"nut_chamfer", 768}};
  for (const auto& e : fs::directory_iterator(cases)) {
    fs::path mesh = e.path() / "mesh.vtk";
    if (!fs::exists(mesh)) continue;
    INFO(mesh.string());
    MeshData m = hexcut::read_vtk(mesh.string());
    CHECK(!m.points.empty());
    for (const auto& [name, n] : expect)
      if (e.path().filename() == name) CHECK(m.hexes.size() == n);
  }
}

} // TEST_SUITE

// --- Abaqus / CalculiX decks -----------------------------------------------------------------

namespace {
/// The message of the IoError reading _path throws ("" when it reads).
std::string inp_error(const std::string& _name, const std::string& _deck) {
  const std::string p = put(_name, _deck);
  try {
    hexcut::read_inp(p);
  } catch (const hexcut::IoError& e) {
    return e.what();
  }
  return "";
}
const char* const unit_cube_nodes =
    "*NODE\n1, 0, 0, 0\n2, 1, 0, 0\n3, 1, 1, 0\n4, 0, 1, 0\n5, 0, 0, 1\n6, 1, 0, 1\n7, 1, 1, 1\n8, 0, 1, 1\n";
}  // namespace

TEST_CASE("io: INP round trip keeps 13 digits (bits where 20 characters hold them), the element type and every kind of set") {
  MeshData m = make_grid(3, 2, 2);
  m.point_data.clear();
  m.cell_data.clear();
  m.element_type = "C3D8R";
  m.node_sets = {{"fixed", {0, 1, 2, 5}}, {"load nodes", {7}}};
  m.element_sets = {{"core", {0, 3, 4}}};
  m.side_sets = {{"bottom", {{0, 0}, {1, 0}, {2, 0}}}, {"wall", {{5, 3}, {11, 4}}}};
  const std::string p = io_path("rt.inp");
  hexcut::write_inp(p, m);
  const MeshData r = hexcut::read_inp(p);
  REQUIRE(r.points.size() == m.points.size());
  for (std::size_t i = 0; i < m.points.size(); ++i)
    for (int k = 0; k < 3; ++k) CHECK(std::abs(r.points[i][k] - m.points[i][k]) <= 5e-13 * std::abs(m.points[i][k]));
  CHECK(same_bits({r.points[0]}, {m.points[0]}));  // -0, the least denormal and 1e-300 fit
  CHECK(r.hexes == m.hexes);
  CHECK(r.element_type == "C3D8R");
  REQUIRE(r.node_sets.size() == 2);
  CHECK(r.node_sets[0].name == "fixed");
  CHECK(r.node_sets[0].nodes == m.node_sets[0].nodes);
  CHECK(r.node_sets[1].name == "load_nodes");  // Abaqus names hold no blanks
  REQUIRE(r.element_sets.size() == 2);            // EALL and core
  CHECK(r.element_sets[0].name == "EALL");
  CHECK(r.element_sets[0].cells.size() == m.hexes.size());
  CHECK(r.element_sets[1].cells == m.element_sets[0].cells);
  REQUIRE(r.side_sets.size() == 2);
  CHECK(r.side_sets[0].sides == m.side_sets[0].sides);
  CHECK(r.side_sets[1].sides == m.side_sets[1].sides);
  const std::string text = slurp(p);
  CHECK(text.find("*ELEMENT, TYPE=C3D8R, ELSET=EALL\n") != std::string::npos);
  CHECK(text.find("*SURFACE, NAME=wall, TYPE=ELEMENT\n6, S4\n12, S5\n") != std::string::npos);
}

TEST_CASE("io: INP fields fit CalculiX's 20 characters and keep 13 significant digits") {
  MeshData m = make_grid(1, 1, 1);
  m.point_data.clear();
  m.cell_data.clear();
  m.points[0] = {-1.734723475976807e-18, -0.12345678901234567, 1.2345678901234567e+300};
  m.points[1] = {-4.9406564584124654e-324, -1.7976931348623157e308, 2.0 / 3.0};
  const std::string p = io_path("width.inp");
  hexcut::write_inp(p, m);
  std::istringstream in(slurp(p));
  std::string line;
  bool nodes = false;
  std::size_t longest = 0;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '*') { nodes = line == "*NODE"; continue; }
    if (!nodes) continue;
    std::istringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) longest = std::max(longest, f.size() - (f[0] == ' '));
  }
  CHECK(longest <= 20);
  const MeshData r = hexcut::read_inp(p);
  for (int i = 0; i < 2; ++i)
    for (int k = 0; k < 3; ++k) CHECK(std::abs(r.points[i][k] - m.points[i][k]) <= 5e-13 * std::abs(m.points[i][k]));
}

TEST_CASE("io: INP written by hand: any ids, continuation lines, GENERATE, sets of sets, other keywords") {
  const std::string deck =
      "** a comment\n*Heading\nhand\n*node, nset=all_nodes\n"
      "10, 0, 0, 0\n20, 1, 0, 0\n30, 1, 1, 0\n40, 0, 1, 0\n50, 0, 0, 1\n60, 1, 0, 1\n70, 1, 1, 1\n80, 0, 1, 1\n"
      "90, 0, 0, 2\n100, 1, 0, 2\n110, 1, 1, 2\n120, 0, 1, 2\n"
      "*Element, type=C3D8I, elset=BLOCK\n7, 10, 20, 30, 40,\n50, 60, 70, 80\n9, 50, 60, 70, 80, 90, 100, 110, 120\n"
      "*Nset, nset=BOT, generate\n10, 40, 10\n*Elset, elset=TOP\n9\n*Elset, elset=BOTH\nBLOCK, TOP\n"
      "*Surface, name=TOPFACE, type=ELEMENT\nTOP, S2\n7, S1\n*Material, name=steel\n*Elastic\n210000., 0.3\n";
  const std::string p = put("hand.inp", deck);
  const MeshData m = hexcut::read_inp(p);
  REQUIRE(m.points.size() == 12);
  REQUIRE(m.hexes.size() == 2);
  CHECK(m.hexes[0] == std::array<int, 8>{0, 1, 2, 3, 4, 5, 6, 7});
  CHECK(m.hexes[1] == std::array<int, 8>{4, 5, 6, 7, 8, 9, 10, 11});
  CHECK(m.element_type == "C3D8I");
  REQUIRE(m.node_sets.size() == 2);  // NSET= on *NODE, then BOT
  CHECK(m.node_sets[0].name == "all_nodes");
  CHECK(m.node_sets[0].nodes.size() == 12);
  CHECK(m.node_sets[1].nodes == std::vector<int>{0, 1, 2, 3});
  REQUIRE(m.element_sets.size() == 3);
  CHECK(m.element_sets[0].name == "BLOCK");
  CHECK(m.element_sets[0].cells == std::vector<int>{0, 1});
  CHECK(m.element_sets[2].cells == std::vector<int>{0, 1, 1});  // BLOCK then TOP, as listed
  REQUIRE(m.side_sets.size() == 1);
  CHECK(m.side_sets[0].sides == std::vector<std::array<int, 2>>{{1, 1}, {0, 0}});
}

TEST_CASE("io: bad INP decks fail with the line and the reason") {
  CHECK(inp_error("tet.inp", std::string(unit_cube_nodes) + "*ELEMENT, TYPE=C3D4\n1, 1, 2, 3, 5\n").find(
            "line 10: element type 'C3D4' is not a hexahedron") != std::string::npos);
  CHECK(inp_error("c3d20.inp", std::string(unit_cube_nodes) + "*ELEMENT, TYPE=C3D20R\n").find("not a hexahedron") !=
        std::string::npos);
  CHECK(inp_error("undef.inp", std::string(unit_cube_nodes) + "*ELEMENT, TYPE=C3D8\n1, 1, 2, 3, 4, 5, 6, 7, 9\n").find(
            "line 11: element 1: node 9 is not defined") != std::string::npos);
  CHECK(inp_error("short.inp", std::string(unit_cube_nodes) + "*ELEMENT, TYPE=C3D8\n1, 1, 2, 3, 4, 5, 6, 7\n").find(
            "element 1 has 7 nodes, not 8") != std::string::npos);
  CHECK(inp_error("nan.inp", "*NODE\n1, nan, 0, 0\n").find("line 2: non-finite coordinate 'nan'") != std::string::npos);
  CHECK(inp_error("dup.inp", "*NODE\n1, 0, 0, 0\n1, 1, 0, 0\n").find("line 3: node 1 defined twice") != std::string::npos);
  CHECK(inp_error("empty.inp", std::string(unit_cube_nodes)).find("no C3D8 elements") != std::string::npos);
  CHECK(inp_error("repeat.inp", std::string(unit_cube_nodes) + "*ELEMENT, TYPE=C3D8\n1, 1, 2, 3, 4, 5, 6, 7, 7\n").find(
            "repeated") != std::string::npos);
  CHECK(inp_error("face.inp", std::string(unit_cube_nodes) + "*ELEMENT, TYPE=C3D8\n1, 1, 2, 3, 4, 5, 6, 7, 8\n"
                                                              "*SURFACE, NAME=s\n1, S7\n").find("face 'S7' is not S1..S6") !=
        std::string::npos);
  CHECK(inp_error("gen.inp", std::string(unit_cube_nodes) + "*ELEMENT, TYPE=C3D8\n1, 1, 2, 3, 4, 5, 6, 7, 8\n"
                                                             "*NSET, NSET=n, GENERATE\n1, 9\n").find(
            "node 9 in set 'n' is not defined") != std::string::npos);
  CHECK(inp_error("id.inp", "*NODE\n-3, 0, 0, 0\n").find("expected a positive integer id, got '-3'") != std::string::npos);
  CHECK(inp_error("ok.inp", std::string(unit_cube_nodes) + "*ELEMENT, TYPE=C3D8\n1, 1, 2, 3, 4, 5, 6, 7, 8\n") == "");
}

TEST_CASE("io: INP sets of sets cannot grow without bound") {
  // two sets listing each other, 40 times over: each listing doubles them; refused once a set
  // outgrows what the deck could hold, not after 2^40 entries
  std::string deck = std::string(unit_cube_nodes) + "*ELEMENT, TYPE=C3D8\n1, 1, 2, 3, 4, 5, 6, 7, 8\n*ELSET, ELSET=A\n1\n*ELSET, ELSET=B\nA\n";
  for (int k = 0; k < 40; ++k) deck += "*ELSET, ELSET=A\nB\n*ELSET, ELSET=B\nA\n";
  CHECK(inp_error("doubling.inp", deck).find("the deck's sets and surfaces grow too large") != std::string::npos);
  CHECK(inp_error("self.inp", std::string(unit_cube_nodes) + "*ELEMENT, TYPE=C3D8\n1, 1, 2, 3, 4, 5, 6, 7, 8\n*ELSET, ELSET=A\n1\nA\n")
            .find("set 'A' lists itself") != std::string::npos);
}

namespace {
std::string b64(const std::string& _raw) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string o;
  std::size_t i = 0;
  for (; i + 2 < _raw.size(); i += 3) {
    const unsigned v = (unsigned char)_raw[i] << 16 | (unsigned char)_raw[i + 1] << 8 | (unsigned char)_raw[i + 2];
    for (int s = 18; s >= 0; s -= 6) o += k[(v >> s) & 63];
  }
  if (i < _raw.size()) {
    unsigned v = (unsigned char)_raw[i] << 16;
    if (i + 1 < _raw.size()) v |= (unsigned char)_raw[i + 1] << 8;
    o += k[(v >> 18) & 63];
    o += k[(v >> 12) & 63];
    o += i + 1 < _raw.size() ? k[(v >> 6) & 63] : '=';
    o += '=';
  }
  return o;
}
template <class T>
std::string le_bytes(std::initializer_list<T> _v) {
  std::string s;
  for (T x : _v) hexcut::detail::append_le<T>(s, x);
  return s;
}
/// A unit cube as VTU: points as `_points` (an inline DataArray body and its attributes), the
/// cells inline ascii with the given types.
std::string vtu_cube(const std::string& _points_attrs, const std::string& _points_body, const std::string& _types = "12",
                     const std::string& _file_attrs = "") {
  return "<?xml version=\"1.0\"?>\n<!-- by hand -->\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\"" +
         _file_attrs + ">\n<UnstructuredGrid><Piece NumberOfPoints=\"8\" NumberOfCells=\"1\">\n<Points><DataArray " +
         _points_attrs + ">" + _points_body +
         "</DataArray></Points>\n<Cells><DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 1 2 3 4 5 6 7</DataArray>\n"
         "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">8</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">" +
         _types + "</DataArray></Cells>\n<CellData><DataArray type=\"Float64\" Name=\"a &amp; b\" format=\"ascii\">2.5</DataArray></CellData>\n"
         "</Piece></UnstructuredGrid></VTKFile>\n";
}
const char* k_cube_xyz = "0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1";
}  // namespace

TEST_CASE("io: VTU round trip is bit-exact, with data arrays and every kind of set") {
  MeshData m = make_grid(3, 2, 2);
  m.node_sets = {{"fixed", {0, 1, 2, 5}}, {"load nodes", {7}}};
  m.element_sets = {{"core", {0, 3, 4}}};
  m.side_sets = {{"bottom", {{0, 0}, {1, 0}, {2, 0}}}, {"wall <&>", {{5, 3}, {5, 4}, {11, 4}}}};
  const std::string p = io_path("rt.vtu");
  hexcut::write_mesh(p, m);
  const MeshData r = hexcut::read_mesh(p);
  CHECK(same_bits(r.points, m.points));
  CHECK(r.hexes == m.hexes);
  check_same_arrays(m.point_data, r.point_data);
  check_same_arrays(m.cell_data, r.cell_data);
  REQUIRE(r.node_sets.size() == 2);
  CHECK(r.node_sets[0].name == "fixed");
  CHECK(r.node_sets[0].nodes == m.node_sets[0].nodes);
  CHECK(r.node_sets[1].name == "load nodes");
  CHECK(r.node_sets[1].nodes == m.node_sets[1].nodes);
  REQUIRE(r.element_sets.size() == 1);
  CHECK(r.element_sets[0].cells == m.element_sets[0].cells);
  REQUIRE(r.side_sets.size() == 2);
  CHECK(r.side_sets[0].sides == m.side_sets[0].sides);
  CHECK(r.side_sets[1].name == "wall <&>");
  CHECK(r.side_sets[1].sides == m.side_sets[1].sides);  // two faces of cell 5 in one mask
  const std::string text = slurp(p);
  CHECK(text.find("<AppendedData encoding=\"raw\">") != std::string::npos);
  CHECK(text.find("Name=\"hexcut_sideset:wall &lt;&amp;&gt;\"") != std::string::npos);
}

TEST_CASE("io: VTU written by hand: ascii, inline base64 with a UInt32 header, comments, entities") {
  MeshData a = hexcut::read_vtu_data("ascii.vtu", vtu_cube("type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\"", k_cube_xyz));
  REQUIRE(a.points.size() == 8);
  CHECK(a.points[6] == Vec3(1, 1, 1));
  CHECK(a.hexes.size() == 1);
  REQUIRE(a.cell_data.size() == 1);
  CHECK(a.cell_data[0].name == "a & b");
  CHECK(a.cell_data[0].values == std::vector<double>{2.5});
  // meshio's inline binary: the size header and the data base64-encoded one after the other
  const std::string xyz = le_bytes<double>({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1});
  const std::string body = b64(le_bytes<std::uint32_t>({std::uint32_t(xyz.size())})) + b64(xyz);
  MeshData b = hexcut::read_vtu_data("b64.vtu", vtu_cube("type=\"Float64\" NumberOfComponents=\"3\" format=\"binary\"", body));
  CHECK(b.points == a.points);
}

TEST_CASE("io: bad VTU files fail with the byte and the reason") {
  auto err = [](const std::string& _content) {
    try {
      (void)hexcut::read_vtu_data("bad.vtu", _content);
    } catch (const IoError& e) {
      CHECK(e.where().rfind("byte ", 0) == 0);
      return e.reason();
    }
    return std::string("accepted");
  };
  const std::string pts = "type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\"";
  CHECK(err(vtu_cube(pts, k_cube_xyz, "10")).find("1 cell of VTK type 10 (tetra); hexcut needs hexahedra") != std::string::npos);
  CHECK(err(vtu_cube(pts, "0 0 0 1")).find("values, expected 24") != std::string::npos);
  CHECK(err(vtu_cube(pts, "0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 nan")).find("non-finite") != std::string::npos);
  CHECK(err(vtu_cube(pts, k_cube_xyz, "12", " compressor=\"vtkZLibDataCompressor\"")).find("compressed VTU") != std::string::npos);
  CHECK(err("<VTKFile type=\"PolyData\">").find("UnstructuredGrid") != std::string::npos);
  CHECK(err("garbage").find("not a VTK XML file") != std::string::npos);
  std::string idx = vtu_cube(pts, k_cube_xyz);
  idx.replace(idx.find("0 1 2 3 4 5 6 7"), 15, "0 1 2 3 4 5 6 9");
  CHECK(err(idx).find("point index 9 out of range") != std::string::npos);
  std::string huge = vtu_cube(pts, k_cube_xyz);
  huge.replace(huge.find("NumberOfPoints=\"8\""), 18, "NumberOfPoints=\"99999999999\"");
  CHECK(err(huge).find("more than the file can hold") != std::string::npos);
  // a written file cut anywhere: an IoError, never a crash or a read past the end
  MeshData m = make_grid(3, 3, 3);
  m.node_sets = {{"n", {1, 2}}};
  const std::string p = io_path("full.vtu");
  hexcut::write_vtu(p, m);
  const std::string full = slurp(p);
  for (int k = 1; k < 40; ++k) {
    const std::size_t cut = full.size() * std::size_t(k) / 40;
    CAPTURE(cut);
    CHECK(err(full.substr(0, cut)) != "accepted");
  }
}

TEST_CASE("io: MSH quadrangles of a physical surface become a side set named by $PhysicalNames") {
  // two hexes side by side; the bottom quads of both in physical surface 4 "fixed bottom",
  // the shared face in surface 5 (unnamed), written with the nodes in another order
  const std::string nodes = "$Nodes\n12\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n5 0 0 1\n6 1 0 1\n7 1 1 1\n8 0 1 1\n"
                            "9 2 0 0\n10 2 1 0\n11 2 0 1\n12 2 1 1\n$EndNodes\n";
  const std::string v22 = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n1\n2 4 \"fixed bottom\"\n$EndPhysicalNames\n" + nodes +
                          "$Elements\n5\n1 5 2 1 1 1 2 3 4 5 6 7 8\n2 5 2 1 1 2 9 10 3 6 11 12 7\n"
                          "3 3 2 4 2 1 4 3 2\n4 3 2 4 2 2 3 10 9\n5 3 2 5 3 2 6 7 3\n$EndElements\n";
  MeshData m = hexcut::read_msh_data("sides.msh", v22);
  REQUIRE(m.side_sets.size() == 2);
  CHECK(m.side_sets[0].name == "fixed bottom");
  CHECK(m.side_sets[0].sides == std::vector<std::array<int, 2>>{{0, 0}, {1, 0}});
  CHECK(m.side_sets[1].name == "surface_5");
  CHECK(m.side_sets[1].sides == std::vector<std::array<int, 2>>{{0, 3}});  // the first hex's face 1562
  // the same in 4.1: the surfaces' physical tags are on their entities
  const std::string v41 = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n1\n2 4 \"fixed bottom\"\n$EndPhysicalNames\n"
                          "$Entities\n0 0 1 1\n7 0 0 0 2 1 0 1 4 0\n1 0 0 0 2 1 1 1 1 0\n$EndEntities\n"
                          "$Nodes\n1 12 1 12\n3 1 0 12\n1\n2\n3\n4\n5\n6\n7\n8\n9\n10\n11\n12\n"
                          "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n2 0 0\n2 1 0\n2 0 1\n2 1 1\n$EndNodes\n"
                          "$Elements\n2 4 1 4\n2 7 3 2\n3 1 4 3 2\n4 3 10 9 2\n3 1 5 2\n1 1 2 3 4 5 6 7 8\n2 2 9 10 3 6 11 12 7\n$EndElements\n";
  MeshData m4 = hexcut::read_msh_data("sides41.msh", v41);
  REQUIRE(m4.side_sets.size() == 1);
  CHECK(m4.side_sets[0].name == "fixed bottom");
  CHECK(m4.side_sets[0].sides == std::vector<std::array<int, 2>>{{0, 0}, {1, 0}});
  // a quadrangle of a physical surface that is no hex face: refused with its place
  std::string bad = v22;
  bad.replace(bad.find("3 3 2 4 2 1 4 3 2"), 17, "3 3 2 4 2 1 4 9 2");
  check_io_error([&] { put("bad_sides.msh", bad), (void)hexcut::read_msh(io_path("bad_sides.msh")); }, io_path("bad_sides.msh"),
                 "line ", "quadrangle 3 of physical surface 4 is not a face of any hexahedron");
}

TEST_CASE("io: MSH side sets are written as named physical surfaces and read back") {
  MeshData m = make_grid(3, 2, 2);
  m.group_names = {{2, 9, "fixed"}};
  m.side_sets = {{"fixed", {{0, 0}, {1, 0}, {2, 0}}}, {"wall", {{5, 3}, {11, 4}}}};
  const std::string p = io_path("sides_rt.msh");
  hexcut::write_msh(p, m);
  const MeshData r = hexcut::read_msh(p);
  CHECK(same_bits(r.points, m.points));
  CHECK(r.hexes == m.hexes);
  REQUIRE(r.side_sets.size() == 2);
  CHECK(r.side_sets[0].name == "fixed");  // in physical-tag order: fixed 9, wall 10
  const std::string text = slurp(p);
  CHECK(text.find("2 9 \"fixed\"\n") != std::string::npos);   // the input's tag for its name
  CHECK(text.find("2 10 \"wall\"\n") != std::string::npos);   // the next free one
  for (const auto& s : r.side_sets) {
    const auto& want = s.name == "fixed" ? m.side_sets[0].sides : m.side_sets[1].sides;
    CHECK(s.sides == want);
  }
  // a side set naming a cell that is not there is refused, and nothing is written
  MeshData bad = m;
  bad.side_sets[1].sides.push_back({99, 0});
  check_io_error([&] { hexcut::write_msh(io_path("bad_sides_w.msh"), bad); }, io_path("bad_sides_w.msh"), "side set 'wall'", "out of range");
  CHECK(!fs::exists(io_path("bad_sides_w.msh")));
}

TEST_CASE("io: Exodus II round trip keeps blocks, sets and variables, and the cell order") {
  if (!hexcut::exodus_available()) {
    MESSAGE("Exodus II support not built: skipped");
    return;
  }
  MeshData m = make_grid(3, 2, 2);
  // two volume tags, interleaved: the file holds the cells block by block, the reader
  // restores the input order from the element id map
  DataArray tag{"gmsh:physical", 1, true, {}};
  for (std::size_t c = 0; c < m.hexes.size(); ++c) tag.values.push_back(c % 3 == 0 ? 7 : 2);
  m.cell_data.push_back(tag);
  m.group_names = {{3, 7, "steel"}, {3, 2, "rubber"}};
  DataArray t{"T", 1, false, {}}, u{"u", 3, false, {}};
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    t.values.push_back(100.0 * m.points[i].x() + 0.125);
    for (int k = 0; k < 3; ++k) u.values.push_back(double(i) + 0.25 * k);
  }
  m.point_data = {t, u};
  m.node_sets = {{"fixed", {0, 1, 2, 5}}, {"load", {7}}};
  m.element_sets = {{"core", {0, 3, 4}}};
  m.side_sets = {{"bottom", {{0, 0}, {1, 0}, {2, 0}}}, {"walls", {{5, 3}, {5, 4}, {11, 1}, {10, 2}, {9, 5}}}};
  const std::string p = io_path("rt.exo");
  hexcut::write_mesh(p, m);
  const MeshData r = hexcut::read_mesh(p);
  CHECK(same_bits(r.points, m.points));
  CHECK(r.hexes == m.hexes);
  const DataArray* rt = nullptr;
  for (const auto& a : r.cell_data) if (a.name == "gmsh:physical") rt = &a;
  REQUIRE(rt);
  CHECK(rt->values == tag.values);
  int named = 0;
  for (const auto& g : r.group_names) named += (g.dim == 3 && g.tag == 7 && g.name == "steel") + (g.dim == 3 && g.tag == 2 && g.name == "rubber");
  CHECK(named == 2);
  REQUIRE(r.point_data.size() == 4);  // T, u_0, u_1, u_2
  CHECK(r.point_data[0].name == "T");
  CHECK(r.point_data[0].values == t.values);
  CHECK(r.point_data[2].name == "u_1");
  for (std::size_t i = 0; i < m.points.size(); ++i) CHECK(r.point_data[2].values[i] == u.values[3 * i + 1]);
  REQUIRE(r.node_sets.size() == 2);
  CHECK(r.node_sets[0].name == "fixed");
  CHECK(r.node_sets[0].nodes == m.node_sets[0].nodes);
  CHECK(r.node_sets[1].nodes == m.node_sets[1].nodes);
  REQUIRE(r.element_sets.size() == 1);
  CHECK(r.element_sets[0].name == "core");
  CHECK(r.element_sets[0].cells == m.element_sets[0].cells);
  REQUIRE(r.side_sets.size() == 2);
  CHECK(r.side_sets[0].name == "bottom");
  CHECK(r.side_sets[0].sides == m.side_sets[0].sides);
  CHECK(r.side_sets[1].sides == m.side_sets[1].sides);
  // the cell arrays come back (a 2-component one as two variables)
  for (const auto& a : r.cell_data)
    if (a.name == "temperature") CHECK(a.values == m.cell_data[1].values);
  // a file that is not Exodus, and one cut short, are refused with the reason
  auto write_text = [](const std::string& _p, const std::string& _s) { std::ofstream(_p, std::ios::binary) << _s; };
  write_text(io_path("bad.exo"), "not a netcdf file\n");
  CHECK_THROWS_AS(hexcut::read_mesh(io_path("bad.exo")), hexcut::IoError);
  const std::string whole = slurp(p);
  // (NetCDF opens a classic file cut short and reads the missing data as fill: the reader
  // checks the length its header declares, to the last byte)
  for (std::size_t keep : {whole.size() / 2, whole.size() - 4, whole.size() - 1}) {
    CAPTURE(keep);
    write_text(io_path("cut.exo"), whole.substr(0, keep));
    CHECK_THROWS_AS(hexcut::read_mesh(io_path("cut.exo")), hexcut::IoError);
  }
}
