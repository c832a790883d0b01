#pragma once
/// \file InputStage.hh
/// Before a cut: the inputs are refused where no stage could work with them (coordinates out
/// of range, a tool that is not a closed, manifold, outward, self-intersection-free surface),
/// and the frame the cut computes in is fitted to them (CutFrame, CutContext.hh).
#include <hexcut/Core/MeshParts.hh>
#include <hexcut/Cut/internal/CutContext.hh>
#include <hexcut/Tool/ToolCheck.hh>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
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

/// Two defects of the input's boundary that no cut can work with where the tool meets them:
///  - a crack: boundary quads of one body on the same four points but different nodes
///    (duplicated nodes along an internal surface of a body). Two bodies that touch so, as the
///    blocks of a multi-block mesh do at their interface, are cut one by one
///    (Core/MeshParts.hh) and are no crack. Where the tool's surface comes
///    within a quad's circumradius of such a quad, the cut would match both copies to the
///    same curves and faces (it hangs or folds there);
///  - a non-manifold boundary edge (on more than two boundary quads): the result's boundary
///    must be a closed manifold, so one farther than 2 h from the tool, whose hexes the cut
///    never touches, would only make it fail after all its work.
/// Both refuse the run (Error, one line with the place); anywhere else they are left alone.
template <class Kernel, class Mesh>
void check_mesh_boundary(const Mesh& _m, const ToolMesh& _tool) {
  using Key = std::array<double, 12>;
  auto key = [&](FaceHandle _f) {
    std::array<Vec3, 4> p;
    for (int i = 0; i < 4; ++i) p[std::size_t(i)] = _m.point(_m.face_vertices(_f)[i]);
    std::sort(p.begin(), p.end(), [](const Vec3& _a, const Vec3& _b) {
      return std::lexicographical_compare(_a.data(), _a.data() + 3, _b.data(), _b.data() + 3);
    });
    Key k;
    for (int i = 0; i < 4; ++i) for (int d = 0; d < 3; ++d) k[std::size_t(3 * i + d)] = p[std::size_t(i)][d];
    return k;
  };
  std::vector<std::pair<Key, FaceHandle>> faces;
  for (FaceHandle f : _m.boundary_faces()) faces.emplace_back(key(f), f);
  std::sort(faces.begin(), faces.end(), [](const auto& _a, const auto& _b) { return _a.first < _b.first; });
  int n_bodies = 0;
  const std::vector<int> body = cell_bodies(_m, n_bodies);
  auto body_of = [&](FaceHandle _f) { return body[std::size_t(_m.face_cells(_f)[0].idx())]; };
  std::vector<FaceHandle> crack;
  for (std::size_t i = 0; i + 1 < faces.size(); ++i)
    if (faces[i].first == faces[i + 1].first && body_of(faces[i].second) == body_of(faces[i + 1].second)) {
      crack.push_back(faces[i].second);
      crack.push_back(faces[i + 1].second);
    }
  std::vector<EdgeHandle> nonmanifold;
  for (EdgeHandle e : _m.edges()) {
    if (!_m.is_boundary(e)) continue;
    int nb = 0;
    for (FaceHandle f : _m.edge_faces(e)) nb += _m.is_boundary(f);
    if (nb > 2) nonmanifold.push_back(e);
  }
  if (crack.empty() && nonmanifold.empty()) return;
  const Kernel k(_tool);
  const double h = mean_edge_length(_m);
  auto at = [](const Vec3& _p) {
    char b[96];
    std::snprintf(b, sizeof b, "%.6g %.6g %.6g", _p.x(), _p.y(), _p.z());
    return std::string(b);
  };
  std::size_t n_reached = 0;
  Vec3 first = Vec3::Zero();
  for (FaceHandle f : crack) {
    Vec3 c = Vec3::Zero();
    for (VertexHandle v : _m.face_vertices(f)) c += 0.25 * _m.point(v);
    double r = 0;
    for (VertexHandle v : _m.face_vertices(f)) r = std::max(r, (_m.point(v) - c).norm());
    if (k.within(c, r)) { if (n_reached++ == 0) first = c; }
  }
  if (n_reached > 0)
    throw Error("the tool crosses a crack in the mesh: " + std::to_string(n_reached) +
                " boundary faces lie on the same points as other boundary faces (duplicated nodes; the first near " + at(first) +
                "); merge the nodes there, or keep the tool away from them");
  std::size_t n_far = 0;
  for (EdgeHandle e : nonmanifold) {
    const Vec3 mid = 0.5 * (_m.point(_m.edge_vertices(e)[0]) + _m.point(_m.edge_vertices(e)[1]));
    if (!k.inside(mid) && !k.within(mid, 2.0 * h)) { if (n_far++ == 0) first = mid; }
  }
  if (n_far > 0)
    throw Error("the mesh's boundary is not a manifold: " + std::to_string(n_far) + (n_far == 1 ? " edge lies" : " edges lie") +
                " on more than two boundary faces away from the tool (the first near " + at(first) +
                "), so no cut can give a valid mesh; repair the mesh there");
}

/// Coordinates whose squares overflow (|x| > 1e150) make distances infinite; refused here, with
/// the place, rather than deep inside a stage. With `_check_tool`, the tool surface too (and,
/// when the kernel can tell, that it does not intersect itself). Then the mesh's boundary
/// where the tool meets it (check_mesh_boundary).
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
  if (_check_tool) {
    check_tool(_tool, "tool");
    if constexpr (detail::has_self_intersection<Kernel, ToolMesh>::value)
      if (auto bad = Kernel::self_intersection(_tool)) throw ToolError("tool: " + *bad);
  }
  check_mesh_boundary<Kernel>(_m, _tool);  // (its kernel needs a sound tool)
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
