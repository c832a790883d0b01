#pragma once
/// \file LocalRefinement.hh
/// Stage 0, before the NAGES: where the tool curves too tightly for the input's cells, the
/// hexes around it are 3-refined (Core/Refinement.hh), so the new boundary follows the tool
/// within a set fraction of the cell size instead of cutting its curve with quads of edge h.
///
/// Why the criterion reads as it does: a boundary quad of edge h on a surface of curvature k
/// strays from it by the sagitta of its diagonal (sqrt 2 h), k h^2 / 4. Where that exceeds
/// `chord_tol` h (with h the local edge length), the nodes within `band` h of the tool are
/// marked; refinement cuts that error ninefold. Curvature is read off the tool at the scale of
/// the cells (detail::ToolCurvature).
///
/// Everything on the mesh follows the split (its dynamic properties, so provenance and sets):
/// a child hex inherits its parent's cell properties, with side-set masks moved onto the child
/// faces that lie on the parent's; a new node gets the real-valued vertex properties by its
/// exact trilinear weights, is in a node set when every node it interpolates is, and has no
/// input node (hexcut_origin_node -1).
#include <hexcut/Core/Handles.hh>
#include <hexcut/Core/Refinement.hh>
#include <hexcut/Tool/ToolMesh.hh>
#include <cmath>
#include <string>
#include <vector>

namespace hexcut {

/// Knobs of the local refinement stage.
struct RefineOptions {
  /// Refine where a boundary quad would stray from the tool by more than this (x local h):
  /// the accuracy the cut promises for its new boundary.
  double chord_tol = 0.1;
  /// Mark the nodes within this distance (x local h) of a face that needs it: the cut surface
  /// and the pillow layer lie within a cell of the tool.
  double band = 1.0;
  bool enabled = true;
  /// The validity fallback's step 3: when a cut had to let a feature go (`loosen`, `unmatch_*`,
  /// `no_path`) or reached no valid mesh, cut again from the input refined in the whole band
  /// round the tool, and keep the better of the two (HexCutterT::cut). Finer cells give the
  /// curves distinct nodes where features lie closer than a cell and the matched rows room to
  /// turn.
  bool retry = true;
  /// Refine the whole band whatever the curvature (what the retry sets) ...
  bool force = false;
  /// ... or, when these are given, the band within `focus_radius` (x local h) of them: the
  /// places where the first cut gave something up, so the retry refines there and not round
  /// the whole tool.
  std::vector<Vec3> focus;
  double focus_radius = 3.0;
};

struct RefineStats {
  std::size_t marked = 0;          ///< nodes the criterion marked
  std::size_t closure = 0;         ///< nodes close_marks added
  std::size_t refined_hexes = 0;   ///< input hexes split
  std::size_t new_hexes = 0;       ///< hexes added (net)
  double min_radius_h = 0;         ///< least curvature radius that asked for it, in local h (0: none)
};

namespace detail {

/// Tool face curvature at the scale of the cells: for a face, the largest angle between its
/// normal and that of a face of the same smooth patch 0.5 to 1.5 `scale` away, over their
/// distance. Read at that scale, the estimate is what a quad of that size sees, and the noise
/// of small or uneven triangles (whose normals tilt a little each way) averages out; a crease
/// between patches is a feature curve, not curvature. Computed on demand (only the faces
/// nearest to mesh nodes are asked) and kept; a search stops after 4096 faces.
class ToolCurvature {
public:
  ToolCurvature(const ToolMesh& _t, const std::vector<int>& _face_patch, double _scale)
      : patch_(_face_patch), scale_(_scale), k_(_t.n_faces(), -1.0), c_(_t.n_faces()), n_(_t.n_faces()),
        nb_(_t.n_faces(), {-1, -1, -1}), seen_(_t.n_faces(), -1) {
    for (auto f : _t.faces()) {
      std::array<Vec3, 3> v;
      int i = 0;
      for (auto vh : _t.fv_range(f)) { const auto& p = _t.point(vh); v[i++] = Vec3(p[0], p[1], p[2]); }
      c_[f.idx()] = (v[0] + v[1] + v[2]) / 3.0;
      const Vec3 nn = (v[1] - v[0]).cross(v[2] - v[0]);
      n_[f.idx()] = nn.norm() > 0 ? Vec3(nn.normalized()) : Vec3::Zero();
      i = 0;
      for (auto heh : _t.fh_range(f)) {
        auto g = _t.opposite_face_handle(heh);
        nb_[f.idx()][i++] = g.is_valid() ? g.idx() : -1;
      }
    }
  }
  double at(int _f) {
    if (k_[_f] >= 0) return k_[_f];
    double k = 0;
    if (!n_[_f].isZero()) {
      queue_.assign(1, _f);
      seen_[_f] = _f;
      for (std::size_t q = 0; q < queue_.size() && queue_.size() < 4096; ++q)
        for (int g : nb_[queue_[q]]) {
          if (g < 0 || seen_[g] == _f || patch(g) != patch(_f)) continue;
          seen_[g] = _f;
          const double d = (c_[g] - c_[_f]).norm();
          if (d > 1.5 * scale_) continue;
          queue_.push_back(g);
          if (d < 0.5 * scale_ || n_[g].isZero()) continue;
          k = std::max(k, std::acos(std::clamp(n_[_f].dot(n_[g]), -1.0, 1.0)) / d);
        }
    }
    return k_[_f] = k;
  }

private:
  int patch(int _f) const { return std::size_t(_f) < patch_.size() ? patch_[_f] : 0; }
  const std::vector<int>& patch_;
  double scale_;
  std::vector<double> k_;
  std::vector<Vec3> c_, n_;
  std::vector<std::array<int, 3>> nb_;
  std::vector<int> seen_, queue_;
};

}  // namespace detail

/// Refines `_m` (topology built) around the parts of the tool that its cells are too coarse
/// for; `_tk` answers closest-point queries on the tool, `_face_patch` is the tool's smooth-patch
/// labelling. Leaves the mesh as it was when nothing needs it.
template <class Mesh, class Kernel>
RefineStats refine_near_curvature(Mesh& _m, const ToolMesh& _tool, const std::vector<int>& _face_patch, const Kernel& _tk,
                                  const RefineOptions& _o) {
  RefineStats st;
  if (!_o.enabled || _m.n_cells() == 0) return st;
  // local cell size at each node: the mean length of its edges
  const std::size_t nv = _m.n_vertices();
  std::vector<double> hl(nv, 0.0);
  std::vector<int> deg(nv, 0);
  double hsum = 0;
  for (auto e : _m.edges()) {
    const auto& ev = _m.edge_vertices(e);
    const double l = (_m.point(ev[0]) - _m.point(ev[1])).norm();
    hsum += l;
    for (auto v : ev) { hl[v.idx()] += l; ++deg[v.idx()]; }
  }
  if (!(hsum > 0)) return st;
  detail::ToolCurvature kappa(_tool, _face_patch, hsum / double(_m.n_edges()));
  // Nodes near the tool, and whether any lies near a face its cells are too coarse for. When
  // one does, the whole band round the tool is refined: the cut surface then crosses no
  // transition hexes where it turns from a curved face into a flat one (a fillet into its
  // walls), which would be moved by a coarse cell's distance and fold.
  std::vector<unsigned char> marked(nv, 0);
  double min_r = 0;
  for (std::size_t v = 0; v < nv; ++v) {
    if (!deg[v]) continue;
    const double h = hl[v] / deg[v];
    const Vec3& p = _m.point(VertexHandle(int(v)));
    const Vec3 pad = Vec3::Constant(_o.band * h);
    if (((p + pad).array() < _tk.bbox_min().array()).any() || ((p - pad).array() > _tk.bbox_max().array()).any()) continue;
    const auto c = _tk.closest(p);
    if (c.face < 0 || c.sq_dist > _o.band * _o.band * h * h) continue;
    if (_o.force && !_o.focus.empty()) {
      bool near = false;
      const double r2 = _o.focus_radius * _o.focus_radius * h * h;
      for (const Vec3& f : _o.focus) near = near || (f - p).squaredNorm() <= r2;
      if (!near) continue;
    }
    marked[v] = 1;
    ++st.marked;
    const double k = kappa.at(c.face);
    if (!(k * h > 4.0 * _o.chord_tol)) continue;
    const double r = 1.0 / (k * h);
    min_r = min_r == 0 ? r : std::min(min_r, r);
  }
  if (min_r == 0 && !_o.force) { st.marked = 0; return st; }
  if (!st.marked) return st;
  // only where the tool cuts the mesh: a tool that passes near without entering leaves it as it was
  bool in = false, out = false;
  for (std::size_t v = 0; v < nv && !(in && out); ++v)
    if (marked[v]) (_tk.inside(_m.point(VertexHandle(int(v)))) ? in : out) = true;
  if (!(in && out)) { st.marked = 0; return st; }
  st.min_radius_h = min_r;

  std::vector<Vec3> pts(_m.points().begin(), _m.points().end());
  std::vector<std::array<int, 8>> hexes;
  std::vector<CellHandle> cell_of;
  for (CellHandle c : _m.cells()) {
    std::array<int, 8> h;
    for (int i = 0; i < 8; ++i) h[i] = _m.cell_vertices(c)[i].idx();
    hexes.push_back(h);
    cell_of.push_back(c);
  }
  st.closure = close_marks(hexes, marked);
  const RefinedMesh R = refine_marked(pts, hexes, marked);
  st.refined_hexes = R.refined_hexes;
  if (!R.refined_hexes) return st;

  // new nodes, with their vertex properties interpolated or derived from their sources
  for (std::size_t i = nv; i < R.points.size(); ++i) _m.add_vertex(R.points[i]);
  for (const auto& [name, type] : _m.vertex_properties().list()) {
    if (*type == typeid(double)) {
      auto& p = _m.property(_m.template find_vertex_property<double>(name));
      for (std::size_t i = 0; i < R.sources.size(); ++i) {
        double s = 0;
        for (const auto& [v, w] : R.sources[i]) s += (w / 1728.0) * p[v];
        p[nv + i] = s;
      }
    } else if (*type == typeid(Vec3)) {
      auto& p = _m.property(_m.template find_vertex_property<Vec3>(name));
      for (std::size_t i = 0; i < R.sources.size(); ++i) {
        Vec3 s = Vec3::Zero();
        for (const auto& [v, w] : R.sources[i]) s += (w / 1728.0) * p[v];
        p[nv + i] = s;
      }
    } else if (*type == typeid(int)) {
      auto& p = _m.property(_m.template find_vertex_property<int>(name));
      const bool set = name.rfind("hexcut:nset:", 0) == 0;
      for (std::size_t i = 0; i < R.sources.size(); ++i) {
        if (set) {
          int all = 1;
          for (const auto& [v, w] : R.sources[i]) all = all && p[v];
          p[nv + i] = all;
        } else if (name == "hexcut_origin_node") {
          p[nv + i] = -1;
        }
      }
    }
  }
  // child hexes: the parent's properties, side-set masks moved onto the child faces on them
  std::vector<std::string> side_props;
  for (const auto& [name, type] : _m.cell_properties().list())
    if (*type == typeid(int) && name.rfind("hexcut:side:", 0) == 0) side_props.push_back(name);
  std::vector<unsigned char> split(hexes.size(), 0);
  for (std::size_t k = 0; k < R.hexes.size(); ++k) {
    const int p = R.parent[k];
    if (R.hexes[k] == hexes[p]) continue;  // kept whole (no child equals its parent)
    split[p] = 1;
    typename Mesh::CellVertices cv;
    for (int i = 0; i < 8; ++i) cv[i] = VertexHandle(R.hexes[k][i]);
    CellHandle ch = _m.add_cell(cv);
    _m.copy_properties(cell_of[p], ch);
    for (const auto& name : side_props) {
      auto ph = _m.template find_cell_property<int>(name);
      const int pm = _m.property(ph, cell_of[p]);
      int cm = 0;
      for (int f = 0; f < 6; ++f)
        if (R.parent_face[k][f] >= 0 && ((pm >> R.parent_face[k][f]) & 1)) cm |= 1 << f;
      _m.property(ph, ch) = cm;
    }
  }
  for (std::size_t p = 0; p < hexes.size(); ++p)
    if (split[p]) _m.delete_cell(cell_of[p]);
  const std::size_t before = hexes.size();
  _m.garbage_collection();
  _m.update_topology();
  st.new_hexes = _m.n_cells() - before;
  return st;
}

}  // namespace hexcut
