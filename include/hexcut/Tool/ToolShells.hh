#pragma once
/// \file ToolShells.hh
/// The connected shells of a tool surface, each as a tool of its own. Two closed shells in one
/// file that overlap make the file self-intersecting, yet they mean their union: cutting with
/// one shell after the other removes exactly that (mesh - A - B = mesh - (A u B)). The command
/// line does so when each shell alone is sound.
#include <hexcut/Core/Types.hh>
#include <hexcut/Tool/ToolCheck.hh>
#include <hexcut/Tool/ToolMesh.hh>
#include <string>
#include <vector>

namespace hexcut {

/// Shells (face components joined across edges) in the order of their first face.
inline std::vector<ToolMesh> split_shells(const ToolMesh& _t) {
  std::vector<int> comp(_t.n_faces(), -1);
  int n = 0;
  for (auto f0 : _t.faces()) {
    if (comp[f0.idx()] >= 0) continue;
    std::vector<ToolMesh::FaceHandle> stack{f0};
    comp[f0.idx()] = n;
    while (!stack.empty()) {
      auto f = stack.back();
      stack.pop_back();
      for (auto heh : _t.fh_range(f)) {
        auto g = _t.opposite_face_handle(heh);
        if (g.is_valid() && comp[g.idx()] < 0) { comp[g.idx()] = n; stack.push_back(g); }
      }
    }
    ++n;
  }
  std::vector<ToolMesh> out{static_cast<std::size_t>(n)};
  const detail::QuietOpenMesh quiet;  // (a non-manifold shell: check_tool says it in one line)
  std::vector<std::vector<ToolMesh::VertexHandle>> vmap(static_cast<std::size_t>(n), std::vector<ToolMesh::VertexHandle>(_t.n_vertices()));
  for (auto f : _t.faces()) {
    const int c = comp[f.idx()];
    std::vector<ToolMesh::VertexHandle> fv;
    for (auto v : _t.fv_range(f)) {
      auto& m = vmap[c][v.idx()];
      if (!m.is_valid()) m = out[c].add_vertex(_t.point(v));
      fv.push_back(m);
    }
    out[c].add_face(fv);
  }
  for (auto& s : out) s.update_face_normals();
  return out;
}

/// The tools a tool file stands for, cut one after the other: the file itself when it is sound
/// (closed, outward, not self-intersecting); its shells when only they overlap one another and
/// each alone is sound. Throws ToolError naming the file otherwise. `Kernel` supplies the exact
/// `static optional<string> self_intersection(const ToolMesh&)`.
template <class Kernel>
std::vector<ToolMesh> sound_tools(ToolMesh _t, const std::string& _name, std::vector<std::string>* _names = nullptr) {
  check_tool(_t, _name);
  std::vector<ToolMesh> out;
  auto bad = Kernel::self_intersection(_t);
  if (!bad) {
    if (_names) _names->push_back(_name);
    out.push_back(std::move(_t));
    return out;
  }
  std::vector<ToolMesh> shells = split_shells(_t);
  if (shells.size() < 2) throw ToolError(_name + ": " + *bad);
  for (std::size_t k = 0; k < shells.size(); ++k) {
    const std::string n = _name + " (shell " + std::to_string(k + 1) + ")";
    check_tool(shells[k], n);
    if (Kernel::self_intersection(shells[k])) throw ToolError(_name + ": " + *bad);
    if (_names) _names->push_back(n);
  }
  return shells;
}

}  // namespace hexcut
