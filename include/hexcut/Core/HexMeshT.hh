#pragma once
/// \file HexMeshT.hh
/// \class HexMeshT HexMeshT.hh <hexcut/Core/HexMeshT.hh>
/// An all-hexahedral mesh: nodes and hexes as given, plus unique faces and edges derived once
/// from the hexes, with their adjacency and boundary flags.
///
/// Node order of a hex is VTK's VTK_HEXAHEDRON (type 12): 0-3 the bottom quad, counter-clockwise
/// seen from the top, 4-7 the top quad with node i+4 above node i. The six local faces are listed
/// in hex_faces() with outward orientation; the twelve local edges in hex_edges().
///
/// Topology is derived from the cells and does not depend on positions, so moving nodes keeps it
/// valid. Adding or deleting cells marks it stale; garbage_collection() (after deletions) or
/// update_topology() (after additions) rebuilds it. Vertex and cell properties follow the
/// entities through both; face and edge properties are reset because faces and edges are
/// re-derived.
#include <hexcut/Core/Handles.hh>
#include <hexcut/Core/Properties.hh>
#include <hexcut/Core/Types.hh>
#include <cassert>
#include <type_traits>
#include <utility>
#include <vector>

namespace hexcut {

/// Mesh traits. Honestly: there is one concrete mesh, HexMesh, with double-precision Eigen
/// points (Vec3) and int handles, and the traits carry no choice of Scalar, Point or Index.
/// Every stage computes in double, in a frame whose scaling and shift are exact in double
/// (HexCutterT.hh), and the CGAL kernel's exact predicates read those doubles; a float or
/// custom point type would silently lose the exactness the cut is built on, and a different
/// index type buys nothing at the sizes a cut handles. The parameter stays so that HexMeshT
/// keeps OpenMesh's shape; a traits type that names another Point is refused (static_assert).
struct DefaultHexMeshTraits {
  using Point = Vec3;
};

/// A contiguous read-only range of handles (what the circulators return).
template <class H>
class HandleSpan {
public:
  HandleSpan(const H* _b, const H* _e) : b_(_b), e_(_e) {}
  const H* begin() const { return b_; }
  const H* end() const { return e_; }
  std::size_t size() const { return std::size_t(e_ - b_); }
  bool empty() const { return b_ == e_; }
  const H& operator[](std::size_t _i) const { return b_[_i]; }

private:
  const H* b_;
  const H* e_;
};

/// A range over all handles 0..n-1 of one kind, skipping entities a predicate rejects.
template <class H, class Skip>
class EntityRange {
public:
  class iterator {
  public:
    iterator(int _i, int _n, const Skip* _s) : i_(_i), n_(_n), s_(_s) { advance(); }
    H operator*() const { return H(i_); }
    iterator& operator++() { ++i_; advance(); return *this; }
    bool operator!=(const iterator& _o) const { return i_ != _o.i_; }
    bool operator==(const iterator& _o) const { return i_ == _o.i_; }

  private:
    void advance() { while (i_ < n_ && (*s_)(i_)) ++i_; }
    int i_, n_;
    const Skip* s_;
  };
  EntityRange(int _n, Skip _s) : n_(_n), s_(std::move(_s)) {}
  iterator begin() const { return iterator(0, n_, &s_); }
  iterator end() const { return iterator(n_, n_, &s_); }

private:
  int n_;
  Skip s_;
};

template <class Traits = DefaultHexMeshTraits>
class HexMeshT {
  static_assert(std::is_same_v<typename Traits::Point, Vec3>,
                "HexMeshT: points are hexcut::Vec3 (Eigen::Vector3d); hexcut has one concrete mesh type (see DefaultHexMeshTraits)");

public:
  using Point = Vec3;
  using CellVertices = std::array<VertexHandle, 8>;
  using FaceVertices = std::array<VertexHandle, 4>;

  /// Local faces of a hex in VTK order, each oriented outward (right-hand rule).
  static constexpr std::array<std::array<int, 4>, 6> hex_faces() {
    return {{{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}};
  }
  static constexpr std::array<std::array<int, 2>, 12> hex_edges() {
    return {{{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}}};
  }
  /// The three neighbours of each local node along hex edges.
  static constexpr std::array<std::array<int, 3>, 8> hex_corner_neighbours() {
    return {{{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7}, {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}}};
  }

  // --- building -----------------------------------------------------------------------------
  VertexHandle add_vertex(const Point& _p) {
    points_.push_back(_p);
    vprops_.resize(points_.size());
    topology_valid_ = false;
    return VertexHandle(int(points_.size()) - 1);
  }
  /// Adds a hex in VTK node order. Topology is stale until update_topology().
  CellHandle add_cell(const CellVertices& _v) {
    cells_.push_back(_v);
    cell_deleted_.push_back(0);
    cprops_.resize(cells_.size());
    topology_valid_ = false;
    return CellHandle(int(cells_.size()) - 1);
  }
  /// Appends another mesh's nodes and cells (with their properties: PropertyContainer::append),
  /// the cells renumbered onto the appended nodes; a mesh of several parts, joined. The topology
  /// is to be built again.
  void append(const HexMeshT& _o) {
    const std::size_t nv = points_.size(), nc = cells_.size();
    vprops_.append(_o.vprops_, nv, _o.points_.size());
    cprops_.append(_o.cprops_, nc, _o.cells_.size());
    points_.insert(points_.end(), _o.points_.begin(), _o.points_.end());
    for (std::size_t c = 0; c < _o.cells_.size(); ++c) {
      CellVertices cv = _o.cells_[c];
      for (auto& v : cv) v = VertexHandle(v.idx() + int(nv));
      cells_.push_back(cv);
      cell_deleted_.push_back(_o.cell_deleted_[c]);
      n_deleted_cells_ += _o.cell_deleted_[c] != 0;
    }
    topology_valid_ = false;
  }
  void reserve(std::size_t _nv, std::size_t _nc) { points_.reserve(_nv); cells_.reserve(_nc); cell_deleted_.reserve(_nc); }
  void clear() { *this = HexMeshT(); }

  /// Derives faces, edges, adjacency and boundary flags from the live cells.
  void update_topology();
  bool topology_valid() const { return topology_valid_; }

  // --- deletion -----------------------------------------------------------------------------
  /// Marks a cell deleted; it is skipped by cells() at once and removed by garbage_collection().
  void delete_cell(CellHandle _ch) {
    if (!cell_deleted_[_ch.idx()]) { cell_deleted_[_ch.idx()] = 1; ++n_deleted_cells_; topology_valid_ = false; }
  }
  bool is_deleted(CellHandle _ch) const { return cell_deleted_[_ch.idx()] != 0; }
  /// Removes deleted cells and the vertices no live cell uses, renumbers both (keeping their
  /// order and their properties), then rebuilds the topology. Returns the old->new vertex map.
  std::vector<int> garbage_collection();
  /// Frees faces, edges and adjacency (e.g. before writing a big mesh out); topology is stale
  /// until update_topology().
  void release_topology();

  // --- counts and geometry ------------------------------------------------------------------
  std::size_t n_vertices() const { return points_.size(); }
  std::size_t n_cells() const { return cells_.size() - n_deleted_cells_; }
  std::size_t n_cells_storage() const { return cells_.size(); }
  std::size_t n_faces() const { need_topology(); return faces_.size(); }
  std::size_t n_edges() const { need_topology(); return edges_.size(); }

  const Point& point(VertexHandle _vh) const { return points_[_vh.idx()]; }
  void set_point(VertexHandle _vh, const Point& _p) { points_[_vh.idx()] = _p; }
  const std::vector<Point>& points() const { return points_; }
  std::vector<Point>& points() { return points_; }
  std::array<Point, 8> cell_points(CellHandle _ch) const {
    std::array<Point, 8> p;
    for (int i = 0; i < 8; ++i) p[i] = points_[cells_[_ch.idx()][i].idx()];
    return p;
  }
  /// The mean of the cell's eight nodes.
  Point cell_centroid(CellHandle _ch) const {
    Point g = Point::Zero();
    for (VertexHandle v : cells_[_ch.idx()]) g += points_[v.idx()] / 8.0;
    return g;
  }

  // --- ranges -------------------------------------------------------------------------------
  auto vertices() const { return EntityRange<VertexHandle, NoSkip>(int(points_.size()), NoSkip{}); }
  auto cells() const { return EntityRange<CellHandle, SkipDeleted>(int(cells_.size()), SkipDeleted{&cell_deleted_}); }
  auto faces() const { need_topology(); return EntityRange<FaceHandle, NoSkip>(int(faces_.size()), NoSkip{}); }
  auto edges() const { need_topology(); return EntityRange<EdgeHandle, NoSkip>(int(edges_.size()), NoSkip{}); }
  const std::vector<FaceHandle>& boundary_faces() const { need_topology(); return boundary_faces_; }

  // --- circulators --------------------------------------------------------------------------
  const CellVertices& cell_vertices(CellHandle _ch) const { return cells_[_ch.idx()]; }
  const std::array<FaceHandle, 6>& cell_faces(CellHandle _ch) const { need_topology(); return cell_faces_[_ch.idx()]; }
  /// The 12 edges of a cell in hex_edges() order (looked up, not stored: 48 bytes per hex saved).
  std::array<EdgeHandle, 12> cell_edges(CellHandle _ch) const {
    need_topology();
    std::array<EdgeHandle, 12> r;
    for (int l = 0; l < 12; ++l) r[l] = find_edge(cells_[_ch.idx()][hex_edges()[l][0]], cells_[_ch.idx()][hex_edges()[l][1]]);
    return r;
  }
  /// Face nodes, oriented outward from face_cells(f)[0] (so outward from the mesh on the boundary).
  const FaceVertices& face_vertices(FaceHandle _fh) const { need_topology(); return faces_[_fh.idx()]; }
  /// The one or two cells of a face; [1] is invalid on the boundary.
  const std::array<CellHandle, 2>& face_cells(FaceHandle _fh) const { need_topology(); return face_cells_[_fh.idx()]; }
  const std::array<VertexHandle, 2>& edge_vertices(EdgeHandle _eh) const { need_topology(); return edges_[_eh.idx()]; }
  VertexHandle edge_other(EdgeHandle _eh, VertexHandle _vh) const {
    const auto& e = edge_vertices(_eh);
    return e[0] == _vh ? e[1] : e[0];
  }
  HandleSpan<CellHandle> vertex_cells(VertexHandle _vh) const { need_topology(); return span(vc_off_, vc_, _vh.idx()); }
  HandleSpan<EdgeHandle> vertex_edges(VertexHandle _vh) const { need_topology(); return span(ve_off_, ve_, _vh.idx()); }
  HandleSpan<FaceHandle> edge_faces(EdgeHandle _eh) const { need_topology(); return span(ef_off_, ef_, _eh.idx()); }
  /// The other cell across a face, or invalid.
  CellHandle face_other_cell(FaceHandle _fh, CellHandle _ch) const {
    const auto& c = face_cells(_fh);
    return c[0] == _ch ? c[1] : c[0];
  }
  /// The edge joining two vertices, or invalid.
  EdgeHandle find_edge(VertexHandle _a, VertexHandle _b) const {
    for (EdgeHandle e : vertex_edges(_a)) if (edge_other(e, _a) == _b) return e;
    return EdgeHandle();
  }
  /// Local index (0..7) of a vertex in a cell, or -1.
  int local_index(CellHandle _ch, VertexHandle _vh) const {
    for (int i = 0; i < 8; ++i) if (cells_[_ch.idx()][i] == _vh) return i;
    return -1;
  }

  // --- boundary -----------------------------------------------------------------------------
  bool is_boundary(FaceHandle _fh) const { need_topology(); return !face_cells_[_fh.idx()][1].is_valid(); }
  bool is_boundary(EdgeHandle _eh) const { need_topology(); return edge_boundary_[_eh.idx()] != 0; }
  bool is_boundary(VertexHandle _vh) const { need_topology(); return vertex_boundary_[_vh.idx()] != 0; }
  bool is_boundary(CellHandle _ch) const {
    for (FaceHandle f : cell_faces(_ch)) if (is_boundary(f)) return true;
    return false;
  }

  // --- properties ---------------------------------------------------------------------------
  template <class T> VertexPropertyT<T> add_vertex_property(const std::string& _n, const T& _d = T()) {
    return VertexPropertyT<T>(vprops_.add<T>(_n, _d, points_.size()));
  }
  template <class T> CellPropertyT<T> add_cell_property(const std::string& _n, const T& _d = T()) {
    return CellPropertyT<T>(cprops_.add<T>(_n, _d, cells_.size()));
  }
  template <class T> FacePropertyT<T> add_face_property(const std::string& _n, const T& _d = T()) {
    return FacePropertyT<T>(fprops_.add<T>(_n, _d, faces_.size()));
  }
  template <class T> EdgePropertyT<T> add_edge_property(const std::string& _n, const T& _d = T()) {
    return EdgePropertyT<T>(eprops_.add<T>(_n, _d, edges_.size()));
  }
  template <class T> VertexPropertyT<T> find_vertex_property(const std::string& _n) const { return VertexPropertyT<T>(vprops_.find<T>(_n)); }
  template <class T> CellPropertyT<T> find_cell_property(const std::string& _n) const { return CellPropertyT<T>(cprops_.find<T>(_n)); }
  template <class T> FacePropertyT<T> find_face_property(const std::string& _n) const { return FacePropertyT<T>(fprops_.find<T>(_n)); }
  template <class T> EdgePropertyT<T> find_edge_property(const std::string& _n) const { return EdgePropertyT<T>(eprops_.find<T>(_n)); }

  template <class T, class Tag> void remove_property(PropertyHandleT<T, Tag> _ph) { container<Tag>().remove(_ph.idx()); }
  template <class T, class Tag> std::vector<T>& property(PropertyHandleT<T, Tag> _ph) { return container<Tag>().template data<T>(_ph.idx()); }
  template <class T, class Tag> const std::vector<T>& property(PropertyHandleT<T, Tag> _ph) const { return container<Tag>().template data<T>(_ph.idx()); }
  template <class T, class Tag> T& property(PropertyHandleT<T, Tag> _ph, HandleT<Tag> _h) { return property(_ph)[_h.idx()]; }
  template <class T, class Tag> const T& property(PropertyHandleT<T, Tag> _ph, HandleT<Tag> _h) const { return property(_ph)[_h.idx()]; }

  /// Gives a cell (vertex) the property values of another, e.g. a new hex those of its neighbour.
  void copy_properties(CellHandle _from, CellHandle _to) { cprops_.copy(_from.idx(), _to.idx()); }
  void copy_properties(VertexHandle _from, VertexHandle _to) { vprops_.copy(_from.idx(), _to.idx()); }
  const PropertyContainer& vertex_properties() const { return vprops_; }
  const PropertyContainer& cell_properties() const { return cprops_; }

private:
  struct NoSkip { bool operator()(int) const { return false; } };
  struct SkipDeleted {
    const std::vector<unsigned char>* d;
    bool operator()(int _i) const { return (*d)[_i] != 0; }
  };
  template <class H>
  static HandleSpan<H> span(const std::vector<int>& _off, const std::vector<H>& _v, int _i) {
    return HandleSpan<H>(_v.data() + _off[_i], _v.data() + _off[_i + 1]);
  }
  void need_topology() const {
    assert(topology_valid_ && "HexMeshT: call update_topology() / garbage_collection() after changing cells");
  }
  template <class Tag> PropertyContainer& container() { return const_cast<PropertyContainer&>(std::as_const(*this).template container<Tag>()); }
  template <class Tag> const PropertyContainer& container() const {
    if constexpr (std::is_same_v<Tag, VertexTag>) return vprops_;
    else if constexpr (std::is_same_v<Tag, CellTag>) return cprops_;
    else if constexpr (std::is_same_v<Tag, FaceTag>) return fprops_;
    else return eprops_;
  }

  std::vector<Point> points_;
  std::vector<CellVertices> cells_;
  std::vector<unsigned char> cell_deleted_;
  std::size_t n_deleted_cells_ = 0;
  bool topology_valid_ = false;

  std::vector<FaceVertices> faces_;
  std::vector<std::array<CellHandle, 2>> face_cells_;
  std::vector<std::array<FaceHandle, 6>> cell_faces_;
  std::vector<std::array<VertexHandle, 2>> edges_;
  std::vector<int> vc_off_, ve_off_, ef_off_;
  std::vector<CellHandle> vc_;
  std::vector<EdgeHandle> ve_;
  std::vector<FaceHandle> ef_;
  std::vector<FaceHandle> boundary_faces_;
  std::vector<unsigned char> edge_boundary_, vertex_boundary_;

  PropertyContainer vprops_, cprops_, fprops_, eprops_;
};

using HexMesh = HexMeshT<>;

} // namespace hexcut

#include <hexcut/Core/HexMeshT_impl.hh>
