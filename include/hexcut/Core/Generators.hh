#pragma once
/// \file Generators.hh
/// Structured hex grids, for tests, benchmarks and examples.
#include <hexcut/IO/MeshData.hh>

namespace hexcut {

/// An nx x ny x nz grid of hexes filling the box [lo, hi], nodes numbered x fastest.
inline MeshData make_grid(int _nx, int _ny, int _nz, const Vec3& _lo = Vec3(0, 0, 0), const Vec3& _hi = Vec3(1, 1, 1)) {
  MeshData d;
  d.points.reserve(std::size_t(_nx + 1) * (_ny + 1) * (_nz + 1));
  for (int k = 0; k <= _nz; ++k)
    for (int j = 0; j <= _ny; ++j)
      for (int i = 0; i <= _nx; ++i)
        d.points.emplace_back(_lo.x() + (_hi.x() - _lo.x()) * i / _nx, _lo.y() + (_hi.y() - _lo.y()) * j / _ny,
                              _lo.z() + (_hi.z() - _lo.z()) * k / _nz);
  auto id = [&](int i, int j, int k) { return i + (_nx + 1) * (j + (_ny + 1) * k); };
  d.hexes.reserve(std::size_t(_nx) * _ny * _nz);
  for (int k = 0; k < _nz; ++k)
    for (int j = 0; j < _ny; ++j)
      for (int i = 0; i < _nx; ++i)
        d.hexes.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k), id(i, j, k + 1),
                           id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)});
  return d;
}

} // namespace hexcut
