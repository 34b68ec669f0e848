#pragma once
// What the user set in the panels, as plain values without any drawing: the graph panel's
// sliders and rule, the similarity map's clips, the evaluation's labels and runs, and an export.
// The program keeps them between frames and saves some of them in the project; the panels
// (graph_panel, heatmap_panel, evaluation_panel, export_dialog) edit them.
//
// Sections: graph, similarity map, evaluation, export.

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/graph/motion_graph.h"
#include "core/synthesis/policy.h"

namespace ks::ui {

// --- graph ------------------------------------------------------------------------------------

/// How many selection rules there are (PolicyKind's values are 0 … kPolicyCount − 1).
inline constexpr size_t kPolicyCount = 5;

/// What the user set in the graph panel.
struct GraphSettings {
  /// Thresholds and weights; `method` is the graph a generated dance walks.
  GraphParams params;
  /// The transition selection rule: the composer by default, which holds the start's style
  /// without replaying itself.
  PolicyKind policy = PolicyKind::compose;
  /// Library clip (analysis order) that `example` follows, and `global` when set; −1: none.
  int example_clip = -1;
  /// Transitions in a generated dance (1 to 200).
  int transitions = 12;
  /// Seed of the generated dance.
  uint64_t seed = 1;

  /// Whether the two settings build the same graphs and dances (every field equal).
  bool operator==(const GraphSettings&) const = default;
};

// --- similarity map ---------------------------------------------------------------------------

/// Which similarity the map shows.
enum class HeatmapMode {
  /// Posture correlation P.
  posture,
  /// Style similarity S with the current weights.
  style,
  /// P and S side by side.
  both,
};

/// The user's choices in the heatmap panel; kept by the program between frames and edited by
/// the panel.
struct HeatmapSettings {
  /// Library index of the clip the transitions leave (rows).
  int clip_a = 0;
  /// Library index of the clip the transitions go to (columns).
  int clip_b = 0;
  /// What the map shows.
  HeatmapMode mode = HeatmapMode::both;
  /// Whether the window starts folded to its title bar (it covers part of the stage).
  bool folded_at_start = true;
};

// --- evaluation -------------------------------------------------------------------------------

/// The label rule for Bandai-Namco dataset-1 file names (dataset-1_<action>_<style>_<take>).
inline constexpr const char* kDatasetOneLabelRule = "regex:dataset-1_[^_]+_([^_]+)_";

/// The user's choices in the evaluation panel; kept by the program between frames and edited by
/// the panel.
struct EvaluationSettings {
  /// The label rule: `regex:PATTERN` or the path of a `file,label` CSV (empty: none yet).
  std::string label_rule;
  /// Path of a label distance CSV matrix; empty for 0 (same label) / 1 (different).
  std::string distances_path;
  /// Runs per method (R), 1 … 1000.
  int runs = 3;
  /// Transitions per run (N), 1 … 1e6.
  int transitions = 1000;
  /// Whether the window starts folded to its title bar (it covers part of the stage).
  bool folded_at_start = true;

  /// Whether every field is equal.
  bool operator==(const EvaluationSettings&) const = default;
};

// --- export -----------------------------------------------------------------------------------

/// What the user asked to export.
struct ExportSettings {
  /// The file to write (.glb or .bvh).
  std::string path;
  /// True for glTF (.glb), false for BVH.
  bool gltf = true;
  /// glTF only: write the skinned bone mesh.
  bool mesh = true;
  /// First frame of the dance to write.
  int first = 0;
  /// Last frame of the dance to write (inclusive).
  int last = 0;
  /// Output frame rate (the dance plays at 30).
  int fps = 30;
  /// BVH only: write lengths in the source clips' unit (true, the default) or in metres.
  bool source_units = true;
};

}  // namespace ks::ui
