#include "ui/timeline_panel.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include <imgui.h>
#include <imgui_internal.h>

#include "ui/item_probe.h"
#include "ui/panel_placement.h"
#include "ui/timeline_keys.h"
#include "ui/timeline_zoom.h"
#include "ui/transport_controls.h"
#include "ui/widgets.h"

namespace ks::ui {
namespace {

const ImU32 kStripBackground = IM_COL32(34, 36, 42, 255);
const ImU32 kMarkerColour = IM_COL32(235, 235, 240, 255);
const ImU32 kSelectedMarkerColour = IM_COL32(255, 236, 120, 255);
const ImU32 kPlayheadColour = IM_COL32(255, 255, 255, 255);
const ImU32 kPlayheadOutline = IM_COL32(0, 0, 0, 255);
const ImU32 kLabelColour = IM_COL32(16, 16, 20, 255);
const ImU32 kLoopShade = IM_COL32(255, 255, 255, 60);
const ImU32 kLoopMarkColour = IM_COL32(120, 230, 255, 255);
// A click this close to a cut marker (pixels) lands exactly on the cut.
constexpr float kMarkerSnap = 4.0f;

ImU32 to_imgui(const SegmentColour& c) {
  return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, 1.0f));
}

const char* clip_name(const TimelineView& view, int32_t clip) {
  if (clip < 0 || static_cast<size_t>(clip) >= view.clip_names.size()) return "?";
  return view.clip_names[static_cast<size_t>(clip)].c_str();
}

// What a block shows: the distinguishing part of the clip's name (the tooltip has it whole).
const char* block_name(const TimelineView& view, int32_t clip) {
  if (clip < 0 || static_cast<size_t>(clip) >= view.short_names.size()) {
    return clip_name(view, clip);
  }
  return view.short_names[static_cast<size_t>(clip)].c_str();
}

// The strip's zoom, kept in ImGui's storage of the panel: the mouse wheel over the strip zooms
// about the mouse, Shift+wheel (or a sideways wheel) scrolls, and playback keeps the playhead in
// view.
// The zoom is kept under the panel window's own ids, so that a project's zoom can be read and
// set from outside the panel (kept_timeline_zoom).
struct ZoomStorage {
  ImGuiStorage* storage = nullptr;
  ImGuiID zoom_id = 0, scroll_id = 0;
};

ZoomStorage zoom_storage(ImGuiWindow* timeline) {
  if (timeline == nullptr) return {};
  return {&timeline->StateStorage, ImHashStr("##strip_zoom", 0, timeline->ID),
          ImHashStr("##strip_scroll", 0, timeline->ID)};
}

TimelineZoom strip_zoom(const Transport& transport, float x, float width) {
  const ZoomStorage kept = zoom_storage(ImGui::GetCurrentWindow());
  ImGuiStorage* storage = kept.storage;
  const ImGuiID zoom_id = kept.zoom_id, scroll_id = kept.scroll_id;
  TimelineZoom z{storage->GetFloat(zoom_id, 1.0f), storage->GetFloat(scroll_id, 0.0f)};
  const ImGuiIO& io = ImGui::GetIO();
  if (ImGui::IsItemHovered()) {
    const float sideways = io.KeyShift ? io.MouseWheel : io.MouseWheelH;
    if (!io.KeyShift && io.MouseWheel != 0.0f) {
      z = zoom_about(z, std::pow(1.25f, io.MouseWheel), io.MousePos.x - x, width);
    }
    if (sideways != 0.0f) z = scroll_by(z, -sideways * width * 0.1f, width);
  }
  z = scroll_by(z, 0.0f, width);
  if (transport.playing() && z.zoom > 1.0f && transport.frame_count() > 0) {
    const float at = width * z.zoom * static_cast<float>(transport.frame()) /
                     static_cast<float>(transport.frame_count());
    if (at < z.scroll || at > z.scroll + width)
      z = scroll_by(z, at - z.scroll - 0.1f * width, width);
  }
  storage->SetFloat(zoom_id, z.zoom);
  storage->SetFloat(scroll_id, z.scroll);
  return z;
}

// The segment that plays dance frame `frame`.
int segment_at(const TimelineView& view, int64_t frame) {
  const auto& starts = view.segment_starts;
  if (starts.size() < 2) return -1;
  const auto it = std::upper_bound(starts.begin(), starts.end() - 1, frame);
  return std::max(static_cast<int>(it - starts.begin()) - 1, 0);
}

void segment_tooltip(const TimelineView& view, int segment, double fps) {
  const TimelineSegment& s = view.segments[static_cast<size_t>(segment)];
  const int64_t start = view.segment_starts[static_cast<size_t>(segment)];
  const int64_t end = view.segment_starts[static_cast<size_t>(segment) + 1];
  ImGui::BeginTooltip();
  ImGui::Text("%s", clip_name(view, s.clip));
  if (view.colours != nullptr && static_cast<size_t>(s.clip) < view.colours->labels.size()) {
    ImGui::TextDisabled("label: %s", view.colours->labels[static_cast<size_t>(s.clip)].c_str());
  }
  ImGui::Text("clip frames %d to %d", s.first, s.last);
  ImGui::Text("danced from %.2f s to %.2f s", static_cast<double>(start) / fps,
              static_cast<double>(end) / fps);
  ImGui::EndTooltip();
}

void cut_tooltip(const TimelineView& view, int cut) {
  const TimelineSegment& a = view.segments[static_cast<size_t>(cut)];
  const TimelineSegment& b = view.segments[static_cast<size_t>(cut) + 1];
  ImGui::BeginTooltip();
  ImGui::Text("Cut %d: %s frame %d  ->  %s frame %d", cut + 1, clip_name(view, a.clip), a.last,
              clip_name(view, b.clip), b.first);
  if (static_cast<size_t>(cut) < view.cut_scores.size() &&
      std::isfinite(view.cut_scores[static_cast<size_t>(cut)])) {
    ImGui::Text("match %.3f", view.cut_scores[static_cast<size_t>(cut)]);
  }
  ImGui::TextDisabled("Click to go there and see the other ways this cut could go.");
  ImGui::EndTooltip();
}

// The A-B loop's passage, shaded, with its marks, and the playhead over them, on the strip
// between heights `top` and `bottom`.
void draw_loop_and_playhead(ImDrawList* draw, const Transport& transport,
                            const TimelineScale& scale, float top, float bottom) {
  const ImVec2 p0(0.0f, top), p1(0.0f, bottom);
  const int loop_marks[2] = {transport.loop_a(), transport.loop_b()};
  if (transport.has_loop_range()) {
    draw->AddRectFilled(ImVec2(scale.x_of(loop_marks[0]), p0.y),
                        ImVec2(scale.x_of(loop_marks[1] + 1), p1.y), kLoopShade);
  }
  for (const int mark : loop_marks) {
    if (mark < 0) continue;
    const float mx = std::round(scale.x_of(mark));
    draw->AddRectFilled(ImVec2(mx - 1.0f, p0.y), ImVec2(mx + 1.0f, p1.y), kLoopMarkColour);
  }
  // The playhead: white with a black outline, so it shows on every segment colour.
  const float x = std::round(scale.x_of(transport.frame()));
  draw->AddRectFilled(ImVec2(x - 2.0f, p0.y - 5.0f), ImVec2(x + 2.0f, p1.y + 5.0f),
                      kPlayheadOutline);
  draw->AddRectFilled(ImVec2(x - 1.0f, p0.y - 4.0f), ImVec2(x + 1.0f, p1.y + 4.0f),
                      kPlayheadColour);
  draw->AddTriangleFilled(ImVec2(x - 7.0f, p1.y + 7.0f), ImVec2(x + 7.0f, p1.y + 7.0f),
                          ImVec2(x, p1.y - 2.0f), kPlayheadOutline);
  draw->AddTriangleFilled(ImVec2(x - 5.0f, p1.y + 6.0f), ImVec2(x + 5.0f, p1.y + 6.0f),
                          ImVec2(x, p1.y), kPlayheadColour);
}

// The strip: segments, cut markers and the playhead; click or drag to scrub. Returns where the
// frames went, for the music strip below it.
TimelineScale draw_strip(Transport& transport, const TimelineView& view) {
  const float height = ImGui::GetFrameHeight() * 1.7f;
  const float width = std::max(ImGui::GetContentRegionAvail().x, 1.0f);
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("##strip", ImVec2(width, height));
  const ImVec2 p1(p0.x + width, p0.y + height);
  const TimelineZoom zoom = strip_zoom(transport, p0.x, width);
  const TimelineScale scale{p0.x - zoom.scroll, width * zoom.zoom, transport.frame_count()};
  const float mouse_x = ImGui::GetIO().MousePos.x;
  const auto& starts = view.segment_starts;

  if (ImGui::IsItemActive()) {
    const int cut = cut_at_x(starts, scale, mouse_x, kMarkerSnap);
    transport.seek(static_cast<int>(cut >= 0 ? starts[static_cast<size_t>(cut) + 1]
                                             : scale.frame_at(mouse_x)));
  } else if (ImGui::IsItemHovered() && !view.segments.empty()) {
    const int cut = cut_at_x(starts, scale, mouse_x, kMarkerSnap);
    if (cut >= 0) {
      cut_tooltip(view, cut);
    } else {
      segment_tooltip(view, segment_at(view, scale.frame_at(mouse_x)), transport.fps());
    }
  }

  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddRectFilled(p0, p1, kStripBackground);
  // A zoomed strip is drawn wider than the panel: only its visible part shows (unzoomed, the
  // playhead's arrows may stick out at the ends).
  const float spill = zoom.zoom > 1.0f ? 0.0f : 8.0f;
  draw->PushClipRect(ImVec2(p0.x - spill, p0.y - 8.0f), ImVec2(p1.x + spill, p1.y + 8.0f), true);
  const std::vector<TimelineSpan> spans = segment_spans(starts, scale);
  for (size_t k = 0; k < spans.size() && k < view.segments.size(); ++k) {
    const int32_t clip = view.segments[k].clip;
    const SegmentColour colour =
        view.colours != nullptr && static_cast<size_t>(clip) < view.colours->colours.size()
            ? view.colours->colours[static_cast<size_t>(clip)]
            : SegmentColour{0.5f, 0.6f, 0.8f};
    const ImVec2 a(spans[k].x_begin, p0.y), b(spans[k].x_end, p1.y);
    draw->AddRectFilled(a, b, to_imgui(colour));
    // The distinguishing part of the clip's name where it fits, clipped to the segment.
    const char* name = block_name(view, clip);
    const ImVec2 text = ImGui::CalcTextSize(name);
    if (b.x - a.x > std::min(text.x, 40.0f) + 6.0f) {
      draw->PushClipRect(ImVec2(a.x + 3.0f, a.y), ImVec2(b.x - 3.0f, b.y), true);
      draw->AddText(ImVec2(a.x + 4.0f, p0.y + 0.5f * (height - text.y)), kLabelColour, name);
      draw->PopClipRect();
    }
  }
  for (size_t k = 1; k + 1 < starts.size(); ++k) {
    const float x = std::round(scale.x_of(static_cast<double>(starts[k])));
    const bool selected = static_cast<int>(k) - 1 == view.selected_cut;
    const ImU32 colour = selected ? kSelectedMarkerColour : kMarkerColour;
    draw->AddRectFilled(ImVec2(x - 1.0f, p0.y - 3.0f), ImVec2(x + 2.0f, p1.y + 3.0f), colour);
    draw->AddTriangleFilled(ImVec2(x - 5.0f, p0.y - 4.0f), ImVec2(x + 6.0f, p0.y - 4.0f),
                            ImVec2(x + 0.5f, p0.y + 3.0f), colour);
  }
  draw_loop_and_playhead(draw, transport, scale, p0.y, p1.y);
  draw->PopClipRect();
  ImGui::Dummy(ImVec2(0.0f, 4.0f));
  return scale;
}

ImU32 fit_colour(BeatFit fit) {
  switch (fit) {
    case BeatFit::on_beat:
      return IM_COL32(90, 220, 120, 255);
    case BeatFit::near:
      return IM_COL32(240, 190, 60, 255);
    case BeatFit::off:
      break;
  }
  return IM_COL32(235, 80, 70, 255);
}

// Under the strip, on its scale: the section's waveform, bar lines (bright) and beat ticks,
// and a marker at every cut coloured by its distance to the nearest beat.
void draw_music_strip(const TimelineView& view, const TimelineScale& scale, double fps) {
  const MusicStripView& music = *view.music;
  const float height = ImGui::GetFrameHeight() * 1.6f;
  const float width = std::max(ImGui::GetContentRegionAvail().x, 1.0f);
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("##music_strip", ImVec2(width, height));
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip(
        "The music: its waveform, bars (bright lines) and beats (ticks). Cut markers are green "
        "within a frame of a beat, amber within three frames, red further.");
  }
  const ImVec2 p1(p0.x + width, p0.y + height);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddRectFilled(p0, p1, IM_COL32(22, 24, 30, 255));
  draw->PushClipRect(p0, p1, true);
  const float mid = 0.5f * (p0.y + p1.y);
  auto x_at = [&](double seconds) { return scale.x_of(seconds * fps); };
  if (!music.peaks.empty() && music.seconds > 0.0) {
    const double per_peak = music.seconds / static_cast<double>(music.peaks.size());
    for (size_t i = 0; i < music.peaks.size(); ++i) {
      const float a = x_at(static_cast<double>(i) * per_peak);
      const float b = std::max(x_at(static_cast<double>(i + 1) * per_peak), a + 1.0f);
      if (b < p0.x || a > p1.x) continue;
      const float h = 0.45f * height * std::min(music.peaks[i], 1.0f);
      draw->AddRectFilled(ImVec2(a, mid - h), ImVec2(b, mid + h), IM_COL32(90, 140, 200, 255));
    }
  }
  for (const double t : music.beats) {
    const float x = std::round(x_at(t));
    draw->AddLine(ImVec2(x, p1.y - 0.25f * height), ImVec2(x, p1.y), IM_COL32(200, 200, 210, 200));
  }
  for (const double t : music.bars) {
    const float x = std::round(x_at(t));
    draw->AddLine(ImVec2(x, p0.y), ImVec2(x, p1.y), IM_COL32(250, 250, 255, 230), 2.0f);
  }
  const auto& starts = view.segment_starts;
  for (size_t k = 1; k + 1 < starts.size(); ++k) {
    const double t = static_cast<double>(starts[k]) / fps;
    const ImU32 colour = fit_colour(beat_fit(nearest_beat_offset(music.beats, t), fps));
    const float x = std::round(x_at(t));
    draw->AddTriangleFilled(ImVec2(x - 6.0f, p0.y), ImVec2(x + 6.0f, p0.y), ImVec2(x, p0.y + 9.0f),
                            colour);
    draw->AddRectFilled(ImVec2(x - 1.0f, p0.y), ImVec2(x + 1.0f, p1.y), colour);
  }
  draw->PopClipRect();
  ImGui::Dummy(ImVec2(0.0f, 2.0f));
}

void edit_buttons(const TimelineView& view, TimelineRequest& request) {
  ImGui::BeginDisabled(!view.can_undo);
  if (ImGui::Button("Undo")) request.undo = true;
  ImGui::EndDisabled();
  hover_tip("Take back the last change to the dance (Ctrl+Z).");
  ImGui::SameLine();
  ImGui::BeginDisabled(!view.can_redo);
  if (ImGui::Button("Redo")) request.redo = true;
  ImGui::EndDisabled();
  hover_tip("Put back the change you took back (Ctrl+Shift+Z).");
  ImGui::SameLine();
  ImGui::BeginDisabled(!view.can_regenerate);
  if (ImGui::Button("Regenerate from playhead")) request.regenerate = true;
  ImGui::EndDisabled();
  hover_tip(
      "Keep the dance up to the playhead and let the rule in the Graph panel compose the "
      "rest anew (with the graph as it is set now).");
  if (view.ghost != nullptr) {
    ImGui::SameLine();
    ImGui::Checkbox("Ghost", view.ghost);
    hover_tip(
        "Before each cut, show in pale blue the pose the dance is cutting to, so you can see "
        "where the movement is heading.");
  }
}

void alternatives_list(const TimelineView& view, TimelineRequest& request) {
  const int cut = view.selected_cut;
  if (cut < 0 || static_cast<size_t>(cut) + 1 >= view.segments.size()) {
    ImGui::TextDisabled("No cut yet: generate a dance in the Graph panel.");
    return;
  }
  const TimelineSegment& a = view.segments[static_cast<size_t>(cut)];
  const TimelineSegment& b = view.segments[static_cast<size_t>(cut) + 1];
  ImGui::Text("Cut %d of %d: %s frame %d -> %s frame %d", cut + 1,
              static_cast<int>(view.segments.size()) - 1, clip_name(view, a.clip), a.last,
              clip_name(view, b.clip), b.first);
  hover_tip(
      "The cut nearest the playhead. Below are the other ways the dance could go on from "
      "here, the best match first; pick one to take it instead.");
  if (view.cut_blend > 0) {
    int window = view.cut_blend;
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 7.0f);
    if (ImGui::InputInt("Blend of this cut (frames)", &window)) {
      request.cut_blend = std::clamp(window, 1, 60);
    }
    note_item("Blend of this cut");
    hover_tip(
        "How many frames this cut blends one movement into the next (1: a plain cut; up "
        "to 60). The other cuts keep theirs; saved with the project.");
  }
  if (view.alternatives.empty()) {
    ImGui::TextDisabled("The graph as set now keeps no other cut near this one.");
    return;
  }
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY |
                                ImGuiTableFlags_BordersOuter | ImGuiTableFlags_SizingStretchProp;
  if (!ImGui::BeginTable("alternatives", 4, flags, ImVec2(0.0f, 0.0f))) return;
  ImGui::TableSetupScrollFreeze(0, 1);
  ImGui::TableSetupColumn("#", ImGuiTableColumnFlags_WidthFixed, ImGui::GetFontSize() * 2.2f);
  ImGui::TableSetupColumn("Leaves at", ImGuiTableColumnFlags_WidthStretch, 1.0f);
  ImGui::TableSetupColumn("Continues with", ImGuiTableColumnFlags_WidthStretch, 2.0f);
  ImGui::TableSetupColumn("Match", ImGuiTableColumnFlags_WidthStretch, 0.7f);
  ImGui::TableHeadersRow();
  for (size_t i = 0; i < view.alternatives.size(); ++i) {
    const TransitionAlternative& alt = view.alternatives[i];
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    char label[64];
    std::snprintf(label, sizeof label, "%zu%s##alt%zu", i + 1, alt.current ? "*" : "", i);
    if (ImGui::Selectable(label, alt.current, ImGuiSelectableFlags_SpanAllColumns) &&
        !alt.current) {
      request.pick = static_cast<int>(i);
    }
    if (!alt.current) {
      hover_tip(
          "Take this cut instead: the dance up to here stays, and the rest is composed anew "
          "from it (Ctrl+Z takes it back).");
    } else {
      std::string tip = "The cut the dance takes now.";
      if (!alt.kept) {
        tip +=
            " The graph as set now no longer keeps it (the sliders moved since it was taken); "
            "the dance still plays it.";
      }
      if (alt.terms) tip += "\nThe composer chose it for: " + describe_terms(*alt.terms) + ".";
      hover_tip(tip.c_str());
    }
    ImGui::TableSetColumnIndex(1);
    ImGui::Text("frame %d (%+d)", alt.src_frame, alt.src_frame - a.last);
    ImGui::TableSetColumnIndex(2);
    ImGui::Text("%s frame %d", clip_name(view, alt.dst_clip), alt.dst_frame + 1);
    ImGui::TableSetColumnIndex(3);
    ImGui::Text(alt.kept ? "%.3f" : "%.3f (not kept now)", alt.score);
  }
  ImGui::EndTable();
}

}  // namespace

TimelineRequest apply_timeline_keys(Transport& transport) {
  TimelineRequest request;
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return request;
  struct Binding {
    TimelineKey key;
    ImGuiKey imgui;
  };
  static constexpr std::array<Binding, 7> kBindings{{{TimelineKey::space, ImGuiKey_Space},
                                                     {TimelineKey::left, ImGuiKey_LeftArrow},
                                                     {TimelineKey::right, ImGuiKey_RightArrow},
                                                     {TimelineKey::home, ImGuiKey_Home},
                                                     {TimelineKey::end, ImGuiKey_End},
                                                     {TimelineKey::z, ImGuiKey_Z},
                                                     {TimelineKey::y, ImGuiKey_Y}}};
  const int second = std::max(static_cast<int>(std::lround(transport.fps())), 1);
  for (const Binding& b : kBindings) {
    const int index = ImGui::GetKeyIndex(b.imgui);
    const bool first = ImGui::IsKeyPressed(index, false);
    if (!first && !ImGui::IsKeyPressed(index, true)) continue;
    const KeyPress press{b.key, io.KeyCtrl || io.KeySuper, io.KeyShift, !first};
    switch (timeline_command(press)) {
      case TimelineCommand::none:
        break;
      case TimelineCommand::play_pause:
        transport.toggle_playing();
        break;
      case TimelineCommand::step_back:
        transport.step(-1);
        break;
      case TimelineCommand::step_forward:
        transport.step(1);
        break;
      case TimelineCommand::jump_back:
        transport.step(-second);
        break;
      case TimelineCommand::jump_forward:
        transport.step(second);
        break;
      case TimelineCommand::first_frame:
        transport.seek(0);
        break;
      case TimelineCommand::last_frame:
        transport.seek(transport.frame_count() - 1);
        break;
      case TimelineCommand::undo:
        request.undo = true;
        break;
      case TimelineCommand::redo:
        request.redo = true;
        break;
    }
  }
  return request;
}

TimelineZoom kept_timeline_zoom() {
  const ZoomStorage kept = zoom_storage(ImGui::FindWindowByName("Timeline"));
  if (kept.storage == nullptr) return {};
  return {kept.storage->GetFloat(kept.zoom_id, 1.0f), kept.storage->GetFloat(kept.scroll_id, 0.0f)};
}

void keep_timeline_zoom(const TimelineZoom& zoom) {
  const ZoomStorage kept = zoom_storage(ImGui::FindWindowByName("Timeline"));
  if (kept.storage == nullptr) return;
  kept.storage->SetFloat(kept.zoom_id, std::clamp(zoom.zoom, 1.0f, kMaxTimelineZoom));
  kept.storage->SetFloat(kept.scroll_id, std::max(zoom.scroll, 0.0f));
}

TimelineRequest draw_timeline_panel(Transport& transport, const TimelineView& view,
                                    const Rect& rect, bool relayout) {
  place_next_panel(rect, relayout);
  TimelineRequest request;
  if (!ImGui::Begin("Timeline")) {
    ImGui::End();
    return request;
  }
  draw_transport_controls(transport, view.title);
  ImGui::Dummy(ImVec2(0.0f, 2.0f));
  const TimelineScale scale = draw_strip(transport, view);
  if (view.music != nullptr) draw_music_strip(view, scale, transport.fps());
  if (!view.message.empty()) {
    wrapped_text(kErrorColour, view.message);
  }
  if (view.is_dance) {
    edit_buttons(view, request);
    ImGui::SameLine();
    ImGui::TextDisabled("|");
    ImGui::SameLine();
    alternatives_list(view, request);
  } else if (view.dance_available) {
    if (ImGui::Button("Back to the dance")) request.show_dance = true;
    hover_tip("Play the composed dance again, with its edits, instead of this library clip.");
  } else {
    ImGui::TextDisabled(
        "The composed dance appears here once the analysis is ready; until then the clip "
        "picked in the library plays.");
  }
  ImGui::End();
  return request;
}

}  // namespace ks::ui
