#pragma once
/// \file InputHexes.hh
/// What the command line does with unusable input hexes before it cuts:
///  - check_input_hexes() finds, in one pass, the mirrored hexes and the first unusable one;
///  - reorient_hexes(): a mirrored hex whose nine scaled Jacobians (eight corners and the
///    centre) are all negative has its node order mirrored (bottom and top quads swapped, as
///    some exporters write them); swapping them back makes it a good hex, so it is fixed.
///  - the unusable hex: any other hex with a value at or below flat_sj (inverted at a
///    corner, or flat: zero volume there) or a zero-length edge (Verdict's degenerate value),
///    or one with another hex's node inside it (first_overlapping_hex), cannot be cut around,
///    and the run is refused naming it.
/// The library's cut() itself only reports such hexes (CutReport::quality_in, notice).
#include <hexcut/Core/Parallel.hh>
#include <hexcut/IO/MeshData.hh>
#include <hexcut/Quality/ScaledJacobian.hh>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace hexcut {

/// A hex is flat when its least corner value is at most this (the product of its edge lengths
/// times 1e-6: flat to round-off of its own size, a singular stiffness matrix for a solver).
constexpr double input_flat_sj = 1e-6;

namespace detail {
inline std::array<double, 9> input_hex_values(const MeshData& _d, std::size_t _c) {
  std::array<Vec3, 8> p;
  for (int k = 0; k < 8; ++k) p[k] = _d.points[std::size_t(_d.hexes[_c][k])];
  std::array<double, 9> v;
  ScaledJacobian::corner_values(p, v);
  return v;
}
}  // namespace detail

/// A node of the mesh inside a hex it is not a node of: the hex overlaps others (a node
/// number edited, or a hex pulled across its neighbours). Such a hex passes every per-hex test,
/// yet no cut can be valid around it (the smoothing then works on overlapping cells).
struct OverlappingHex {
  std::size_t cell = 0;
  std::size_t node = 0;
};

/// The first hex (in order) with a node of another hex strictly inside it: farther than 0.05 of
/// its mean edge length inside each of its six faces (each face's plane through its centre,
/// normal to its diagonals, pointing away from the hex's centre; valid neighbours' nodes lie
/// outside by about an edge length). The points are counted into a grid of cells of about the
/// hexes' mean edge (coarser when the mesh is sparse, so the grid has at most about two cells
/// per point), so a valid mesh costs a few tests per hex. A hex gets at most 256 point tests (a
/// sliver across the mesh may then go unseen: none found is not a proof), so the work is in
/// proportion to the hexes; blocks of hexes run in parallel, the answer the same for any
/// thread count.
inline std::optional<OverlappingHex> first_overlapping_hex(const MeshData& _d) {
  const std::size_t nc = _d.hexes.size(), np = _d.points.size();
  if (nc < 2 || np >= (std::size_t(1) << 32)) return std::nullopt;
  auto corner = [&](std::size_t _c, int _k) -> const Vec3& { return _d.points[std::size_t(_d.hexes[_c][std::size_t(_k)])]; };
  double size = 0;
  for (std::size_t c = 0; c < nc; ++c) size += (corner(c, 6) - corner(c, 0)).norm();
  size *= 0.6 / double(nc);  // about an edge: a hex's box then spans two cells each way
  Vec3 lo = _d.points.front(), hi = lo;
  for (const Vec3& x : _d.points) { lo = lo.cwiseMin(x); hi = hi.cwiseMax(x); }
  if (!(size > 0) || !std::isfinite(size) || !(hi - lo).allFinite()) return std::nullopt;
  std::array<std::size_t, 3> n{};
  for (;;) {
    double cells = 1;
    for (int d = 0; d < 3; ++d) {
      n[std::size_t(d)] = std::size_t(std::min((hi[d] - lo[d]) / size, 1e9)) + 1;
      cells *= double(n[std::size_t(d)]);
    }
    if (cells <= 2.0 * double(np) + 1024) break;
    size *= 1.5;
  }
  auto cell = [&](const Vec3& _x, int _d) {
    return std::min(std::size_t(std::max((_x[_d] - lo[_d]) / size, 0.0)), n[std::size_t(_d)] - 1);
  };
  auto index = [&](std::size_t _i, std::size_t _j, std::size_t _k) { return (_i * n[1] + _j) * n[2] + _k; };
  // the points in cell order, coordinates beside their number: a column is read in one run
  std::vector<std::uint32_t> start(n[0] * n[1] * n[2] + 1, 0), order(np);
  std::vector<Vec3> sorted(np);
  for (const Vec3& x : _d.points) ++start[index(cell(x, 0), cell(x, 1), cell(x, 2)) + 1];
  for (std::size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t v = 0; v < np; ++v) {
      const std::uint32_t t = fill[index(cell(_d.points[v], 0), cell(_d.points[v], 1), cell(_d.points[v], 2))]++;
      order[t] = std::uint32_t(v);
      sorted[t] = _d.points[v];
    }
  }
  const auto& faces = hex_side_nodes();
  // the node of another hex inside hex c, or np
  auto node_inside = [&](std::size_t c) -> std::size_t {
    std::size_t tests = 0;
    const std::size_t budget = 256;
    Vec3 blo = corner(c, 0), bhi = blo;
    for (int k = 1; k < 8; ++k) { blo = blo.cwiseMin(corner(c, k)); bhi = bhi.cwiseMax(corner(c, k)); }
    // the six face planes, once a point lies strictly inside the box
    bool planes = false;
    std::array<Vec3, 6> fc, fn;
    double margin = 0;
    auto inside = [&](const Vec3& _x) {
      if (!planes) {
        Vec3 centre = Vec3::Zero();
        double edge = 0;
        for (int k = 0; k < 8; ++k) centre += corner(c, k) / 8.0;
        for (int e = 0; e < 4; ++e)
          edge += (corner(c, e) - corner(c, (e + 1) % 4)).norm() + (corner(c, e + 4) - corner(c, (e + 1) % 4 + 4)).norm() +
                  (corner(c, e) - corner(c, e + 4)).norm();
        margin = 0.05 * edge / 12.0;
        for (std::size_t f = 0; f < 6; ++f) {
          const auto& q = faces[f];
          fc[f] = 0.25 * (corner(c, q[0]) + corner(c, q[1]) + corner(c, q[2]) + corner(c, q[3]));
          Vec3 nrm = (corner(c, q[2]) - corner(c, q[0])).cross(corner(c, q[3]) - corner(c, q[1]));
          if (nrm.dot(fc[f] - centre) < 0) nrm = -nrm;
          const double l = nrm.norm();
          fn[f] = l > 0 ? Vec3(nrm / l) : Vec3::Zero();
        }
        planes = true;
      }
      for (std::size_t f = 0; f < 6; ++f)
        if (!((_x - fc[f]).dot(fn[f]) < -margin)) return false;
      return true;
    };
    const std::size_t i0 = cell(blo, 0), i1 = cell(bhi, 0), j0 = cell(blo, 1), j1 = cell(bhi, 1), k0 = cell(blo, 2), k1 = cell(bhi, 2);
    for (std::size_t i = i0; i <= i1 && tests < budget; ++i)
      for (std::size_t j = j0; j <= j1 && tests < budget; ++j) {
        ++tests;  // a column, even an empty one: a hex across many empty cells costs too
        for (std::size_t t = start[index(i, j, k0)]; t < start[index(i, j, k1) + 1] && tests < budget; ++t) {
          ++tests;
          const Vec3& x = sorted[t];
          if (!(x[0] > blo[0] && x[0] < bhi[0] && x[1] > blo[1] && x[1] < bhi[1] && x[2] > blo[2] && x[2] < bhi[2])) continue;
          const std::size_t v = order[t];
          if (std::find(_d.hexes[c].begin(), _d.hexes[c].end(), int(v)) != _d.hexes[c].end()) continue;
          if (inside(x)) return v;
        }
      }
    return np;
  };
  constexpr std::size_t block = 4096;
  std::vector<OverlappingHex> first((nc + block - 1) / block, OverlappingHex{nc, np});
  parallel_blocks(nc, block, [&](std::size_t _b, std::size_t _e) {
    for (std::size_t c = _b; c < _e; ++c)
      if (const std::size_t v = node_inside(c); v < np) { first[_b / block] = {c, v}; return; }
  });
  for (const OverlappingHex& o : first)
    if (o.cell < nc) return o;
  return std::nullopt;
}

struct UnusableHex {
  std::size_t cell = 0;
  std::string what;  ///< e.g. "inverted (scaled Jacobian -0.31 at a corner)"
};

/// What one pass over the input hexes found (each hex's nine values are computed once).
struct InputHexCheck {
  std::vector<std::size_t> mirrored;     ///< all nine values negative: fixable by reorientation
  std::optional<UnusableHex> unusable;   ///< the first other hex that is inverted, flat or degenerate
};

inline InputHexCheck check_input_hexes(const MeshData& _d) {
  InputHexCheck r;
  for (std::size_t c = 0; c < _d.hexes.size(); ++c) {
    const auto v = detail::input_hex_values(_d, c);
    double lo = 1e300;
    bool degenerate = false, mirrored = true;
    for (double x : v) {
      if (ScaledJacobian::is_degenerate(x)) degenerate = true;
      else lo = std::min(lo, x);
      mirrored = mirrored && x < -input_flat_sj && !ScaledJacobian::is_degenerate(x);
    }
    if (mirrored) { r.mirrored.push_back(c); continue; }
    if (r.unusable) continue;
    if (degenerate) r.unusable = UnusableHex{c, "degenerate (an edge of zero length)"};
    else if (lo <= input_flat_sj) {
      char b[96];
      std::snprintf(b, sizeof b, "%s (scaled Jacobian %.3g at a corner)", lo < -input_flat_sj ? "inverted" : "flat", lo);
      r.unusable = UnusableHex{c, b};
    }
  }
  if (!r.unusable)
    if (const auto o = first_overlapping_hex(_d))
      r.unusable = UnusableHex{o->cell, "overlaps other hexes (node " + std::to_string(o->node) + " lies inside it)"};
  return r;
}

/// Swaps the bottom and top quads of the given hexes (check_input_hexes().mirrored).
inline void reorient_hexes(MeshData& _d, const std::vector<std::size_t>& _cells) {
  for (std::size_t c : _cells)
    for (int k = 0; k < 4; ++k) std::swap(_d.hexes[c][k], _d.hexes[c][k + 4]);
}

}  // namespace hexcut
