#pragma once
/// \file own_cases.hh
/// The project's own versions of the four public cases, built in code so that no core
/// assertion needs ../shared: the same domains, tools and mesh resolutions as the evaluator's
/// block_corner, through_hole, sphere_pocket and nut_chamfer (the tools tessellated here, so
/// figures measured on them differ a little from the public files'), each with the exact
/// volume of mesh minus tool.
#include <hexcut/Core/Generators.hh>
#include <hexcut/IO/MeshData.hh>

#include "tool_fixtures.hh"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace hexcut_test {

struct OwnCase {
  std::string name;
  hexcut::MeshData mesh;
  Soup tool;
  double volume = 0;  ///< of the domain minus the tool, exact for the tessellated tool or within 1e-4
};

/// An nx x ny x nz grid mapped by `_f(u, v, w)`, (u, v, w) in [0, 1]^3; positive hexes when the
/// map keeps orientation.
template <class F>
hexcut::MeshData make_mapped_grid(int _nx, int _ny, int _nz, F&& _f) {
  hexcut::MeshData d = hexcut::make_grid(_nx, _ny, _nz);
  for (auto& p : d.points) p = _f(p.x(), p.y(), p.z());
  return d;
}

/// The solid of revolution round the z axis of a closed profile polygon (r > 0, z),
/// counter-clockwise in the (r, z) half plane (its solid on the left): a ring, _n segments round.
inline Soup make_ring(const std::vector<std::pair<double, double>>& _profile, int _n) {
  Soup s;
  const int K = int(_profile.size());
  for (int i = 0; i < _n; ++i) {
    const double a = 2.0 * M_PI * i / _n;
    for (const auto& [r, z] : _profile) s.v.emplace_back(r * std::cos(a), r * std::sin(a), z);
  }
  auto id = [&](int i, int k) { return (i % _n) * K + (k % K); };
  for (int i = 0; i < _n; ++i)
    for (int k = 0; k < K; ++k) {
      s.f.push_back({id(i, k), id(i + 1, k), id(i + 1, k + 1)});
      s.f.push_back({id(i, k), id(i + 1, k + 1), id(i, k + 1)});
    }
  return s;
}

/// Unit cube, 20^3 hexes, a box notch at the (1, 1, 1) corner with off-grid planes.
inline OwnCase own_block_corner() {
  OwnCase c{"block_corner", hexcut::make_grid(20, 20, 20), make_cube(Vec3(0.63, 0.57, 0.52), Vec3(1.3, 1.3, 1.3)), 0};
  c.volume = 1.0 - 0.37 * 0.43 * 0.48;
  return c;
}

/// Plate [0,1]^2 x [0,0.5], 24 x 24 x 12 hexes, a 128-sided cylinder of radius 0.2 through it.
inline OwnCase own_through_hole() {
  OwnCase c{"through_hole", hexcut::make_grid(24, 24, 12, Vec3(0, 0, 0), Vec3(1, 1, 0.5)), make_prism(128, 0.2, 0.9), 0};
  for (auto& p : c.tool.v) p += Vec3(0.51, 0.48, -0.2);
  const double area = 0.5 * 128 * 0.2 * 0.2 * std::sin(2 * M_PI / 128);  // the polygon's
  c.volume = 0.5 - area * 0.5;
  return c;
}

/// The same plate, a sphere of radius 0.3 at (0.46, 0.53, 0.55): a dimple in the top face.
inline OwnCase own_sphere_pocket() {
  OwnCase c{"sphere_pocket", hexcut::make_grid(24, 24, 12, Vec3(0, 0, 0), Vec3(1, 1, 0.5)),
            make_sphere(4, 0.3, Vec3(0.46, 0.53, 0.55)), 0};
  const double r = 0.3, cap = 0.5 - (0.55 - 0.3);  // the cap below the plate's top face
  c.volume = 0.5 - M_PI * cap * cap * (3 * r - cap) / 3.0;  // the smooth sphere's (tessellation: < 0.1 %)
  return c;
}

/// A 60-degree sector of a hex nut (across flats 2, bore radius 0.45, height 0.8) as a grid
/// mapped 8 x 12 x 8 in (s, theta, z), cut at its top corners by a 30-degree chamfer: a
/// cylinder of radius 3 from z = 0.5 to 1.2 less a cone of radius 1.02 at the top face.
inline OwnCase own_nut_chamfer() {
  const double Rf = 1.0, ri = 0.45, H = 0.8, Rt = 1.02, z0 = 0.5, z1 = 1.2;
  const double t30 = std::tan(M_PI / 6), cot = 1.0 / t30;
  OwnCase c;
  c.name = "nut_chamfer";
  c.mesh = make_mapped_grid(8, 12, 8, [&](double s, double v, double w) {
    const double th = (-30.0 + 60.0 * v) * M_PI / 180.0;
    const double r = ri + s * (Rf / std::cos(th) - ri);
    return Vec3(r * std::cos(th), r * std::sin(th), H * w);
  });
  // the ring between the cone (inner side) and the cylinder, counter-clockwise in (r, z)
  c.tool = make_ring({{Rt + (H - z0) * cot, z0}, {3.0, z0}, {3.0, z1}, {Rt - (z1 - H) * cot, z1}}, 192);
  // the sector's volume less what the chamfer takes where r > Rt: the depth below the top face
  // is (r - Rt) tan 30 there; the r-integral is closed form, the theta-integral Simpson's rule
  const double area = Rf * Rf * t30 - M_PI * ri * ri / 6.0;
  const int n = 20000;
  double removed = 0;
  for (int i = 0; i <= n; ++i) {
    const double th = (-30.0 + 60.0 * i / n) * M_PI / 180.0, R = Rf / std::cos(th);
    const double f = R > Rt ? t30 * ((R * R * R - Rt * Rt * Rt) / 3.0 - Rt * (R * R - Rt * Rt) / 2.0) : 0.0;
    removed += f * (i == 0 || i == n ? 1 : (i % 2 ? 4 : 2));
  }
  removed *= (M_PI / 3.0 / n) / 3.0;
  c.volume = area * H - removed;
  return c;
}

inline std::vector<OwnCase> own_cases() { return {own_block_corner(), own_through_hole(), own_sphere_pocket(), own_nut_chamfer()}; }

}  // namespace hexcut_test
