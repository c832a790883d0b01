#pragma once
/// \file PolicyChecks.hh
/// Detection traits for the policy concepts (docs/Concepts/*.h) and one check per concept,
/// run where HexCutterT is instantiated: a policy that lacks a member fails to compile with one
/// static_assert naming that member, instead of pages of template errors from deep inside a
/// stage. The checks test what the core calls, with the argument types it passes.
#include <hexcut/Core/HexMeshT.hh>
#include <hexcut/Cut/internal/CutSurface.hh>
#include <hexcut/Cut/internal/Matching.hh>
#include <hexcut/Cut/internal/Nages.hh>
#include <hexcut/Path/PathGraph.hh>
#include <hexcut/Tool/ToolMesh.hh>
#include <array>
#include <functional>
#include <type_traits>
#include <utility>
#include <vector>

namespace hexcut {
namespace concepts {

template <class...>
using void_t = void;

// ---- Weights ----
template <class W, class = void> struct has_lambda : std::false_type {};
template <class W> struct has_lambda<W, void_t<decltype(double(std::declval<const W&>().lambda()))>> : std::true_type {};
template <class W, class = void> struct has_a : std::false_type {};
template <class W> struct has_a<W, void_t<decltype(double(std::declval<const W&>().a()))>> : std::true_type {};

// ---- QualityMetric ----
using HexPoints = std::array<Vec3, 8>;
template <class Q, class = void> struct has_evaluate : std::false_type {};
template <class Q> struct has_evaluate<Q, void_t<decltype(double(Q::evaluate(std::declval<const HexPoints&>())))>> : std::true_type {};
template <class Q, class = void> struct has_corner_values : std::false_type {};
template <class Q>
struct has_corner_values<Q, void_t<decltype(Q::corner_values(std::declval<const HexPoints&>(), std::declval<std::array<double, 9>&>()))>>
    : std::true_type {};
template <class Q, class = void> struct has_higher_is_better : std::false_type {};
template <class Q> struct has_higher_is_better<Q, void_t<std::enable_if_t<(Q::higher_is_better || true)>>> : std::true_type {};
template <class Q, class = void> struct has_best : std::false_type {};
template <class Q> struct has_best<Q, void_t<decltype(double(Q::best()))>> : std::true_type {};
template <class Q, class = void> struct has_acceptable : std::false_type {};
template <class Q> struct has_acceptable<Q, void_t<decltype(double(Q::acceptable()))>> : std::true_type {};
template <class Q, class = void> struct has_is_degenerate : std::false_type {};
template <class Q> struct has_is_degenerate<Q, void_t<decltype(bool(Q::is_degenerate(0.0)))>> : std::true_type {};

// ---- IntersectionKernel ----
template <class K, class = void> struct has_closest_type : std::false_type {};
template <class K>
struct has_closest_type<K, void_t<decltype(std::declval<typename K::Closest&>().point), decltype(std::declval<typename K::Closest&>().face),
                                  decltype(std::declval<typename K::Closest&>().sq_dist)>> : std::true_type {};
#define HEXCUT_KERNEL_DETECT(NAME, EXPR)                                     \
  template <class K, class = void> struct NAME : std::false_type {};         \
  template <class K> struct NAME<K, void_t<decltype(EXPR)>> : std::true_type {};
HEXCUT_KERNEL_DETECT(kernel_from_tool, K(std::declval<const ToolMesh&>()))
HEXCUT_KERNEL_DETECT(has_inside, bool(std::declval<const K&>().inside(std::declval<const Vec3&>())))
HEXCUT_KERNEL_DETECT(has_side, int(std::declval<const K&>().side(std::declval<const Vec3&>())))
HEXCUT_KERNEL_DETECT(has_within, bool(std::declval<const K&>().within(std::declval<const Vec3&>(), 1.0)))
HEXCUT_KERNEL_DETECT(has_do_intersect_segment,
                     bool(std::declval<const K&>().do_intersect_segment(std::declval<const Vec3&>(), std::declval<const Vec3&>())))
HEXCUT_KERNEL_DETECT(has_do_intersect_box,
                     bool(std::declval<const K&>().do_intersect_box(std::declval<const Vec3&>(), std::declval<const Vec3&>())))
HEXCUT_KERNEL_DETECT(has_segment_hits,
                     std::declval<const K&>().segment_hits(std::declval<const Vec3&>(), std::declval<const Vec3&>()).size())
HEXCUT_KERNEL_DETECT(has_triangle_intersection,
                     std::declval<const K&>().triangle_intersection(std::declval<const Vec3&>(), std::declval<const Vec3&>(),
                                                                    std::declval<const Vec3&>(), (std::size_t*)nullptr).size())
HEXCUT_KERNEL_DETECT(has_closest, std::declval<const K&>().closest(std::declval<const Vec3&>()).sq_dist)
HEXCUT_KERNEL_DETECT(has_closest_hinted,
                     std::declval<const K&>().closest(std::declval<const Vec3&>(), std::declval<const typename K::Closest&>()).sq_dist)
HEXCUT_KERNEL_DETECT(has_closest_on_patch, std::declval<const K&>().closest_on_patch(std::declval<const Vec3&>(), 0).sq_dist)
HEXCUT_KERNEL_DETECT(has_closest_on_patch_hinted,
                     std::declval<const K&>().closest_on_patch(std::declval<const Vec3&>(), 0, std::declval<const typename K::Closest&>()).sq_dist)
HEXCUT_KERNEL_DETECT(has_set_patches, std::declval<K&>().set_patches(std::declval<const std::vector<int>&>(), 0))
HEXCUT_KERNEL_DETECT(has_bbox, (Vec3(std::declval<const K&>().bbox_min()), Vec3(std::declval<const K&>().bbox_max())))
#undef HEXCUT_KERNEL_DETECT

// ---- PathFinder, FaceMatcher ----
template <class P, class W, class = void> struct path_finder_from_weights : std::false_type {};
template <class P, class W> struct path_finder_from_weights<P, W, void_t<decltype(P(std::declval<const W&>()))>> : std::true_type {};
template <class P, class = void> struct has_find : std::false_type {};
template <class P>
struct has_find<P, void_t<decltype(std::vector<int>(std::declval<const P&>().find(std::declval<const PathGraph&>(),
                                                                                     std::declval<const PathRequest&>())))>>
    : std::true_type {};
template <class F, class K, class = void> struct has_match : std::false_type {};
template <class F, class K>
struct has_match<F, K, void_t<decltype(std::declval<F&>().match(std::declval<HexMesh&>(), std::declval<const CutSurface&>(),
                                                                 std::declval<const Nages&>(), std::declval<const K&>(),
                                                                 std::declval<const std::vector<int>&>(), std::function<Vec3(int)>(),
                                                                 1.0, std::declval<MatchState&>()))>> : std::true_type {};

// ---- CutTraits ----
template <class T, class = void> struct has_weights_type : std::false_type {};
template <class T> struct has_weights_type<T, void_t<typename T::Weights>> : std::true_type {};
template <class T, class = void> struct has_quality_type : std::false_type {};
template <class T> struct has_quality_type<T, void_t<typename T::Quality>> : std::true_type {};
template <class T, class = void> struct has_kernel_template : std::false_type {};
template <class T> struct has_kernel_template<T, void_t<typename T::template Kernel<ToolMesh>>> : std::true_type {};
template <class T, class W, class = void> struct has_path_finder_template : std::false_type {};
template <class T, class W> struct has_path_finder_template<T, W, void_t<typename T::template PathFinder<W>>> : std::true_type {};
template <class T, class W, class = void> struct has_face_matcher_template : std::false_type {};
template <class T, class W> struct has_face_matcher_template<T, W, void_t<typename T::template FaceMatcher<W>>> : std::true_type {};

}  // namespace concepts

/// The Weights concept (docs/Concepts/Weights.h).
template <class W>
constexpr bool check_weights() {
  static_assert(concepts::has_lambda<W>::value, "Weights: needs `double lambda() const` (the A* weight of |N Np|), see docs/Concepts/Weights.h");
  static_assert(concepts::has_a<W>::value, "Weights: needs `double a() const` (the base of a^(-dis) in face matching), see docs/Concepts/Weights.h");
  static_assert(std::is_default_constructible_v<W> && std::is_copy_constructible_v<W>, "Weights: must be default- and copy-constructible");
  return true;
}

/// The QualityMetric concept (docs/Concepts/QualityMetric.h).
template <class Q>
constexpr bool check_quality_metric() {
  static_assert(concepts::has_evaluate<Q>::value, "QualityMetric: needs `static double evaluate(const Points&)` (one hex, 8 points in VTK order), see docs/Concepts/QualityMetric.h");
  static_assert(concepts::has_corner_values<Q>::value, "QualityMetric: needs `static void corner_values(const Points&, std::array<double, 9>&)` (8 corners and the centre), see docs/Concepts/QualityMetric.h");
  static_assert(concepts::has_higher_is_better<Q>::value, "QualityMetric: needs `static constexpr bool higher_is_better`, see docs/Concepts/QualityMetric.h");
  static_assert(concepts::has_best<Q>::value, "QualityMetric: needs `static constexpr double best()` (the value of a perfect hex), see docs/Concepts/QualityMetric.h");
  static_assert(concepts::has_acceptable<Q>::value, "QualityMetric: needs `static constexpr double acceptable()` (the threshold below which a hex is poor), see docs/Concepts/QualityMetric.h");
  static_assert(concepts::has_is_degenerate<Q>::value, "QualityMetric: needs `static bool is_degenerate(double)` (a value meaning the hex is unusable), see docs/Concepts/QualityMetric.h");
  return true;
}

/// The IntersectionKernel concept (docs/Concepts/IntersectionKernel.h).
template <class K>
constexpr bool check_intersection_kernel() {
  using namespace concepts;
  static_assert(kernel_from_tool<K>::value, "IntersectionKernel: needs a constructor from `const ToolMesh&`, see docs/Concepts/IntersectionKernel.h");
  static_assert(has_closest_type<K>::value, "IntersectionKernel: needs `struct Closest { Vec3 point; int face; double sq_dist; }`, see docs/Concepts/IntersectionKernel.h");
  if constexpr (has_closest_type<K>::value) {
    static_assert(has_inside<K>::value, "IntersectionKernel: needs `bool inside(const Vec3&) const`, see docs/Concepts/IntersectionKernel.h");
    static_assert(has_side<K>::value, "IntersectionKernel: needs `int side(const Vec3&) const`, see docs/Concepts/IntersectionKernel.h");
    static_assert(has_within<K>::value, "IntersectionKernel: needs `bool within(const Vec3&, double) const`, see docs/Concepts/IntersectionKernel.h");
    static_assert(has_do_intersect_segment<K>::value, "IntersectionKernel: needs `bool do_intersect_segment(const Vec3&, const Vec3&) const`, see docs/Concepts/IntersectionKernel.h");
    static_assert(has_do_intersect_box<K>::value, "IntersectionKernel: needs `bool do_intersect_box(const Vec3&, const Vec3&) const`, see docs/Concepts/IntersectionKernel.h");
    static_assert(has_segment_hits<K>::value, "IntersectionKernel: needs `segment_hits(const Vec3&, const Vec3&) const` (hits with t, point, face), see docs/Concepts/IntersectionKernel.h");
    static_assert(has_triangle_intersection<K>::value, "IntersectionKernel: needs `triangle_intersection(a, b, c, std::size_t* n_coplanar) const`, see docs/Concepts/IntersectionKernel.h");
    static_assert(has_closest<K>::value, "IntersectionKernel: needs `Closest closest(const Vec3&) const`, see docs/Concepts/IntersectionKernel.h");
    if constexpr (has_closest<K>::value)
      static_assert(has_closest_hinted<K>::value, "IntersectionKernel: needs `Closest closest(const Vec3&, const Closest& hint) const`, see docs/Concepts/IntersectionKernel.h");
    static_assert(has_closest_on_patch<K>::value, "IntersectionKernel: needs `Closest closest_on_patch(const Vec3&, int) const`, see docs/Concepts/IntersectionKernel.h");
    if constexpr (has_closest_on_patch<K>::value)
      static_assert(has_closest_on_patch_hinted<K>::value, "IntersectionKernel: needs `Closest closest_on_patch(const Vec3&, int, const Closest& hint) const`, see docs/Concepts/IntersectionKernel.h");
    static_assert(has_set_patches<K>::value, "IntersectionKernel: needs `void set_patches(const std::vector<int>&, int)`, see docs/Concepts/IntersectionKernel.h");
    static_assert(has_bbox<K>::value, "IntersectionKernel: needs `bbox_min()` and `bbox_max()` returning Vec3, see docs/Concepts/IntersectionKernel.h");
  }
  return true;
}

/// The PathFinder concept (docs/Concepts/PathFinder.h), for weights W.
template <class P, class W>
constexpr bool check_path_finder() {
  static_assert(concepts::path_finder_from_weights<P, W>::value, "PathFinder: needs a constructor from `const Weights&`, see docs/Concepts/PathFinder.h");
  static_assert(concepts::has_find<P>::value, "PathFinder: needs `std::vector<int> find(const PathGraph&, const PathRequest&) const`, see docs/Concepts/PathFinder.h");
  return true;
}

/// The FaceMatcher concept (docs/Concepts/FaceMatcher.h), for weights W and kernel K.
template <class F, class W, class K>
constexpr bool check_face_matcher() {
  static_assert(std::is_constructible_v<F, const W&>, "FaceMatcher: needs a constructor from `const Weights&`, see docs/Concepts/FaceMatcher.h");
  static_assert(concepts::has_match<F, K>::value, "FaceMatcher: needs `void match(Mesh&, const CutSurface&, const Nages&, const Kernel&, const std::vector<int>& face_patch, FaceNormal, double h, MatchState&)`, see docs/Concepts/FaceMatcher.h");
  return true;
}

/// The CutTraits concept (docs/Concepts/CutTraits.h): the five members, each checked against
/// its own concept. One failing member gives one message (the later checks are skipped).
template <class T>
constexpr bool check_cut_traits() {
  using namespace concepts;
  static_assert(has_weights_type<T>::value, "CutTraits: needs `using Weights = ...` (a Weights model), see docs/Concepts/CutTraits.h");
  static_assert(has_quality_type<T>::value, "CutTraits: needs `using Quality = ...` (a QualityMetric model), see docs/Concepts/CutTraits.h");
  static_assert(has_kernel_template<T>::value, "CutTraits: needs `template <class Tool> using Kernel = ...` (an IntersectionKernel model), see docs/Concepts/CutTraits.h");
  if constexpr (has_weights_type<T>::value && has_quality_type<T>::value && has_kernel_template<T>::value) {
    using W = typename T::Weights;
    using K = typename T::template Kernel<ToolMesh>;
    static_assert(has_path_finder_template<T, W>::value, "CutTraits: needs `template <class W> using PathFinder = ...` (a PathFinder model), see docs/Concepts/CutTraits.h");
    static_assert(has_face_matcher_template<T, W>::value, "CutTraits: needs `template <class W> using FaceMatcher = ...` (a FaceMatcher model), see docs/Concepts/CutTraits.h");
    check_weights<W>();
    check_quality_metric<typename T::Quality>();
    check_intersection_kernel<K>();
    if constexpr (has_path_finder_template<T, W>::value) check_path_finder<typename T::template PathFinder<W>, W>();
    if constexpr (has_face_matcher_template<T, W>::value && has_closest_type<K>::value)
      check_face_matcher<typename T::template FaceMatcher<W>, W, K>();
  }
  return true;
}

}  // namespace hexcut
