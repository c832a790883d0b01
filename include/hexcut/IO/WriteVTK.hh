#pragma once
/// \file WriteVTK.hh
/// Legacy VTK writer (version 3.0 layout, which every VTK reads): UNSTRUCTURED_GRID of
/// hexahedra (type 12), ASCII or big-endian BINARY, point and cell data as FIELD arrays.
///
///   hexcut::write_vtk("out.vtk", mesh_data);          // ASCII, coordinates round-trip exactly
///   hexcut::write_vtk("out.vtk", mesh_data, true);    // binary
///
/// The file is written next to `path` under a temporary name and renamed when complete.
#include <hexcut/IO/IOCommon.hh>
#include <hexcut/IO/MeshData.hh>

namespace hexcut {
namespace detail {

/// VTK's legacy names cannot hold blanks; VTK itself escapes them as %XX.
inline std::string vtk_encode_name(const std::string& _s, size_t _index) {
  if (_s.empty()) return "array_" + std::to_string(_index);
  std::string out;
  for (unsigned char c : _s) {
    if (c <= ' ' || c >= 127 || c == '%' || c == '"') {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", c);
      out += hex;
    } else out += char(c);
  }
  return out;
}

inline void write_vtk_arrays(AtomicFile& _f, const std::vector<DataArray>& _arrays, size_t _n,
                             bool _binary) {
  std::string& out = _f.buf();
  out += "FIELD FieldData ";
  append_int(out, static_cast<long long>(_arrays.size()));
  out += '\n';
  for (size_t k = 0; k < _arrays.size(); ++k) {
    const DataArray& a = _arrays[k];
    // Integral arrays as int (or 64-bit int if they need it); anything else as double.
    enum { Int, Int64, Double } type = Double;
    if (a.integral) {
      if (all_integers(a.values, 2147483647.0)) type = Int;
      else if (all_integers(a.values, 9.2e18)) type = Int64;
    }
    out += vtk_encode_name(a.name, k) + ' ';
    append_int(out, a.n_components);
    out += ' ';
    append_int(out, static_cast<long long>(_n));
    out += type == Int ? " int\n" : type == Int64 ? " vtktypeint64\n" : " double\n";
    const size_t nc = size_t(a.n_components);
    for (size_t i = 0; i < a.values.size(); ++i) {
      double v = a.values[i];
      if (_binary) {
        if (type == Int) append_be<int32_t>(out, int32_t(v));
        else if (type == Int64) append_be<int64_t>(out, int64_t(v));
        else append_be<double>(out, v);
      } else {
        if (type == Double) append_real(out, v);
        else append_int(out, static_cast<long long>(v));
        out += (i % nc == nc - 1) ? '\n' : ' ';
      }
      _f.maybe_flush();
    }
    if (_binary) out += '\n';
  }
}

} // namespace detail

/// Writes `_m` as a legacy VTK file. Throws IoError if the data is inconsistent or the write
/// fails; in either case nothing is left at `_path` (an existing file there stays untouched).
inline void write_vtk(const std::string& _path, const MeshData& _m, bool _binary = false) {
  using namespace detail;
  check_for_write(_path, _m);
  AtomicFile f(_path);
  std::string& out = f.buf();
  const size_t np = _m.points.size(), nc = _m.hexes.size();
  out += "# vtk DataFile Version 3.0\nhexcut mesh\n";
  out += _binary ? "BINARY\n" : "ASCII\n";
  out += "DATASET UNSTRUCTURED_GRID\nPOINTS ";
  append_int(out, static_cast<long long>(np));
  out += " double\n";
  for (const Vec3& x : _m.points) {
    for (int k = 0; k < 3; ++k) {
      if (_binary) append_be<double>(out, x[k]);
      else {
        append_real(out, x[k]);
        out += k == 2 ? '\n' : ' ';
      }
    }
    f.maybe_flush();
  }
  if (_binary) out += '\n';
  out += "CELLS ";
  append_int(out, static_cast<long long>(nc));
  out += ' ';
  append_int(out, static_cast<long long>(9 * nc));
  out += '\n';
  for (const auto& h : _m.hexes) {
    if (_binary) {
      append_be<int32_t>(out, 8);
      for (int v : h) append_be<int32_t>(out, v);
    } else {
      out += '8';
      for (int v : h) {
        out += ' ';
        append_int(out, v);
      }
      out += '\n';
    }
    f.maybe_flush();
  }
  if (_binary) out += '\n';
  out += "CELL_TYPES ";
  append_int(out, static_cast<long long>(nc));
  out += '\n';
  for (size_t i = 0; i < nc; ++i) {
    if (_binary) append_be<int32_t>(out, 12);
    else out += "12\n";
    f.maybe_flush();
  }
  if (_binary) out += '\n';
  if (!_m.point_data.empty()) {
    out += "POINT_DATA ";
    append_int(out, static_cast<long long>(np));
    out += '\n';
    write_vtk_arrays(f, _m.point_data, np, _binary);
  }
  if (!_m.cell_data.empty()) {
    out += "CELL_DATA ";
    append_int(out, static_cast<long long>(nc));
    out += '\n';
    write_vtk_arrays(f, _m.cell_data, nc, _binary);
  }
  f.commit();
}

} // namespace hexcut
