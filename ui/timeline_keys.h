#pragma once
// The timeline's keyboard: which key press does what. Plain data in and out, so the mapping is
// tested without a window; timeline_panel feeds it ImGui's key state.

namespace ks::ui {

/// The keys the timeline listens to.
enum class TimelineKey { space, left, right, home, end, z, y };

/// One key press with the modifiers held.
struct KeyPress {
  /// Which key.
  TimelineKey key = TimelineKey::space;
  /// Ctrl (or Cmd) held.
  bool ctrl = false;
  /// Shift held.
  bool shift = false;
  /// True when the press is the key repeating while held down.
  bool repeat = false;
};

/// What a key press asks of the timeline.
enum class TimelineCommand {
  /// Nothing.
  none,
  /// Play or pause (Space).
  play_pause,
  /// One frame back (Left).
  step_back,
  /// One frame on (Right).
  step_forward,
  /// One second back (Shift+Left).
  jump_back,
  /// One second on (Shift+Right).
  jump_forward,
  /// To the first frame (Home).
  first_frame,
  /// To the last frame (End).
  last_frame,
  /// Undo the last edit of the dance (Ctrl+Z).
  undo,
  /// Redo the last undone edit (Ctrl+Shift+Z or Ctrl+Y).
  redo,
};

/// The command of a key press. Stepping repeats while the key is held; everything else acts
/// once per press. Keys with Ctrl other than Z and Y do nothing (they belong to other tools).
TimelineCommand timeline_command(const KeyPress& press);

}  // namespace ks::ui
