#pragma once
// The timeline panel: playback controls, the dance as a strip of segments coloured by source
// clip and label with a marker at every cut and a playhead to scrub, and, at the cut nearest
// the playhead, the ranked transitions it could take instead. Undo, redo and "regenerate from
// the playhead" are asked for here; the program does them. The keyboard works from anywhere in
// the window: Space, Left/Right (Shift: a second), Home/End, Ctrl+Z, Ctrl+Shift+Z (or Ctrl+Y).

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "ui/music_strip.h"
#include "ui/panel_layout.h"
#include "ui/segment_colours.h"
#include "ui/timeline_geometry.h"
#include "ui/timeline_zoom.h"
#include "ui/transition_alternatives.h"
#include "ui/transport.h"

namespace ks::ui {

/// One segment as the strip shows it.
struct TimelineSegment {
  /// Source clip (index into TimelineView::clip_names).
  int32_t clip = 0;
  /// First frame of the source clip it plays.
  int32_t first = 0;
  /// Last frame of the source clip it plays.
  int32_t last = 0;
};

/// What the timeline shows this frame. Spans point into the caller's data.
struct TimelineView {
  /// Dance frame at which each segment starts, plus the total (segment_start_frames()).
  std::span<const int64_t> segment_starts;
  /// The segments, in order.
  std::span<const TimelineSegment> segments;
  /// Name of every library clip.
  std::span<const std::string> clip_names;
  /// What the blocks show of each clip's name (distinguishing_names), or empty for the names.
  std::span<const std::string> short_names;
  /// Label and colour of every library clip.
  const ClipColours* colours = nullptr;
  /// The cut whose alternatives are listed (nearest_cut of the playhead), or −1.
  int selected_cut = -1;
  /// Score of the transition each cut takes now (same order as the cuts).
  std::span<const double> cut_scores;
  /// The blend window of `selected_cut` in frames, or 0 (not editable here).
  int cut_blend = 0;
  /// The alternatives at `selected_cut`, best first.
  std::span<const TransitionAlternative> alternatives;
  /// What plays: "Dance" or the clip's name.
  std::string_view title;
  /// A problem to show (e.g. why the dance could not be generated), or empty.
  std::string_view message;
  /// True when the strip shows a composed dance (else a single clip).
  bool is_dance = false;
  /// Whether the edit history has a step back.
  bool can_undo = false;
  /// Whether an undone step can be restored.
  bool can_redo = false;
  /// Whether the dance can be regenerated (graphs built).
  bool can_regenerate = false;
  /// While a single clip plays: whether there is a composed dance to go back to.
  bool dance_available = false;
  /// The "ghost of the coming cut" switch the panel edits, or nullptr to offer none.
  bool* ghost = nullptr;
  /// The music the dance plays to (waveform, beats, bars), or nullptr for none.
  const MusicStripView* music = nullptr;
};

/// What the user asked of the dance this frame (the playhead is moved directly).
struct TimelineRequest {
  /// Undo the last edit.
  bool undo = false;
  /// Redo the last undone edit.
  bool redo = false;
  /// Keep the dance up to the playhead and let the rule compose the rest anew.
  bool regenerate = false;
  /// Index into TimelineView::alternatives of the transition picked for the selected cut, or −1.
  int pick = -1;
  /// A new blend window (frames, 1 to 60) for the selected cut, or −1.
  int cut_blend = -1;
  /// Play the composed dance again instead of the single clip.
  bool show_dance = false;
};

/// Applies the timeline's keyboard shortcuts to `transport` and returns the edits they ask for.
/// Does nothing while the user types into a field.
TimelineRequest apply_timeline_keys(Transport& transport);

/// The strip's zoom as the Timeline panel keeps it (no zoom before the panel was first drawn).
TimelineZoom kept_timeline_zoom();
/// Makes `zoom` the strip's zoom (a reopened project's); the panel clamps it to its width when
/// drawn. Does nothing before the panel was first drawn.
void keep_timeline_zoom(const TimelineZoom& zoom);

/// Draws the timeline panel at `rect` (see place_next_panel); scrubbing and the playback
/// controls move `transport`.
TimelineRequest draw_timeline_panel(Transport& transport, const TimelineView& view,
                                    const Rect& rect, bool relayout);

}  // namespace ks::ui
