/// \file CutTraits.h
/// \brief Concept (documentation only, never compiled): the policy bundle of a cut.
///
/// \concept CutTraits
/// One type that names the five policies; a user derives from a model and overrides one member:
/// \code
///   struct MyCut : hexcut::DefaultCutTraits { using Weights = hexcut::FixedWeightsT<5, 2>; };
///   struct NoCgal : hexcut::CutTraitsBase { template <class T> using Kernel = hexcut::EigenKernelT<T>; };
///   struct Cubes : hexcut::DefaultCutTraits { using Quality = hexcut::ConditionNumber; };
/// \endcode
/// Models: hexcut::DefaultCutTraits (CGAL kernel), hexcut::EigenCutTraits (no CGAL). Checked,
/// member by member against the concepts below, by hexcut::check_cut_traits where
/// hexcut::HexCutterT is instantiated: a bad bundle fails with one message naming what is missing.
namespace hexcut {
class CutTraits {
public:
  /// A Weights model (docs/Concepts/Weights.h).
  using Weights = unspecified;
  /// An IntersectionKernel model over the tool type (docs/Concepts/IntersectionKernel.h).
  template <class Tool> using Kernel = unspecified;
  /// A PathFinder model for weights W (docs/Concepts/PathFinder.h): a template of the weights,
  /// so overriding Weights alone re-weights it.
  template <class W> using PathFinder = unspecified;
  /// A FaceMatcher model for weights W (docs/Concepts/FaceMatcher.h).
  template <class W> using FaceMatcher = unspecified;
  /// A QualityMetric model (docs/Concepts/QualityMetric.h).
  using Quality = unspecified;
};
}  // namespace hexcut
