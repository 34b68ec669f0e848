#pragma once
// The desktop program's side of a project file, without any drawing: what of the running
// session a project holds (library inputs, sliders, policy, blend, the dance with its full
// undo/redo history, the joints picked, the view), turning a loaded project back into that, whether
// the session changed since it was saved, when to autosave and where the autosave goes, and the
// window title.
//
// Sections: session and project, autosave, change tracking, title.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/io/project_file.h"
#include "core/synthesis/composition.h"
#include "ui/panel_settings.h"

namespace ks::desktop {

// --- session and project ----------------------------------------------------------------------

/// Name of the composition the desktop program edits when a project has none of its own.
inline constexpr const char* kDefaultDanceName = "dance";

/// What of the running program a project file holds.
struct SessionState {
  /// BVH files and folders of the library, in the order they were added (= analysis order).
  std::vector<std::string> library;
  /// The saved analysis of the library (.ksa), or empty.
  std::string analysis;
  /// Whether the analysis adds a left/right mirrored copy of every clip.
  bool mirror = false;
  /// The graph panel: sliders, method, policy, seed and the next dance's number of cuts.
  ui::GraphSettings graph;
  /// The evaluation panel: the label rule, the distances, runs and cuts (not whether it starts
  /// folded, which is the window's).
  ui::EvaluationSettings evaluation;
  /// Blend window of baked dances.
  BlendOptions blend;
  /// The plan the dance follows, or none.
  std::optional<PlanSpec> plan;
  /// The track the dance plays to, with its settings, or none.
  std::optional<ProjectMusic> music;
  /// The dance being edited, with its history (see CompositionEditor), when there is one.
  std::optional<ProjectComposition> dance;
  /// The joints named for every clip (a project's joint map; the joint editor's starting picks).
  JointMapOverrides joint_map;
  /// The joints the user picked in the joint editor for each file that did not map.
  std::map<std::string, JointMapOverrides> joint_fixes;
  /// The camera and the timeline's zoom.
  ProjectView view;
  /// The export dialog's choices.
  ProjectExport exporting;
};

/// The project of `state`. Fields the program does not edit (example, the policy's intervals,
/// other compositions) are kept from `base`, the project last opened
/// or saved (an empty Project for a new one), and so is its analysis file while the library is
/// the same. Paths are made absolute.
Project project_from_session(const SessionState& state, const Project& base);

/// The session a project describes. The dance is the composition called `dance_name`, else the
/// project's first one; the number of cuts of new dances is the project's, or (older files) the
/// dance's.
SessionState session_from_project(const Project& project,
                                  const std::string& dance_name = kDefaultDanceName);

// --- autosave ---------------------------------------------------------------------------------

/// Seconds between autosaves of a changed session.
inline constexpr double kAutosaveSeconds = 30.0;

/// Where the autosave of a project goes: "<folder>/<name>.autosave.json" beside "<name>.json".
/// For an unsaved session (empty path): autosave.json in the user's cache folder
/// ($XDG_CACHE_HOME/kinesphere, else ~/.cache/kinesphere); empty when there is none.
std::string autosave_path(const std::string& project_path);

/// True when the autosave of `project_path` exists and was written after the project was.
bool autosave_is_newer(const std::string& project_path);

// --- change tracking --------------------------------------------------------------------------

/// Whether the session changed since it was saved, and whether an autosave is due. The program
/// reports what it shows every frame; a new composer, a new dance version, moved sliders or
/// another analysis option is a change.
class ChangeTracker {
 public:
  /// Reports the state of this frame: `composer` identifies the composer (a new one is a new
  /// library), `dance_version` its dance, `mirror` the analysis's mirror option.
  void observe(const void* composer, int dance_version, const ui::GraphSettings& graph, bool mirror,
               const ui::EvaluationSettings& evaluation = {});
  /// The session as observed last is saved (or was just opened): nothing is unsaved.
  void mark_saved();
  /// Marks a change that observe() cannot see (e.g. clips added).
  void mark_changed();
  /// True when something changed since mark_saved().
  bool dirty() const { return dirty_; }
  /// True when the session changed since the last autosave (or save) and the last autosave (or
  /// the failed try) is at least `interval` seconds old at time `now`.
  bool autosave_due(double now, double interval = kAutosaveSeconds) const;
  /// An autosave was written at time `now`.
  void mark_autosaved(double now);
  /// An autosave failed at time `now`: it is tried again `interval` seconds later.
  void mark_autosave_failed(double now);

 private:
  const void* composer_ = nullptr;
  int dance_version_ = -1;
  ui::GraphSettings graph_;
  bool mirror_ = false;
  ui::EvaluationSettings evaluation_;
  bool seen_ = false;
  bool dirty_ = false;
  bool autosave_pending_ = false;
  double last_autosave_ = 0.0;
};

// --- title ------------------------------------------------------------------------------------

/// The window title: "Kinesphere - <project name>" ("untitled" when unsaved) with a "*" when
/// there are unsaved changes.
std::string window_title(const std::string& project_path, bool dirty);

}  // namespace ks::desktop
