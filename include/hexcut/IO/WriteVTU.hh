#pragma once
/// \file WriteVTU.hh
/// VTK XML UnstructuredGrid writer (.vtu): hexahedra (type 12), every array binary in one raw
/// appended block (little-endian, UInt64 size headers), which ParaView, VTK and meshio read.
///
///   hexcut::write_vtu("out.vtu", mesh_data);
///
/// VTU has no sets, so they travel as arrays a reader can turn back into sets (ReadVTU.hh does):
/// a node set as the point array `hexcut_nset:NAME` (1 in the set, 0 not), an element set as
/// the cell array `hexcut_elset:NAME`, a side set as the cell array `hexcut_sideset:NAME`
/// holding a bit mask of the cell's faces in the set (bit f for Abaqus face S(f+1), MeshData.hh).
/// The file is written under a temporary name and renamed when complete.
#include <hexcut/IO/IOCommon.hh>
#include <hexcut/IO/MeshData.hh>

#include <cstdint>

namespace hexcut {
namespace detail {

inline const char* vtu_nset_prefix() { return "hexcut_nset:"; }
inline const char* vtu_elset_prefix() { return "hexcut_elset:"; }
inline const char* vtu_sideset_prefix() { return "hexcut_sideset:"; }

template <class T>
inline void append_le(std::string& _out, T _v) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &_v, sizeof(T));
  if (!host_is_little_endian()) std::reverse(b, b + sizeof(T));
  _out.append(reinterpret_cast<const char*>(b), sizeof(T));
}

inline std::string xml_escape(const std::string& _s) {
  std::string o;
  for (char c : _s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      case '\'': o += "&apos;"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) o += ' ';  // control characters cannot be in XML 1.0
        else o += c;
    }
  }
  return o;
}

/// One array to be written: its XML header now, its bytes into the appended block.
struct VtuArray {
  std::string name;
  int n_components = 1;
  enum Type { UInt8, Int32, Int64, Float64 } type = Float64;
  const std::vector<double>* values = nullptr;
  std::vector<double> own;  ///< values built here (sets as arrays)
};

inline const char* vtu_type_name(VtuArray::Type _t) {
  switch (_t) {
    case VtuArray::UInt8: return "UInt8";
    case VtuArray::Int32: return "Int32";
    case VtuArray::Int64: return "Int64";
    default: return "Float64";
  }
}

inline VtuArray vtu_array(const DataArray& _a) {
  VtuArray v;
  v.name = _a.name;
  v.n_components = _a.n_components;
  v.values = &_a.values;
  if (_a.integral) {
    if (all_integers(_a.values, 2147483647.0)) v.type = VtuArray::Int32;
    else if (all_integers(_a.values, 9.2e18)) v.type = VtuArray::Int64;
  }
  return v;
}

inline void append_vtu_values(std::string& _out, const VtuArray& _a) {
  const std::vector<double>& x = _a.values ? *_a.values : _a.own;
  const std::size_t size = x.size() * (_a.type == VtuArray::UInt8 ? 1 : _a.type == VtuArray::Int32 ? 4 : 8);
  append_le<std::uint64_t>(_out, std::uint64_t(size));
  for (double v : x) {
    switch (_a.type) {
      case VtuArray::UInt8: append_le<std::uint8_t>(_out, std::uint8_t(v)); break;
      case VtuArray::Int32: append_le<std::int32_t>(_out, std::int32_t(v)); break;
      case VtuArray::Int64: append_le<std::int64_t>(_out, std::int64_t(v)); break;
      case VtuArray::Float64: append_le<double>(_out, v); break;
    }
  }
}

}  // namespace detail

/// Writes `_m` as a VTK XML UnstructuredGrid. Throws IoError if the data is inconsistent or the
/// write fails; in either case nothing is left at `_path` (an existing file there stays).
inline void write_vtu(const std::string& _path, const MeshData& _m) {
  using namespace detail;
  check_for_write(_path, _m);
  const std::size_t np = _m.points.size(), nc = _m.hexes.size();
  std::vector<VtuArray> pd, cd;
  for (const auto& a : _m.point_data) pd.push_back(vtu_array(a));
  for (const auto& a : _m.cell_data) cd.push_back(vtu_array(a));
  // a set as a UInt8 array over _n entities, zero outside it
  auto set_array = [](const std::string& _name, std::size_t _n) {
    VtuArray v;
    v.name = _name;
    v.type = VtuArray::UInt8;
    v.own.assign(_n, 0.0);
    return v;
  };
  for (const auto& s : _m.node_sets) {
    VtuArray v = set_array(vtu_nset_prefix() + s.name, np);
    for (int n : s.nodes) v.own[std::size_t(n)] = 1.0;
    pd.push_back(std::move(v));
  }
  for (const auto& s : _m.element_sets) {
    VtuArray v = set_array(vtu_elset_prefix() + s.name, nc);
    for (int c : s.cells) v.own[std::size_t(c)] = 1.0;
    cd.push_back(std::move(v));
  }
  for (const auto& s : _m.side_sets) {
    VtuArray v = set_array(vtu_sideset_prefix() + s.name, nc);
    for (const auto& sd : s.sides) v.own[std::size_t(sd[0])] = double(int(v.own[std::size_t(sd[0])]) | (1 << sd[1]));
    cd.push_back(std::move(v));
  }
  VtuArray points, conn, offs, types;
  points.n_components = 3;
  for (const Vec3& x : _m.points) points.own.insert(points.own.end(), {x[0], x[1], x[2]});
  conn.type = offs.type = VtuArray::Int64;
  types.type = VtuArray::UInt8;
  conn.name = "connectivity";
  offs.name = "offsets";
  types.name = "types";
  conn.own.reserve(8 * nc);
  for (const auto& h : _m.hexes)
    for (int v : h) conn.own.push_back(double(v));
  for (std::size_t c = 0; c < nc; ++c) offs.own.push_back(double(8 * (c + 1)));
  types.own.assign(nc, 12.0);

  // headers first (each array's offset into the appended block), then the block
  std::string block;
  auto header = [&](std::string& _x, const VtuArray& _a, bool _named) {
    _x += "        <DataArray type=\"";
    _x += vtu_type_name(_a.type);
    _x += '"';
    if (_named) _x += " Name=\"" + xml_escape(_a.name) + "\"";
    _x += " NumberOfComponents=\"" + std::to_string(_a.n_components) + "\" format=\"appended\" offset=\"" +
          std::to_string(block.size()) + "\"/>\n";
    append_vtu_values(block, _a);
  };
  std::string xml = "<?xml version=\"1.0\"?>\n"
                    "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
                    "  <UnstructuredGrid>\n"
                    "    <Piece NumberOfPoints=\"" + std::to_string(np) + "\" NumberOfCells=\"" + std::to_string(nc) + "\">\n";
  xml += "      <PointData>\n";
  for (const auto& a : pd) header(xml, a, true);
  xml += "      </PointData>\n      <CellData>\n";
  for (const auto& a : cd) header(xml, a, true);
  xml += "      </CellData>\n      <Points>\n";
  header(xml, points, false);
  xml += "      </Points>\n      <Cells>\n";
  header(xml, conn, true);
  header(xml, offs, true);
  header(xml, types, true);
  xml += "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n  <AppendedData encoding=\"raw\">\n   _";
  AtomicFile f(_path);
  f.buf() += xml;
  f.buf() += block;
  f.buf() += "\n  </AppendedData>\n</VTKFile>\n";
  f.commit();
}

}  // namespace hexcut
