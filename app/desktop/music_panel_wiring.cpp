// The Music panel wired to the music player and the dance: the track of --music or of the
// panel's field, its beats found again when a setting changes, a tapped tempo, "Compose to
// music", and what the timeline shows of the music.
#include <cstdio>
#include <string>

#include "app/desktop/desktop_app.h"
#include "core/audio/beat_grid.h"

namespace ks::desktop {
namespace {

// The panel's settings as the core's options (music_dance.h).
MusicDanceOptions dance_options(const ui::MusicPanelState& p) {
  MusicDanceOptions o;
  o.section_start = p.section_start;
  if (p.section_end > 0.0) o.section_end = p.section_end;
  o.cut_on = p.cut_on_bars ? CutOn::bars : CutOn::beats;
  o.warp = p.warp;
  o.beats.beats_per_bar = p.meter;
  if (p.downbeat_set) o.beats.downbeat = p.downbeat;
  if (p.bpm_set) o.beats.bpm = p.bpm;
  return o;
}

// The panel's settings as a project stores them, for the open track.
ProjectMusic project_music(const ui::MusicPanelState& p, const std::string& track) {
  ProjectMusic m;
  m.track = track;
  m.section_start = p.section_start;
  if (p.section_end > p.section_start) m.section_end = p.section_end;
  m.cut_on_bars = p.cut_on_bars;
  m.beats_per_bar = p.meter;
  if (p.downbeat_set) m.downbeat = p.downbeat;
  if (p.bpm_set) m.bpm = p.bpm;
  m.warp = p.warp;
  return m;
}

// The panel as an opened project's music sets it.
void set_panel(ui::MusicPanelState& p, const ProjectMusic& m) {
  p.file = m.track;
  p.section_start = m.section_start;
  p.section_end = m.section_end.value_or(0.0);
  p.cut_on_bars = m.cut_on_bars;
  p.meter = m.beats_per_bar;
  p.downbeat_set = m.downbeat.has_value();
  p.downbeat = m.downbeat.value_or(0.0);
  p.bpm_set = m.bpm.has_value();
  p.bpm = m.bpm.value_or(120.0);
  p.warp = static_cast<float>(m.warp);
}

}  // namespace

// An opened project brings its music (or none); the session's music follows the panel.
void DesktopApp::sync_project_music() {
  if (project_.music_generation() != music_generation_) {
    music_generation_ = project_.music_generation();
    if (const std::optional<ProjectMusic>& m = project_.music()) {
      set_panel(music_panel_, *m);
      open_music();
    } else if (music_.open()) {
      music_.close();
    }
  }
  project_.set_music(
      music_.open() ? std::optional<ProjectMusic>(project_music(music_panel_, music_.track()->path))
                    : std::nullopt);
}

void DesktopApp::open_music() {
  const MusicClockKind clock =
      options_.screenshot ? MusicClockKind::stepped : MusicClockKind::device;
  const Status opened = music_.open(music_panel_.file, dance_options(music_panel_), clock);
  music_message_ = opened ? "" : opened.error().message;
  if (!opened) std::fprintf(stderr, "kinesphere: %s\n", music_message_.c_str());
  show_music_notice();
}

// What the user should read once about the track and the clock: on stderr and the menu bar.
void DesktopApp::show_music_notice() {
  const std::string notice = music_.take_notice();
  if (notice.empty()) return;
  std::fprintf(stderr, "kinesphere: %s\n", notice.c_str());
  project_.show_status(notice, false);
}

void DesktopApp::compose_to_music() {
  if (!music_.open()) return;
  dance_.generate_to_music(music_.timing().cuts, music_.timing().seconds());
  music_message_ = dance_.dance_message();
}

void DesktopApp::draw_music() {
  ui::MusicPanelView view;
  view.open = music_.open();
  if (view.open) {
    const MusicTiming& t = music_.timing();
    view.bpm = t.beats.grid.bpm;
    view.beats = static_cast<int>(t.section_beats.size());
    view.bars = static_cast<int>(t.section_bars.size());
    view.section_seconds = t.seconds();
    view.track_seconds = t.track_seconds;
    view.fixed = t.beats.grid.fixed;
    view.clock = music_.clock()->description();
  }
  view.can_compose = dance_.graph_view().ready;
  view.message = music_message_;
  // Over the right half of the 3D view, below the similarity map's title bar; folded at first.
  const ui::Rect& v = layout_.viewport;
  const ui::Rect rect{v.x + 0.5f * v.width, v.y + 0.08f * v.height, 0.5f * v.width,
                      0.45f * v.height};
  const ui::MusicPanelRequest asked = ui::draw_music_panel(music_panel_, view, rect, relayout_);
  if (asked.tapped && music_panel_.taps.size() >= 2) {
    Result<TapTempo> tapped = tap_tempo(music_panel_.taps);
    if (tapped) {
      music_panel_.bpm = tapped->bpm;
      music_panel_.bpm_set = true;
    }
  }
  if (asked.load) open_music();
  if (asked.close) {
    music_.close();
    music_message_.clear();
  }
  if ((asked.apply || (asked.tapped && music_panel_.bpm_set)) && music_.open()) {
    const Status s = music_.retime(dance_options(music_panel_));
    music_message_ = s ? "" : s.error().message;
    show_music_notice();
  }
  if (asked.compose) compose_to_music();
  sync_project_music();
}

const ui::MusicStripView* DesktopApp::music_strip() {
  if (!music_.open()) return nullptr;
  const MusicTiming& t = music_.timing();
  music_strip_ = {music_.peaks(), t.seconds(), t.section_beats, t.section_bars};
  return &music_strip_;
}

}  // namespace ks::desktop
