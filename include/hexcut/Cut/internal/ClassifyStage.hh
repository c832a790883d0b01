#pragma once
/// \file ClassifyStage.hh
/// Stage 3 of the paper, decided before matching: which hexes lie inside the tool (a node
/// deeper than delete_depth, unless the hex holds a thin wall), the cut surface Q between the
/// kept and the deleted hexes, and the cuts that end here (no hex goes, whole components go, a
/// tool part the nodes cannot see).
#include <hexcut/Cut/internal/BoundarySide.hh>
#include <hexcut/Cut/internal/CutContext.hh>
#include <hexcut/Cut/internal/ReportStage.hh>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

namespace hexcut {
namespace internal {

/// A closed part of the tool (faces connected through vertices) that lies inside the mesh
/// while no mesh node lies inside it: one of its vertices, else nothing.
template <class Ctx>
std::optional<Vec3> void_shell(const Ctx& _c) {
  const ToolMesh& tool = _c.tool;
  // shells by union-find over the faces' vertices
  std::vector<int> up(tool.n_vertices());
  for (std::size_t i = 0; i < up.size(); ++i) up[i] = int(i);
  auto find = [&](int x) { while (up[x] != x) x = up[x] = up[up[x]]; return x; };
  for (auto f : tool.faces()) {
    int first = -1;
    for (auto v : tool.fv_range(f)) {
      if (first < 0) first = find(v.idx());
      else up[find(v.idx())] = first;
    }
  }
  struct Box { Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300); int vertex = -1; bool has_node = false; };
  std::vector<Box> box(up.size());
  for (auto v : tool.vertices()) {
    if (tool.status(v).deleted() || tool.valence(v) == 0) continue;
    Box& b = box[find(v.idx())];
    const Vec3 p = detail::tool_vec3(tool.point(v));
    b.lo = b.lo.cwiseMin(p);
    b.hi = b.hi.cwiseMax(p);
    if (b.vertex < 0) b.vertex = v.idx();
  }
  std::vector<int> shells;
  for (std::size_t i = 0; i < box.size(); ++i) if (box[i].vertex >= 0) shells.push_back(int(i));
  for (VertexHandle v : _c.mesh.vertices()) {
    const Vec3& p = _c.mesh.point(v);
    for (int s : shells) {
      Box& b = box[s];
      if (b.has_node || (p.array() < b.lo.array()).any() || (p.array() > b.hi.array()).any()) continue;
      if (_c.tk().inside(p)) b.has_node = true;
    }
  }
  for (int s : shells) {
    const Box& b = box[s];
    if (b.has_node) continue;
    const Vec3 p = detail::tool_vec3(tool.point(ToolMesh::VertexHandle(b.vertex)));
    if (_c.bk().inside(p)) return p;
  }
  return std::nullopt;
}

/// Marks the hexes to delete (_c.deletion, _c.n_removed). Throws Error when every hex goes.
template <class Ctx>
void classify_hexes(Ctx& _c) {
  const auto& tk = _c.tk();
  const double h = _c.h();
  _c.deletion = _c.timed("classify", [&](StageReport& st) {
    // Node depth inside the tool (0, or infinite when deeper than the deletion depth), in
    // blocks of consecutive nodes (usually neighbours). Inside or not: the previous node's
    // answer holds when the segment between them meets no tool face (an exact test, and far
    // cheaper than a ray to infinity); any contact falls back to the exact inside test.
    std::vector<double> depth(_c.mesh.n_vertices(), 0.0);
    parallel_blocks(_c.mesh.n_vertices(), 256, [&](std::size_t b, std::size_t e) {
      const Vec3* prev = nullptr;
      bool prev_in = false;
      for (std::size_t v = b; v < e; ++v) {
        const Vec3& p = _c.mesh.point(VertexHandle(int(v)));
        bool in = false;
        if (!((p.array() < tk.bbox_min().array()).any() || (p.array() > tk.bbox_max().array()).any()))
          in = prev && !tk.do_intersect_segment(*prev, p) ? prev_in : tk.inside(p);
        prev = &p;
        prev_in = in;
        // only "deeper than the deletion depth" matters: a ball test, not a distance
        if (in) depth[v] = tk.within(p, _c.options.delete_depth * h) ? 0.0 : std::numeric_limits<double>::infinity();
      }
    });
    // A marked hex whose centre lies in material between two tool faces less than
    // thin_wall x h apart holds a thin wall (measured along the normal at the nearest tool
    // point, from the centre to the tool on the far side): it stays.
    const double wall = _c.options.thin_wall * h;
    auto thin = [&](CellHandle c) {
      if (!(wall > 0)) return false;
      const Vec3 g = _c.mesh.cell_centroid(c);
      if (tk.inside(g)) return false;
      const auto near = tk.closest(g);
      const Vec3 d = g - near.point;
      const double l = d.norm();
      if (!(l > 1e-9 * h) || l >= wall) return false;
      return tk.do_intersect_segment(g, g + (wall - l) / l * d);
    };
    // a hex the tool surface does not cross lies wholly on one side, which its nodes decided
    const Vec3 tlo = tk.bbox_min(), thi = tk.bbox_max();
    auto centre_inside = [&](CellHandle c) {
      const auto p = _c.mesh.cell_points(c);
      Vec3 lo = p[0], hi = p[0], g = Vec3::Zero();
      for (const auto& x : p) { lo = lo.cwiseMin(x); hi = hi.cwiseMax(x); g += x / 8.0; }
      if ((hi.array() < tlo.array()).any() || (lo.array() > thi.array()).any()) return false;
      return tk.do_intersect_box(lo, hi) && tk.inside(g);
    };
    auto r = classify_cells(_c.mesh, depth, _c.options.delete_depth * h, thin, centre_inside);
    st.counts = {{"inside", double(r.n_inside)}, {"restored", double(r.n_restored)}, {"thin", double(r.n_thin)},
                 {"centre_inside", double(r.n_centre)}, {"dropped", double(r.n_dropped)}};
    return r;
  });
  // the flags become a cell property (one per cell storage index, as classify_cells made them)
  _c.remove.emplace(_c.mesh, "remove", 0);
  std::vector<unsigned char>& flags = _c.remove->values();
  flags = std::move(_c.deletion.remove);
  _c.n_removed = 0;
  for (auto r : flags) _c.n_removed += r;
  if (_c.mesh.n_cells() > 0 && _c.n_removed == _c.mesh.n_cells()) {
    // Every hex goes. Swallowed, unless some material outside the tool remains: a layer or
    // sliver thinner than the cells, which no hex can hold (ends_before_matching says where).
    double far = 0;
    Vec3 at = Vec3::Zero();
    for (VertexHandle v : _c.mesh.vertices()) {
      const Vec3& p = _c.mesh.point(v);
      if (tk.inside(p)) continue;
      const double d = (p - tk.closest(p).point).norm();
      if (d > far) { far = d; at = p; }
    }
    if (!(far > _c.options.delete_depth * h))
      throw SwallowedError("the tool swallows the whole mesh: all " + std::to_string(_c.mesh.n_cells()) + " hexes lie inside it");
    _c.unresolved_leftover = std::make_pair(at, far / h);
  }
}

/// Builds the cut surface Q, or ends the cut where there is nothing to match: a tool part
/// inside the mesh between its nodes (refused, by place), whole components inside the tool
/// (they go, nothing else changes), or no hex to delete (unchanged, unless the tool lies
/// between the nodes of a hex). True when the cut ended here (the report is finished).
template <class Ctx>
bool ends_before_matching(Ctx& _c) {
  CutReport& r = _c.report;
  if (_c.unresolved_leftover) {
    ResultCheck chk = check_result(_c.mesh, _c.tk(), {});
    set_verdict(_c, chk);
    r.valid = false;
    char b[240];
    const Vec3 g = _c.frame.to_world(_c.unresolved_leftover->first);
    std::snprintf(b, sizeof b, "the tool holds every hex, but leaves material outside it up to %.2g h thick near "
                  "(%.6g %.6g %.6g): the hexes cannot resolve it (refine the mesh there)",
                  _c.unresolved_leftover->second, g.x(), g.y(), g.z());
    r.invalid_reason = "the cut could not reach a valid mesh: " + std::string(b);
    r.unchanged = true;
    finish_report(_c);
    return true;
  }
  if (auto where = void_shell(_c)) {
    ResultCheck chk = check_result(_c.mesh, _c.tk(), {});  // names the hexes whose centroid it holds
    set_verdict(_c, chk);
    r.valid = false;
    char b[200];
    const Vec3 g = _c.frame.to_world(*where);
    std::snprintf(b, sizeof b, "a part of the tool near (%.6g %.6g %.6g) lies inside the mesh between its nodes: "
                  "the hexes cannot resolve it (refine the mesh there)", g.x(), g.y(), g.z());
    r.invalid_reason = chk.valid() ? "the cut could not reach a valid mesh: " + std::string(b) : r.invalid_reason + " (" + b + ")";
    r.unchanged = true;
    finish_report(_c);
    return true;
  }
  const auto& tk = _c.tk();
  const BoundarySideT<std::remove_reference_t<decltype(_c.mesh)>, typename Ctx::Kernel> bside(
      _c.mesh, _c.boundary, tk, _c.options.delete_depth * _c.h());
  _c.surface = build_cut_surface(_c.mesh, _c.boundary, _c.removed(),
                                 [&](const Vec3& _p, std::size_t _bi) { return bside.removed(_p, _bi); });
  if (!_c.surface.empty()) return false;
  if (_c.n_removed > 0) {
    // The hexes to go meet no hex that stays: whole components of the mesh lie inside the
    // tool. They go, and nothing else changes.
    const std::size_t n_before = _c.mesh.n_cells();
    delete_marked_cells(_c.mesh, _c.removed());
    r.notice = "the tool swallows " + std::to_string(_c.n_removed) + " of the " + std::to_string(n_before) +
               " hexes, whole parts of the mesh not connected to the rest; they are removed";
    set_verdict(_c, check_result(_c.mesh, tk, {}));
    finish_report(_c);
    return true;
  }
  // No hex goes. Unchanged is the right answer only if no hex holds tool material either (a
  // tool smaller than a hex, between its nodes, is a void the mesh cannot resolve).
  ResultCheck chk = check_result(_c.mesh, tk, {});
  r.unchanged = true;
  if (!chk.inside_tool.empty()) {
    set_verdict(_c, chk);
    r.invalid_reason += " (the tool lies between the nodes of these hexes: refine the mesh there)";
    r.notice = "the tool lies inside hexes without reaching their nodes";
  } else {
    const std::string before = r.notice;  // e.g. inverted input hexes
    r.notice = _c.nages.empty() ? "the tool misses the mesh; the mesh is unchanged" : "the tool only touches the mesh; the mesh is unchanged";
    if (!before.empty()) r.notice += "; " + before;
  }
  finish_report(_c);
  return true;
}

}  // namespace internal
}  // namespace hexcut
