#pragma once
/// \file tool_fixtures.hh
/// Tiny tool surfaces built in code (cube, prism, sphere, ...) and writers for every format
/// read_tool() accepts, so the tool tests need no data files.
#include <hexcut/Tool/ToolMesh.hh>

#include <dirent.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <string>
#include <vector>
#include <unistd.h>

namespace hexcut_test {

/// The names of the case folders under `_root` (../shared/cases), sorted; none when it is not
/// there.
inline std::vector<std::string> case_names(const std::string& _root) {
  std::vector<std::string> cases;
  if (DIR* d = opendir(_root.c_str())) {
    while (dirent* e = readdir(d))
      if (e->d_name[0] != '.') cases.push_back(e->d_name);
    closedir(d);
  }
  std::sort(cases.begin(), cases.end());
  return cases;
}

using hexcut::Vec3;

/// A polygon soup: points and outward-oriented triangles (counter-clockwise seen from outside).
struct Soup {
  std::vector<Vec3> v;
  std::vector<std::array<int, 3>> f;

  void append(const Soup& _o) {
    const int off = int(v.size());
    v.insert(v.end(), _o.v.begin(), _o.v.end());
    for (auto t : _o.f) f.push_back({t[0] + off, t[1] + off, t[2] + off});
  }
  void flip() {
    for (auto& t : f) std::swap(t[1], t[2]);
  }
};

/// Axis-aligned box, 8 vertices, 12 triangles, outward.
inline Soup make_cube(const Vec3& _lo = Vec3(0, 0, 0), const Vec3& _hi = Vec3(1, 1, 1)) {
  Soup s;
  for (int i = 0; i < 8; ++i)
    s.v.emplace_back(i & 1 ? _hi[0] : _lo[0], i & 2 ? _hi[1] : _lo[1], i & 4 ? _hi[2] : _lo[2]);
  // quads, counter-clockwise from outside
  const int q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (auto& r : q) {
    s.f.push_back({r[0], r[1], r[2]});
    s.f.push_back({r[0], r[2], r[3]});
  }
  return s;
}

/// Regular n-gon prism (a faceted cylinder) of radius _r from z=0 to z=_h, outward.
inline Soup make_prism(int _n, double _r = 1.0, double _h = 1.0) {
  Soup s;
  for (int k = 0; k < 2; ++k)
    for (int i = 0; i < _n; ++i) {
      const double a = 2.0 * M_PI * i / _n;
      s.v.emplace_back(_r * std::cos(a), _r * std::sin(a), k * _h);
    }
  const int cb = int(s.v.size());
  s.v.emplace_back(0, 0, 0);
  s.v.emplace_back(0, 0, _h);
  for (int i = 0; i < _n; ++i) {
    const int j = (i + 1) % _n;
    s.f.push_back({i, j, _n + j});
    s.f.push_back({i, _n + j, _n + i});
    s.f.push_back({cb, j, i});                 // bottom, normal -z
    s.f.push_back({cb + 1, _n + i, _n + j});   // top, normal +z
  }
  return s;
}

/// Torus round the z axis through _c: major radius _R, minor _r, _nu x _nv quads, outward.
inline Soup make_torus(double _R, double _r, int _nu, int _nv, const Vec3& _c = Vec3(0, 0, 0)) {
  Soup s;
  for (int i = 0; i < _nu; ++i)
    for (int j = 0; j < _nv; ++j) {
      const double u = 2.0 * M_PI * i / _nu, w = 2.0 * M_PI * j / _nv;
      s.v.push_back(_c + Vec3((_R + _r * std::cos(w)) * std::cos(u), (_R + _r * std::cos(w)) * std::sin(u), _r * std::sin(w)));
    }
  auto id = [&](int i, int j) { return (i % _nu) * _nv + (j % _nv); };
  for (int i = 0; i < _nu; ++i)
    for (int j = 0; j < _nv; ++j) {
      s.f.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      s.f.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return s;
}

/// The surface of revolution round the z axis through _c of a profile (r, z) that starts and
/// ends on the axis (r = 0) and runs from the bottom pole to the top one; _n segments round.
/// Outward when the profile's solid lies on its left going up (the usual r >= 0 half plane).
inline Soup make_revolved(const std::vector<std::pair<double, double>>& _profile, int _n, const Vec3& _c = Vec3(0, 0, 0)) {
  Soup s;
  const int K = int(_profile.size());
  s.v.push_back(_c + Vec3(0, 0, _profile.front().second));  // bottom pole
  for (int k = 1; k + 1 < K; ++k)
    for (int i = 0; i < _n; ++i) {
      const double a = 2.0 * M_PI * i / _n, r = _profile[k].first;
      s.v.push_back(_c + Vec3(r * std::cos(a), r * std::sin(a), _profile[k].second));
    }
  const int top = int(s.v.size());
  s.v.push_back(_c + Vec3(0, 0, _profile.back().second));
  auto id = [&](int k, int i) { return 1 + (k - 1) * _n + (i % _n); };
  for (int i = 0; i < _n; ++i) {
    s.f.push_back({0, id(1, i + 1), id(1, i)});
    for (int k = 1; k + 2 < K; ++k) {
      s.f.push_back({id(k, i), id(k, i + 1), id(k + 1, i + 1)});
      s.f.push_back({id(k, i), id(k + 1, i + 1), id(k + 1, i)});
    }
    s.f.push_back({id(K - 2, i), id(K - 2, i + 1), top});
  }
  return s;
}

/// The prism over an outline in the plane z = 0 (counter-clockwise seen from +z), from
/// z = 0 to z = _h, its caps fanned from the outline's centroid, or from _fan when the outline
/// is star-shaped only from there.
inline Soup make_outline_prism(const std::vector<Vec3>& _outline, double _h, const Vec3* _fan = nullptr) {
  Soup s;
  const int n = int(_outline.size());
  Vec3 c = Vec3::Zero();
  for (const auto& p : _outline) c += p / double(n);
  if (_fan) c = *_fan;
  for (int k = 0; k < 2; ++k)
    for (const auto& p : _outline) s.v.emplace_back(p.x(), p.y(), k * _h);
  const int cb = int(s.v.size());
  s.v.emplace_back(c.x(), c.y(), 0);
  s.v.emplace_back(c.x(), c.y(), _h);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    s.f.push_back({i, j, n + j});
    s.f.push_back({i, n + j, n + i});
    s.f.push_back({cb, j, i});
    s.f.push_back({cb + 1, n + i, n + j});
  }
  return s;
}

/// A stadium (slot) outline: two half circles of radius _r whose centres lie _l apart on the
/// x axis, joined by straight sides; _n points per half circle.
inline std::vector<Vec3> stadium_outline(double _r, double _l, int _n = 24) {
  std::vector<Vec3> o;
  for (int k = 0; k < 2; ++k)
    for (int i = 0; i <= _n; ++i) {
      const double a = -M_PI / 2 + M_PI * i / _n + k * M_PI;
      const double cx = k == 0 ? _l / 2 : -_l / 2;
      o.emplace_back(cx + _r * std::cos(a), _r * std::sin(a), 0);
    }
  return o;
}

/// The outline of two overlapping discs (centres _ca, _cb in the plane z = 0): the arc of A
/// outside B, then the arc of B outside A, _n points each, counter-clockwise. `_cusp_mid`
/// receives the middle of the two cusps, from which the union is star-shaped (it lies in both).
inline std::vector<Vec3> two_disc_outline(const Vec3& _ca, double _ra, const Vec3& _cb, double _rb, int _n, Vec3* _cusp_mid) {
  const Vec3 u = (_cb - _ca).normalized(), w(-u.y(), u.x(), 0);
  const double d = (_cb - _ca).norm(), a = (d * d + _ra * _ra - _rb * _rb) / (2 * d);
  const double hc = std::sqrt(_ra * _ra - a * a);
  const Vec3 P = _ca + a * u + hc * w, Q = _ca + a * u - hc * w;
  if (_cusp_mid) *_cusp_mid = 0.5 * (P + Q);
  auto angle = [](const Vec3& c, const Vec3& p) { return std::atan2(p.y() - c.y(), p.x() - c.x()); };
  std::vector<Vec3> o;
  auto arc = [&](const Vec3& c, double r, const Vec3& from, const Vec3& to) {
    double t0 = angle(c, from), t1 = angle(c, to);
    while (t1 <= t0) t1 += 2 * M_PI;
    for (int i = 0; i < _n; ++i) {
      const double t = t0 + (t1 - t0) * i / _n;
      o.emplace_back(c.x() + r * std::cos(t), c.y() + r * std::sin(t), 0);
    }
  };
  arc(_ca, _ra, P, Q);
  arc(_cb, _rb, Q, P);
  return o;
}

/// A teardrop in the plane z = 0: the circle of radius _r round _c and the two lines tangent to
/// it from the apex _c + (_d, 0, 0), counter-clockwise from the apex, _n points on the arc. Its
/// sides join the arc smoothly, so only the apex is sharp, with the same side patch both ways.
inline std::vector<Vec3> teardrop_outline(const Vec3& _c, double _r, double _d, int _n = 96) {
  const double phi = std::acos(_r / _d);
  std::vector<Vec3> o{_c + Vec3(_d, 0, 0)};
  for (int i = 0; i <= _n; ++i) {
    const double t = phi + (2 * M_PI - 2 * phi) * i / _n;
    o.push_back(_c + _r * Vec3(std::cos(t), std::sin(t), 0));
  }
  return o;
}

/// A rectangle _a x _b centred on the origin with its corners rounded to radius _r (convex,
/// counter-clockwise), _n points per quarter circle.
inline std::vector<Vec3> rounded_rectangle_outline(double _a, double _b, double _r, int _n = 12) {
  std::vector<Vec3> o;
  const double cx[4] = {_a / 2 - _r, -_a / 2 + _r, -_a / 2 + _r, _a / 2 - _r};
  const double cy[4] = {_b / 2 - _r, _b / 2 - _r, -_b / 2 + _r, -_b / 2 + _r};
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i <= _n; ++i) {
      const double t = M_PI / 2 * (k + double(i) / _n);
      o.emplace_back(cx[k] + _r * std::cos(t), cy[k] + _r * std::sin(t), 0);
    }
  return o;
}

/// Subdivided icosahedron projected on the sphere of radius _r around _c, outward.
inline Soup make_sphere(int _levels = 3, double _r = 1.0, const Vec3& _c = Vec3(0, 0, 0)) {
  Soup s;
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  const double iv[12][3] = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                            {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (auto& p : iv) s.v.push_back(Vec3(p[0], p[1], p[2]).normalized());
  s.f = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
         {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
         {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (int l = 0; l < _levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto m = [&](int a, int b) {
      auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      s.v.push_back((s.v[a] + s.v[b]).normalized());
      return mid[key] = int(s.v.size()) - 1;
    };
    std::vector<std::array<int, 3>> nf;
    for (auto f : s.f) {
      int a = m(f[0], f[1]), b = m(f[1], f[2]), c = m(f[2], f[0]);
      nf.push_back({f[0], a, c});
      nf.push_back({f[1], b, a});
      nf.push_back({f[2], c, b});
      nf.push_back({a, b, c});
    }
    s.f.swap(nf);
  }
  for (auto& p : s.v) p = _c + _r * p;
  return s;
}

/// Builds a ToolMesh (faces OpenMesh cannot link are skipped: fixtures are meant valid).
inline hexcut::ToolMesh to_mesh(const Soup& _s) {
  hexcut::ToolMesh m;
  std::vector<OpenMesh::VertexHandle> vh;
  for (auto& p : _s.v) vh.push_back(m.add_vertex(hexcut::ToolMesh::Point(p[0], p[1], p[2])));
  for (auto& f : _s.f) m.add_face(vh[f[0]], vh[f[1]], vh[f[2]]);
  m.update_face_normals();
  return m;
}

// --- writers ---------------------------------------------------------------------------------

/// A fresh directory under /tmp for one test run.
inline std::string temp_dir() {
  static std::string dir = [] {
    char tmpl[] = "/tmp/hexcut_tool_XXXXXX";
    const char* d = mkdtemp(tmpl);
    return std::string(d ? d : "/tmp");
  }();
  return dir;
}

inline Vec3 tri_normal(const Soup& _s, const std::array<int, 3>& _f) {
  Vec3 n = (_s.v[_f[1]] - _s.v[_f[0]]).cross(_s.v[_f[2]] - _s.v[_f[0]]);
  return n.norm() > 0 ? Vec3(n.normalized()) : Vec3(0, 0, 0);
}

inline void write_stl_ascii(const std::string& _path, const Soup& _s) {
  std::ofstream o(_path);
  o.precision(17);
  o << "solid fixture\n";
  for (auto& f : _s.f) {
    Vec3 n = tri_normal(_s, f);
    o << "  facet normal " << n[0] << " " << n[1] << " " << n[2] << "\n    outer loop\n";
    for (int k = 0; k < 3; ++k)
      o << "      vertex " << _s.v[f[k]][0] << " " << _s.v[f[k]][1] << " " << _s.v[f[k]][2] << "\n";
    o << "    endloop\n  endfacet\n";
  }
  o << "endsolid fixture\n";
}

inline void put_f32(std::string& _b, float _x) {
  char c[4];
  std::memcpy(c, &_x, 4);
  _b.append(c, 4);
}

/// Binary STL as a string; _n_header overrides the triangle count written in the header.
inline std::string stl_binary(const Soup& _s, long _n_header = -1) {
  std::string b(80, ' ');
  b.replace(0, 15, "hexcut fixture ");
  std::uint32_t n = _n_header < 0 ? std::uint32_t(_s.f.size()) : std::uint32_t(_n_header);
  for (int k = 0; k < 4; ++k) b.push_back(char((n >> (8 * k)) & 0xff));
  for (auto& f : _s.f) {
    Vec3 nn = tri_normal(_s, f);
    for (int k = 0; k < 3; ++k) put_f32(b, float(nn[k]));
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) put_f32(b, float(_s.v[f[i]][k]));
    b.push_back(0);
    b.push_back(0);
  }
  return b;
}

inline void write_file(const std::string& _path, const std::string& _data) {
  std::ofstream o(_path, std::ios::binary);
  o << _data;
}

inline void write_stl_binary(const std::string& _path, const Soup& _s) { write_file(_path, stl_binary(_s)); }

inline void write_off(const std::string& _path, const Soup& _s) {
  std::ofstream o(_path);
  o.precision(17);
  o << "OFF\n" << _s.v.size() << " " << _s.f.size() << " 0\n";
  for (auto& p : _s.v) o << p[0] << " " << p[1] << " " << p[2] << "\n";
  for (auto& f : _s.f) o << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
}

inline void write_obj(const std::string& _path, const Soup& _s) {
  std::ofstream o(_path);
  o.precision(17);
  o << "# fixture\n";
  for (auto& p : _s.v) o << "v " << p[0] << " " << p[1] << " " << p[2] << "\n";
  for (auto& f : _s.f) o << "f " << f[0] + 1 << " " << f[1] + 1 << " " << f[2] + 1 << "\n";
}

inline void write_ply(const std::string& _path, const Soup& _s) {
  std::ofstream o(_path);
  o.precision(17);
  o << "ply\nformat ascii 1.0\nelement vertex " << _s.v.size()
    << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << _s.f.size()
    << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (auto& p : _s.v) o << p[0] << " " << p[1] << " " << p[2] << "\n";
  for (auto& f : _s.f) o << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
}

} // namespace hexcut_test
