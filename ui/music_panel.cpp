#include "ui/music_panel.h"

#include <algorithm>

#include <imgui.h>

#include "ui/item_probe.h"
#include "ui/panel_placement.h"
#include "ui/widgets.h"

namespace ks::ui {
namespace {

// Taps further apart than this start a new tempo.
constexpr double kTapGap = 2.0;

void track_line(MusicPanelState& state, MusicPanelRequest& request) {
  char buffer[1024];
  const size_t n = std::min(state.file.size(), sizeof buffer - 1);
  state.file.copy(buffer, n);
  buffer[n] = '\0';
  ImGui::SetNextItemWidth(-ImGui::GetFontSize() * 8.0f);
  if (ImGui::InputText("##music_file", buffer, sizeof buffer)) state.file = buffer;
  hover_tip("An audio file: WAV, FLAC, OGG/Vorbis or MP3.");
  ImGui::SameLine();
  if (ImGui::Button("Load")) request.load = true;
  note_item("music_load");
  ImGui::SameLine();
  if (ImGui::Button("Close")) request.close = true;
}

// Section, cuts, meter, downbeat, tempo and warp; any change finds the beats again.
void timing_settings(MusicPanelState& state, MusicPanelRequest& request) {
  bool changed = false;
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 10.0f);
  double section[2] = {state.section_start, state.section_end};
  if (ImGui::InputScalarN("Section A:B (s)", ImGuiDataType_Double, section, 2, nullptr, nullptr,
                          "%.2f", ImGuiInputTextFlags_EnterReturnsTrue)) {
    state.section_start = std::max(section[0], 0.0);
    state.section_end = std::max(section[1], 0.0);
    changed = true;
  }
  hover_tip("The part of the track the dance lasts, in seconds (B = 0: to the track's end).");
  int on = state.cut_on_bars ? 1 : 0;
  changed |= ImGui::RadioButton("Cut on beats", &on, 0);
  ImGui::SameLine();
  changed |= ImGui::RadioButton("on bars", &on, 1);
  state.cut_on_bars = on == 1;
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6.0f);
  changed |= ImGui::SliderInt("Beats per bar", &state.meter, 1, 16);
  changed |= ImGui::Checkbox("Downbeat at", &state.downbeat_set);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6.0f);
  changed |= ImGui::DragScalar("s##downbeat", ImGuiDataType_Double, &state.downbeat, 0.01f);
  hover_tip("Shift the bars: the beat nearest this time starts a bar.");
  changed |= ImGui::Checkbox("Fixed tempo", &state.bpm_set);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6.0f);
  const double low = 20.0, high = 400.0;
  changed |= ImGui::SliderScalar("BPM", ImGuiDataType_Double, &state.bpm, &low, &high, "%.1f");
  ImGui::SameLine();
  if (ImGui::Button("Tap")) {
    const double now = ImGui::GetTime();
    if (!state.taps.empty() && now - state.taps.back() > kTapGap) state.taps.clear();
    state.taps.push_back(now);
    request.tapped = true;
  }
  hover_tip("Tap on the beat a few times: the tempo of the taps replaces the tracked beats.");
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6.0f);
  changed |= ImGui::SliderFloat("Warp", &state.warp, 0.0f, 0.5f, "±%.2f");
  hover_tip("How much each segment may speed up or slow down to put its own beats on the music's.");
  request.apply |= changed;
}

}  // namespace

MusicPanelRequest draw_music_panel(MusicPanelState& state, const MusicPanelView& view,
                                   const Rect& rect, bool relayout) {
  place_next_panel(rect, relayout);
  ImGui::SetNextWindowCollapsed(state.folded_at_start, ImGuiCond_FirstUseEver);
  MusicPanelRequest request;
  if (!ImGui::Begin("Music")) {
    ImGui::End();
    return request;
  }
  track_line(state, request);
  if (view.open) {
    ImGui::Text("%.1f BPM%s, %d beats, %d bars in %.1f s of %.1f s", view.bpm,
                view.fixed ? " (fixed grid)" : "", view.beats, view.bars, view.section_seconds,
                view.track_seconds);
    ImGui::TextDisabled("%s", view.clock.c_str());
  } else {
    ImGui::TextDisabled("No track: the dance plays without music.");
  }
  timing_settings(state, request);
  ImGui::BeginDisabled(!view.open || !view.can_compose);
  if (ImGui::Button("Compose to music")) request.compose = true;
  note_item("music_compose");
  ImGui::EndDisabled();
  hover_tip("Compose a dance as long as the section, with its cuts on the beats or bars.");
  if (!view.message.empty()) wrapped_text(kErrorColour, view.message);
  ImGui::End();
  return request;
}

}  // namespace ks::ui
