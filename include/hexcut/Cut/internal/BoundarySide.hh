#pragma once
/// \file BoundarySide.hh
/// Whether a point of the input's boundary is removed by the tool: the one answer that the
/// NAGES (where an intersection line separates kept from removed boundary) and the cut surface
/// (which boundary faces become new boundary) both ask, so the two cannot disagree.
///
/// Boundary strictly outside the tool is kept and boundary inside it is removed, except where
/// the boundary lies *on* the tool: a boundary face whose nodes and centre are all within the
/// band (CutOptions::delete_depth, the depth at which classification deletes a node) of the
/// tool. There the material just beneath the face decides: inside the tool (a tool face
/// coplanar with the top of the mesh, its solid below) the face is removed; outside (the tool's
/// solid beyond the boundary, as on a face that an earlier cut matched to this tool, chord by
/// chord) it stays. A face that the tool crosses, however shallowly, has a part farther off
/// than the band, so it is not on the tool and its points' own side decides.
#include <hexcut/Cut/internal/BoundaryModel.hh>
#include <vector>

namespace hexcut {

template <class Mesh, class Kernel>
class BoundarySideT {
public:
  /// `_band`: the on-the-tool band, absolute (in the frame's units).
  BoundarySideT(const Mesh& _m, const BoundaryModelT<Mesh>& _bm, const Kernel& _tk, double _band)
      : m_(_m), bm_(_bm), tk_(_tk), band_(_band), on_tol_(1e-6 * _bm.h), on_(_bm.bfaces.size(), -1) {}

  /// Boundary face `_bi` (an index into the boundary model's faces) lies on the tool.
  bool face_on_tool(std::size_t _bi) const {
    if (on_[_bi] < 0) {
      const auto& fv = m_.face_vertices(bm_.bfaces[_bi]);
      Vec3 g = Vec3::Zero();
      bool on = true;
      for (VertexHandle v : fv) {
        g += 0.25 * m_.point(v);
        on = on && tk_.within(m_.point(v), band_);
      }
      on_[_bi] = on && tk_.within(g, band_);
    }
    return on_[_bi] > 0;
  }
  /// The boundary point `_y` of face `_bi` is removed by the tool. A point on the tool to
  /// round-off is decided by the material beneath it too, whatever its face.
  bool removed(const Vec3& _y, std::size_t _bi) const {
    if (face_on_tool(_bi) || tk_.within(_y, on_tol_)) return beneath_inside(_y, _bi);
    return tk_.side(_y) < 0;
  }

private:
  /// The material beneath `_y`: twice the band inside the mesh, and a thousandth of h towards
  /// the face's centre, so that a point on the face's edge does not probe along the plane of
  /// the next face (where a coplanar tool face would leave the answer on the surface). The
  /// shift is a tenth of the step at which NAGES probes either side of a line, so it never
  /// carries a probe across one.
  bool beneath_inside(const Vec3& _y, std::size_t _bi) const {
    const auto& fv = m_.face_vertices(bm_.bfaces[_bi]);
    Vec3 g = Vec3::Zero();
    for (VertexHandle v : fv) g += 0.25 * m_.point(v);
    const double d = (g - _y).norm(), shift = 1e-3 * bm_.h;
    const Vec3 y = d > shift ? Vec3(_y + (shift / d) * (g - _y)) : _y;
    return tk_.side(y - 2.0 * band_ * bm_.normal[_bi]) < 0;
  }

  const Mesh& m_;
  const BoundaryModelT<Mesh>& bm_;
  const Kernel& tk_;
  double band_, on_tol_;
  mutable std::vector<signed char> on_;  ///< per boundary face: -1 not yet known, 0 off, 1 on
};

}  // namespace hexcut
