#pragma once
// The Music panel: the track a dance is composed and played to (a path field), the section
// danced, where cuts fall (beats or bars), the meter and the downbeat, a tempo override or one
// tapped in, the warp's reach, and "Compose to music". The panel only edits and asks; the
// program reads the track, finds its beats and composes (as `synth --music` does).

#include <string>
#include <vector>

#include "ui/panel_layout.h"

namespace ks::ui {

/// The panel's settings, kept by the program between frames (and saved with the project).
struct MusicPanelState {
  /// The audio file (the text field).
  std::string file;
  /// Start of the section danced, track seconds.
  double section_start = 0.0;
  /// End of the section, track seconds (0: the track's end).
  double section_end = 0.0;
  /// True to cut on bars, false on beats.
  bool cut_on_bars = false;
  /// Beats per bar.
  int meter = 4;
  /// True when `downbeat` is used (else the first beat starts a bar).
  bool downbeat_set = false;
  /// A downbeat time, track seconds.
  double downbeat = 0.0;
  /// True when `bpm` replaces the tracked beats.
  bool bpm_set = false;
  /// A tempo given or tapped, beats per minute.
  double bpm = 120.0;
  /// Largest relative change of the dance's speed, in [0, 0.5].
  float warp = 0.15f;
  /// Times of the taps so far (ImGui seconds); the program turns them into a tempo.
  std::vector<double> taps;
  /// Whether the window starts folded to its title bar.
  bool folded_at_start = true;
};

/// What the panel shows this frame besides its settings.
struct MusicPanelView {
  /// True while a track is open.
  bool open = false;
  /// Tempo of the grid in use, beats per minute.
  double bpm = 0.0;
  /// Beats and bars in the section.
  int beats = 0, bars = 0;
  /// Length of the section and of the track, seconds.
  double section_seconds = 0.0, track_seconds = 0.0;
  /// True when the grid is at a fixed tempo (given, tapped or for want of beats).
  bool fixed = false;
  /// What keeps the time ("audio device: ...", or the silent clock).
  std::string clock;
  /// True when a dance can be composed now (the graphs are built).
  bool can_compose = false;
  /// A problem or notice to show, or empty.
  std::string message;
};

/// What the user asked for this frame.
struct MusicPanelRequest {
  /// Read the track of MusicPanelState::file.
  bool load = false;
  /// Find the beats again with the settings as edited.
  bool apply = false;
  /// A tap was added to MusicPanelState::taps (two or more make a tempo).
  bool tapped = false;
  /// Compose a dance to the music.
  bool compose = false;
  /// Stop playing the music.
  bool close = false;
};

/// Draws the panel at `rect` (see place_next_panel), editing `state`.
MusicPanelRequest draw_music_panel(MusicPanelState& state, const MusicPanelView& view,
                                   const Rect& rect, bool relayout);

}  // namespace ks::ui
