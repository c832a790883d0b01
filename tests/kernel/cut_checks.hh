#pragma once
/// \file cut_checks.hh
/// What the kernel tests of whole cuts share: tool transforms and an independent verdict on a
/// cut mesh (the evaluator's checks, recomputed without the report).
#include <hexcut/hexcut.hh>

#include "../tool_fixtures.hh"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace hexcut_test {
using namespace hexcut;

inline Soup transformed(Soup _s, const Eigen::Matrix3d& _R, const Vec3& _t) {
  for (auto& p : _s.v) p = _R * p + _t;
  return _s;
}
inline Soup joined(Soup _a, const Soup& _b) {
  const int n = int(_a.v.size());
  _a.v.insert(_a.v.end(), _b.v.begin(), _b.v.end());
  for (auto f : _b.f) _a.f.push_back({f[0] + n, f[1] + n, f[2] + n});
  return _a;
}
inline Eigen::Matrix3d rot_z(double _deg) {
  return Eigen::AngleAxisd(_deg * M_PI / 180.0, Vec3::UnitZ()).toRotationMatrix();
}

/// A count of one stage in the report (0 when the stage or the count is not there).
inline std::size_t stage_count(const CutReport& _r, const std::string& _stage, const std::string& _key) {
  for (const auto& st : _r.stages)
    if (st.name == _stage)
      for (const auto& [k, x] : st.counts)
        if (k == _key) return std::size_t(x);
  return 0;
}

/// The evaluator's verdict, recomputed independently of the report: no hex with scaled
/// Jacobian <= 0, none with its centroid in the tool, a closed manifold boundary.
struct Verdict {
  std::size_t inverted = 0, inside = 0, open_edges = 0;
  double min_sj = 1;
};
inline Verdict judge(const HexMesh& _m, const ToolMesh& _tool) {
  CgalKernel tk(_tool);
  Verdict v;
  for (CellHandle c : _m.cells()) {
    auto p = _m.cell_points(c);
    double q = ScaledJacobian::evaluate(p);
    v.min_sj = std::min(v.min_sj, q > 1e29 ? -1.0 : q);
    v.inverted += !(q > 0) || q > 1e29;
    Vec3 g = Vec3::Zero();
    for (auto& x : p) g += x / 8.0;
    v.inside += tk.inside(g);
  }
  for (EdgeHandle e : _m.edges()) {
    if (!_m.is_boundary(e)) continue;
    int nb = 0;
    for (FaceHandle f : _m.edge_faces(e)) nb += _m.is_boundary(f);
    v.open_edges += nb != 2;
  }
  return v;
}


/// The largest distance from the sample points to the mesh's boundary edges: how far a curve
/// the cut should have matched lies from the mesh edges that carry it.
inline double off_boundary_edges(const HexMesh& _m, const std::vector<Vec3>& _samples) {
  std::vector<std::pair<Vec3, Vec3>> segs;
  for (EdgeHandle e : _m.edges())
    if (_m.is_boundary(e)) segs.emplace_back(_m.point(_m.edge_vertices(e)[0]), _m.point(_m.edge_vertices(e)[1]));
  double worst = 0;
  for (const Vec3& p : _samples) {
    double d = 1e300;
    for (const auto& [s0, s1] : segs) {
      const Vec3 ab = s1 - s0;
      const double t = std::clamp((p - s0).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      d = std::min(d, (p - (s0 + t * ab)).norm());
    }
    worst = std::max(worst, d);
  }
  return worst;
}

}  // namespace hexcut_test
