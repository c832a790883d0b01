#pragma once
/// \file InputStage.hh
/// Before a cut: the inputs are refused where no stage could work with them (coordinates out
/// of range, a tool that is not a closed, manifold, outward, self-intersection-free surface),
/// and the frame the cut computes in is fitted to them (CutFrame, CutContext.hh).
#include <hexcut/Cut/internal/CutContext.hh>
#include <hexcut/Tool/ToolCheck.hh>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>

namespace hexcut {

namespace detail {
/// Does the kernel offer `static optional<string> self_intersection(const Tool&)`?
template <class K, class T, class = void>
struct has_self_intersection : std::false_type {};
template <class K, class T>
struct has_self_intersection<K, T, std::void_t<decltype(K::self_intersection(std::declval<const T&>()))>> : std::true_type {};
}  // namespace detail

namespace internal {

/// Coordinates whose squares overflow (|x| > 1e150) make distances infinite; refused here, with
/// the place, rather than deep inside a stage. With `_check_tool`, the tool surface too (and,
/// when the kernel can tell, that it does not intersect itself).
template <class Kernel, class Mesh>
void check_inputs(const Mesh& _m, const ToolMesh& _tool, bool _check_tool) {
  constexpr double max_coordinate = 1e150;
  auto in_range = [&](const Vec3& _p) { return _p.allFinite() && _p.cwiseAbs().maxCoeff() <= max_coordinate; };
  for (auto v : _m.vertices())
    if (!in_range(_m.point(v)))
      throw Error("mesh node " + std::to_string(v.idx()) + ": coordinate non-finite or beyond 1e150");
  for (auto v : _tool.vertices())
    if (!in_range(detail::tool_vec3(_tool.point(v))))
      throw Error("tool vertex " + std::to_string(v.idx()) + ": coordinate non-finite or beyond 1e150");
  if (!_check_tool) return;
  check_tool(_tool, "tool");
  if constexpr (detail::has_self_intersection<Kernel, ToolMesh>::value)
    if (auto bad = Kernel::self_intersection(_tool)) throw ToolError("tool: " + *bad);
}

/// The frame of mesh and tool: scale the power of two that brings the largest side of their
/// box into [0.5, 1); the shift is exact too: the box centre rounded to a multiple of 2^k >=
/// the side, of which every coordinate in the box is a multiple of the ulp, so p - centre
/// needs no rounding and the frame holds exactly the input's geometry (coplanar stays
/// coplanar). A model within a few sizes of the origin is not shifted at all.
template <class Mesh>
CutFrame fit_frame(const Mesh& _m, const ToolMesh& _tool) {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max()), hi = -lo;
  for (auto v : _m.vertices()) { lo = lo.cwiseMin(_m.point(v)); hi = hi.cwiseMax(_m.point(v)); }
  for (auto v : _tool.vertices()) { const Vec3 p = detail::tool_vec3(_tool.point(v)); lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
  CutFrame f;
  if (!(hi.array() >= lo.array()).all()) return f;
  const double side = (hi - lo).maxCoeff();
  if (!(side > 0)) return f;
  f.scale = std::ldexp(1.0, -std::ilogb(side) - 1);
  const Vec3 mid = 0.5 * (lo + hi);
  if (mid.cwiseAbs().maxCoeff() > 4.0 * side) {
    const double grid = std::ldexp(1.0, std::ilogb(side) + 1);
    for (int k = 0; k < 3; ++k) f.centre[k] = std::round(mid[k] / grid) * grid;
  }
  return f;
}

/// A copy of the tool in the frame, its face normals computed there (face matching and the
/// matching's "behind the patch" test read them).
inline ToolMesh tool_in_frame(const ToolMesh& _tool, const CutFrame& _f) {
  ToolMesh tool(_tool);
  for (auto v : tool.vertices()) {
    const Vec3 p = _f.to_frame(detail::tool_vec3(tool.point(v)));
    tool.set_point(v, ToolMesh::Point(p.x(), p.y(), p.z()));
  }
  tool.update_face_normals();
  return tool;
}

}  // namespace internal
}  // namespace hexcut
