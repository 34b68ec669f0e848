#pragma once
// The project file (JSON): what a user's session is made of, so reopening it shows the same
// library, sliders and dances. Saved atomically (core/io/atomic_file), so a crash during a save
// leaves the old file or the new one.
//
// Sections: the model, reading, writing.
//
// Paths (library inputs, the analysis cache) are absolute in memory. On disk each one is stored
// relative to the project file's folder when it lies inside that folder or below it (so a
// project folder can be moved or shared with its data), absolute otherwise; relative paths are
// resolved against the project file's folder on load.
//
// Reading validates every field: a wrong type, a value out of range or an unknown key is an
// Error naming the file and the JSON pointer of the field ("p.json: /graph/t_mg: ..."). A file
// written by a newer format version is refused rather than half understood.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/result.h"
#include "core/graph/motion_graph.h"
#include "core/io/plan_file.h"
#include "core/io/project_music.h"
#include "core/io/project_view.h"
#include "core/motion/joint_map.h"
#include "core/synthesis/composition.h"
#include "core/synthesis/policy.h"
#include "core/synthesis/transition_blend.h"

namespace ks {

/// Format version written by this build; files with a higher version are refused. Version 2
/// added the analysis options, version 3 the evaluation's settings and the cuts of the next
/// dance, version 4 the plan the dance follows, version 5 the joints picked per file, the view,
/// the export choices and the music; older files are read as having the defaults (no plan, no
/// picks, no saved view, no music).
inline constexpr int kProjectFormatVersion = 5;

/// The evaluation's settings besides the label rule, as the desktop program's panel holds them.
struct ProjectEvaluation {
  /// Label distance CSV (absolute in memory); empty for 0 (same style) / 1 (different).
  std::string distances;
  /// Dances each graph makes, 1 … 1000.
  int runs = 3;
  /// Cuts of each of those dances, 1 … 1000000.
  int transitions = 1000;
  /// Whether every field is equal.
  bool operator==(const ProjectEvaluation&) const = default;
};

/// A named dance with its editing history.
struct ProjectComposition {
  /// Unique name within the project (non-empty).
  std::string name;
  /// The dance as it is now (clip indices are those of the project's analysis).
  Composition composition;
  /// Undo snapshots, oldest first: undo goes back to history.back().
  std::vector<Composition> history;
  /// Redo snapshots, the next state to restore last.
  std::vector<Composition> redo;
};

/// Everything a project file holds.
struct Project {
  /// BVH files and folders of the library (absolute in memory), in analysis order.
  std::vector<std::string> library;
  /// The analysis cache (.ksa) of the library, absolute in memory; empty when none.
  std::string analysis;
  /// Joint map corrections applied to every clip.
  JointMapOverrides joint_map;
  /// Joints the user picked for single files that did not map (file, absolute in memory, to its
  /// picks; the desktop program's joint editor), version 5. The analysis takes them, with
  /// joint_map, as one map when they agree and every clip has the joints they name.
  std::map<std::string, JointMapOverrides> joint_fixes;
  /// Whether the analysis adds a left/right mirrored copy of every clip (clip indices count them).
  bool mirror = false;
  /// How clips get style labels for evaluation, e.g. "regex:..." or "csv:labels.csv"; empty
  /// when none (the text is kept as given; its meaning belongs to core/eval).
  std::string label_rule;
  /// Thresholds, weights and graph method.
  GraphParams graph;
  /// Selection policy and its options (its guide pointer is not stored and is null on load).
  PolicyOptions policy;
  /// Example clip of the example and global policies, absolute in memory; empty when none.
  std::string example;
  /// Blend windows of baked dances (the dance's and single cuts').
  BlendOptions blend;
  /// The evaluation's distances, runs and cuts.
  ProjectEvaluation evaluation;
  /// Cuts of the next dance the desktop program generates, 1 … 200; 0 (older files): as many as
  /// the project's dance has.
  int dance_cuts = 0;
  /// The plan the desktop program's dance follows (the plan file's format, under "plan"), or
  /// none. Its path is the project file's, so relative example paths are read from the
  /// project's folder.
  std::optional<PlanSpec> plan;
  /// The track the dance is composed and played to, with its settings, or none.
  std::optional<ProjectMusic> music;
  /// The named dances.
  std::vector<ProjectComposition> compositions;
  /// The view as the user left it.
  ProjectView view;
  /// The export dialog's choices.
  ProjectExport exporting;
  /// One line for each path the file gives relative to its folder whose ".." leads out of it
  /// ("p.json: /library/0: ../x.bvh leads out of the project's folder, to /data/x.bvh"). Such a
  /// path is read like any other, but a front end shows these lines: a project from someone else
  /// may read files its user does not expect. Set on reading, never saved (this program stores a
  /// path outside the folder as an absolute one).
  std::vector<std::string> outside_paths;

  /// The composition called `name`, or nullptr.
  const ProjectComposition* find(const std::string& name) const;
  /// The composition called `name`, or nullptr.
  ProjectComposition* find(const std::string& name);
};

/// Parses a project file's text. `path` names the file in errors and is the base relative
/// paths are resolved against.
Result<Project> parse_project(std::string_view text, const std::string& path);

/// Reads and parses a project file.
Result<Project> load_project(const std::string& path);

/// The JSON text of a project saved at `path` (paths made relative to its folder where
/// possible). Fails when the project itself is invalid (the same checks as reading).
Result<std::string> encode_project(const Project& project, const std::string& path);

/// Writes a project atomically. Errors name `path`.
Status save_project(const Project& project, const std::string& path);

}  // namespace ks
