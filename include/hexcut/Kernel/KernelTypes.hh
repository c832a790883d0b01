#pragma once
/// \file KernelTypes.hh
/// What every intersection kernel answers with (the IntersectionKernel concept,
/// docs/Concepts/IntersectionKernel.h), and the rules of its answers that do not depend on how
/// the geometry is computed: how the hits of a segment are ordered and merged, and how
/// triangle hits become segments. Both kernels (CgalKernelT, EigenKernelT) use these, so the
/// two cannot drift apart where the concept fixes the answer. No CGAL here.
#include <hexcut/Core/Types.hh>
#include <algorithm>
#include <utility>
#include <vector>

namespace hexcut {

struct KernelClosest {
  Vec3 point;     ///< closest point on the surface
  int face;       ///< its face (-1 if there is none: empty patch)
  double sq_dist; ///< squared distance to the query
};
struct KernelSegmentHit {
  double t;    ///< parameter on the segment, a + t (b - a), in [0, 1]
  Vec3 point;
  int face;    ///< the smallest face index among those meeting at this point
};
struct KernelTriangleHit {
  Vec3 a, b;  ///< the intersection segment
  int face;   ///< the tool face
};

namespace detail {
/// Sorts the raw hits of a segment of length `_len` by t (then face) and merges the copies a
/// shared edge or vertex produces (one per incident face): hits within `_tol` in both place and
/// arc length are one, keeping the smallest face.
inline std::vector<KernelSegmentHit> sorted_merged_hits(std::vector<KernelSegmentHit> _hits, double _len, double _tol) {
  std::sort(_hits.begin(), _hits.end(), [](const KernelSegmentHit& _x, const KernelSegmentHit& _y) {
    return _x.t != _y.t ? _x.t < _y.t : _x.face < _y.face;
  });
  std::vector<KernelSegmentHit> out;
  for (const auto& h : _hits) {
    if (!out.empty() && (h.t - out.back().t) * _len <= _tol && (h.point - out.back().point).norm() <= _tol) {
      out.back().face = std::min(out.back().face, h.face);
      continue;
    }
    out.push_back(h);
  }
  return out;
}
/// The segments of some triangle hits, in order.
inline std::vector<std::pair<Vec3, Vec3>> hit_segments(const std::vector<KernelTriangleHit>& _hits) {
  std::vector<std::pair<Vec3, Vec3>> out;
  out.reserve(_hits.size());
  for (const auto& h : _hits) out.emplace_back(h.a, h.b);
  return out;
}
}  // namespace detail

}  // namespace hexcut
