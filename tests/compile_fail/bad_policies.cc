// Compile-fail checks of the policy concepts (ctest hexcut_compile_fail_*): each variant breaks
// one policy of an otherwise good traits bundle, and the build must stop with the one
// static_assert that names the missing member (tests/CMakeLists.txt matches the message).
// Without a HEXCUT_BAD_* macro the file compiles: the good bundle is a model of CutTraits.
#include <hexcut/Kernel/Eigen/EigenCutTraits.hh>

namespace {

struct GoodTraits : hexcut::EigenCutTraits {};

#if defined(HEXCUT_BAD_QUALITY)
// A metric that forgot its acceptable threshold.
struct NoAcceptable {
  static constexpr bool higher_is_better = true;
  static constexpr double best() { return 1.0; }
  static constexpr bool is_degenerate(double) { return false; }
  template <class P> static double evaluate(const P& _p) { return hexcut::ScaledJacobian::evaluate(_p); }
  template <class P> static void corner_values(const P& _p, std::array<double, 9>& _o) { hexcut::ScaledJacobian::corner_values(_p, _o); }
};
struct Traits : GoodTraits { using Quality = NoAcceptable; };
#elif defined(HEXCUT_BAD_KERNEL)
// A kernel without closest_on_patch (a wrapper that hides it).
template <class Tool>
struct NoPatchKernel {
  using Closest = typename hexcut::EigenKernelT<Tool>::Closest;
  explicit NoPatchKernel(const Tool&) {}
  hexcut::Vec3 bbox_min() const; hexcut::Vec3 bbox_max() const;
  bool inside(const hexcut::Vec3&) const; int side(const hexcut::Vec3&) const; bool within(const hexcut::Vec3&, double) const;
  bool do_intersect_segment(const hexcut::Vec3&, const hexcut::Vec3&) const;
  bool do_intersect_box(const hexcut::Vec3&, const hexcut::Vec3&) const;
  std::vector<int> segment_hits(const hexcut::Vec3&, const hexcut::Vec3&) const;
  std::vector<int> triangle_intersection(const hexcut::Vec3&, const hexcut::Vec3&, const hexcut::Vec3&, std::size_t* = nullptr) const;
  Closest closest(const hexcut::Vec3&) const; Closest closest(const hexcut::Vec3&, const Closest&) const;
  void set_patches(const std::vector<int>&, int);
};
struct Traits : GoodTraits { template <class T> using Kernel = NoPatchKernel<T>; };
#elif defined(HEXCUT_BAD_WEIGHTS)
struct LambdaOnly { static constexpr double lambda() { return 3.0; } };
struct Traits : GoodTraits { using Weights = LambdaOnly; };
#elif defined(HEXCUT_BAD_PATHFINDER)
// A finder whose find() is not const.
template <class W>
struct MutableFinder {
  explicit MutableFinder(const W&) {}
  std::vector<int> find(const hexcut::PathGraph&, const hexcut::PathRequest&) { return {}; }
};
struct Traits : GoodTraits { template <class W> using PathFinder = MutableFinder<W>; };
#else
using Traits = GoodTraits;
#endif

}  // namespace

int main() {
  hexcut::HexCutterT<hexcut::HexMesh, Traits> cutter;
  return int(cutter.report().n_hex_in);
}
