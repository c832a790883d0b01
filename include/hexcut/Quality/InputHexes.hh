#pragma once
/// \file InputHexes.hh
/// What the command line does with unusable input hexes before it cuts:
///  - check_input_hexes() finds, in one pass, the mirrored hexes and the first unusable one;
///  - reorient_hexes(): a mirrored hex whose nine scaled Jacobians (eight corners and the
///    centre) are all negative has its node order mirrored (bottom and top quads swapped, as
///    some exporters write them); swapping them back makes it a good hex, so it is fixed.
///  - the unusable hex: any other hex with a value at or below flat_sj (inverted at a
///    corner, or flat: zero volume there) or a zero-length edge (Verdict's degenerate value)
///    cannot be cut around, and the run is refused naming it.
/// The library's cut() itself only reports such hexes (CutReport::quality_in, notice).
#include <hexcut/IO/MeshData.hh>
#include <hexcut/Quality/ScaledJacobian.hh>

#include <algorithm>
#include <array>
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
  return r;
}

/// Swaps the bottom and top quads of the given hexes (check_input_hexes().mirrored).
inline void reorient_hexes(MeshData& _d, const std::vector<std::size_t>& _cells) {
  for (std::size_t c : _cells)
    for (int k = 0; k < 4; ++k) std::swap(_d.hexes[c][k], _d.hexes[c][k + 4]);
}

}  // namespace hexcut
