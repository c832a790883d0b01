#pragma once
/// \file CutOptions.hh
/// The run-time knobs of a cut (HexCutterT::options()). Quality thresholds are scores of the
/// traits' metric (QualityMetric.hh); lengths are in units of h, the mean edge length of the
/// mesh boundary.
#include <hexcut/Cut/internal/CellDeletion.hh>
#include <hexcut/Cut/internal/EdgeMatching.hh>
#include <hexcut/Cut/internal/LocalRefinement.hh>
#include <hexcut/Cut/internal/Pillowing.hh>
#include <hexcut/Cut/internal/PointMatching.hh>
#include <hexcut/Cut/internal/Relaxation.hh>
#include <hexcut/Cut/internal/Smoothing.hh>
#include <functional>
#include <string>

namespace hexcut {

/// Run-time knobs of a cut.
struct CutOptions {
  double feature_angle_deg = 30.0;  ///< dihedral angle above which an edge is sharp (tool and mesh)
  /// A sharp tool chain continues along edges above this fraction of feature_angle_deg that
  /// carry on in its direction: an edge of the model near the threshold is tessellated a little
  /// above and below it, and must not break into creases that stop in a smooth patch.
  double feature_continue_ratio = 0.5;
  /// Intersection lines are closed loops; dangling ends nearer than this (x h) are numerical
  /// gaps and get joined (half a cell: the mesh cannot resolve a shorter piece anyway).
  double nages_gap_close = 0.5;
  /// NAGES points nearer than this (x h) are one point: a point is exact within 0.05 h, so two
  /// that near cannot be told apart, and matched apart they would squeeze a hex between them.
  double nages_point_merge = 0.05;
  /// Tool faces narrower than this (x h) are let go: merged into the neighbour they meet at
  /// their weakest crease (Tool/Defeature.hh), listed in the report (step "let_go") and said in
  /// a notice. Half a cell: a narrower face cannot have a row of quads of its own. 0: keep all.
  double min_feature = 0.5;
  /// Work bound of one cut: hex evaluations the smoothing and the relaxation may spend
  /// together, per node the smoothing may move (the changed region; at least 512 nodes
  /// counted; 0: no bound). The smoothing of a cut spends some hundreds to 3000 per node
  /// whether it succeeds or not; a cut that cannot reach a valid mesh would then spend minutes
  /// in the relaxation, and ends instead when the bound runs out, with exit 3 and the place of
  /// its worst hexes, in a time that follows the changed region, whatever the machine
  /// (evaluations, not seconds). The retry on a refined mesh has a bound of its own.
  double work_per_node = 6000;
  PillowMode pillow = PillowMode::Auto;
  /// Auto: no pillow layer when matching alone leaves every kept hex at the cut scoring at least
  /// this (and none inverted); the layer's own hexes would only lower the minimum there.
  double pillow_skip_min = 0.5;
  /// Pillow the hexes whose boundary quad has three nodes on one curve (CornerPillowing.hh).
  bool pillow_corners = true;
  int smoothing_rings = 4;          ///< nodes within this many edges of the cut may move
  double delete_depth = 0.05;       ///< a hex goes when a node is deeper than this (x h) in the tool
  /// ... unless its centre lies in a wall between two tool faces closer than this (x h): a wall
  /// 2 h thick always holds a full column of hexes, a thinner one at an angle may not (0: off).
  double thin_wall = 2.0;
  double active_distance = 2.5;     ///< input nodes farther than this (x h) from the tool keep their coordinates
  PointMatchOptions point_matching; ///< candidate window round a NAGES point (PointMatching.hh)
  EdgeMatchOptions edge_matching;   ///< path search window, re-matching rounds (EdgeMatching.hh)
  RefineOptions refinement;         ///< 3-refinement where the tool curves tightly (LocalRefinement.hh)
  /// Add the provenance arrays (hexcut_origin_cell, hexcut_changed, hexcut_sj per hex;
  /// hexcut_origin_node, hexcut_entity per node) and interpolate real point data at moved and
  /// new nodes (Provenance.hh). Off: point data is copied from the node a new one grew from.
  bool provenance = true;
  SmoothingOptions smoothing;
  RelaxOptions relax;               ///< the validity-first steps after smoothing (Relaxation.hh)
  /// What cut() does when no valid mesh was reached: throw InvalidCutError (the default, so no
  /// caller gets an invalid mesh unawares) or keep it, with report().valid false and the bad
  /// hexes in report().invalid_cells.
  bool throw_if_invalid = true;
  /// Check the tool (closed, manifold, outward, not self-intersecting) before cutting. A caller
  /// that checked it already (the command line, with the file name) may switch it off.
  bool check_tool = true;
  bool stop_after_nages = false;
  /// Called at the start of each stage (progress lines on the command line).
  std::function<void(const std::string&)> on_stage;
  /// Called with diagnostic lines (matched points and paths, bad hexes before relaxation); the
  /// library itself never prints.
  std::function<void(const std::string&)> on_debug;
};

}  // namespace hexcut
