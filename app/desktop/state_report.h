#pragma once
// What the desktop program shows that a test driving it with real input waits on
// (kinesphere --state-out FILE): the window title, the menu bar's message, the prompt waiting
// for an answer, the library, the graphs and the dance, and where a few controls are drawn
// (ui/item_probe). The file is rewritten atomically whenever any of it changes, so a reader
// sees one whole state or the one before.

#include <cstdint>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "ui/item_probe.h"

namespace ks::desktop {

/// One frame's observable state.
struct ObservedState {
  /// The window title (a "*" marks unsaved changes).
  std::string title;
  /// The menu bar's message, or empty.
  std::string status;
  /// True when the message reports a failure (drawn in red).
  bool status_failed = false;
  /// What the unsaved-changes prompt asks about ("quitting", ...), or empty when it is not up.
  std::string prompt;
  /// The project's file, or empty while unsaved.
  std::string project;
  /// Clips in the library.
  int clips = 0;
  /// True once the graphs of the analysed library are built.
  bool graphs = false;
  /// True when Generate can make a dance now.
  bool can_generate = false;
  /// The graph panel's message (why there are no graphs, or why Generate is off), or empty.
  std::string graph_message;
  /// Cuts of the dance on the timeline, or -1 when there is none.
  int dance_cuts = -1;
  /// Frames of the dance on the timeline (0 when there is none).
  int64_t dance_frames = 0;
  /// Increases whenever the dance changes (an edit, undo, a background composition taken).
  int dance_version = 0;
  /// True while a dance is being composed in the background.
  bool recomposing = false;
  /// The Style threshold (T_LMA) as the graph panel shows it.
  double style_threshold = 0.0;
  /// True while the playhead moves.
  bool playing = false;
  /// What the graph panel says the dance was made with, or empty.
  std::string made_with;
  /// The rule the graph panel composes with ("compose", ...).
  std::string policy;
  /// True when the dance follows a plan (see DanceController::plan_followed).
  bool plan_followed = false;
  /// Targets in the Plan panel's style schedule.
  int plan_targets = 0;
  /// The Plan panel's message (why the plan was not followed, opened or saved), or empty.
  std::string plan_message;
  /// Dancers on the stage: 2 while compared (side by side or in the A/B study), else 1.
  int dancers = 1;
  /// "side_by_side", "ab_study", or empty when not comparing.
  std::string compare;
  /// Answers of the A/B study so far (its file's and this session's).
  int ab_answers = 0;
  /// The track the dance plays to, or empty.
  std::string music_track;
  /// Tempo of its beat grid, beats per minute (0 without a track).
  double music_bpm = 0.0;
  /// Beats in the section danced.
  int music_beats = 0;
  /// Dance seconds the music is at.
  double music_seconds = 0.0;
  /// What keeps the music's time: "device", "silent" or empty without a track.
  std::string music_clock;
  /// Where the noted controls were drawn this frame: [x, y, width, height] by name, (x, y) the
  /// centre.
  std::vector<ui::NotedItem> items;
};

/// The state as one JSON object, keys in the order of ObservedState.
std::string state_json(const ObservedState& state);

/// Writes the state to a file when it changed.
class StateReport {
 public:
  /// Reports to `path`; an empty path reports nothing.
  explicit StateReport(std::string path = "") : path_(std::move(path)) {}
  /// True when there is a file to report to.
  bool enabled() const { return !path_.empty(); }
  /// Writes `state` atomically when its JSON differs from the last written.
  Status write(const ObservedState& state);

 private:
  std::string path_;
  std::string written_;
};

}  // namespace ks::desktop
