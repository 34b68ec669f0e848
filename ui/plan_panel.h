#pragma once
// The Plan panel: everything a plan file holds (core/io/plan_file.h), edited as plain data: the
// dance's length, where it starts, the style schedule (targets from library clips, an example
// file or the start's own style, each with its seconds), the clips it may play, the passages it
// must keep, the blend window, the seed and the rule. It opens and saves plan files (the format
// `synth --plan` reads). The panel only edits and asks; the program resolves the plan against
// the library and composes with it.

#include <span>
#include <string>

#include "core/io/plan_file.h"
#include "ui/panel_layout.h"

namespace ks::ui {

/// The panel's state, kept by the program between frames.
struct PlanPanelState {
  /// The plan being edited.
  PlanSpec spec;
  /// The plan file to open or save (the text field).
  std::string file;
  /// Whether the window starts folded to its title bar (it covers part of the stage).
  bool folded_at_start = true;
};

/// What the panel shows this frame besides the plan.
struct PlanPanelView {
  /// Names of the library's clips (analysis order); empty before the analysis.
  std::span<const std::string> clip_names;
  /// True when the dance follows a plan now.
  bool followed = false;
  /// Why the plan could not be followed, opened or saved, or empty.
  std::string message;
  /// The library clip and clip frame the playhead is on while the dance plays, else −1
  /// ("start here").
  int playhead_clip = -1;
  /// See playhead_clip.
  int playhead_frame = -1;
  /// The dance's segment under the playhead as clip, first and last frame, else clip −1
  /// ("keep this").
  int segment_clip = -1;
  /// See segment_clip.
  int segment_first = -1;
  /// See segment_clip.
  int segment_last = -1;
};

/// What the user asked for this frame.
struct PlanPanelRequest {
  /// Compose a new dance following the plan as edited.
  bool compose = false;
  /// Stop following a plan.
  bool stop = false;
  /// Read the plan from PlanPanelState::file.
  bool open = false;
  /// Write the plan to PlanPanelState::file.
  bool save = false;
};

/// Keeps clip `name` out of the plan (an exact exclude entry) or lets it in again (removes the
/// exact entry); other globs are left alone.
void set_clip_excluded(PlanSpec& spec, const std::string& name, bool excluded);
/// Whether the plan excludes `name` by an exact exclude entry.
bool clip_excluded(const PlanSpec& spec, const std::string& name);

/// Draws the panel at `rect` (see place_next_panel), editing `state`.
PlanPanelRequest draw_plan_panel(PlanPanelState& state, const PlanPanelView& view, const Rect& rect,
                                 bool relayout);

}  // namespace ks::ui
