#include "ui/plan_panel.h"

#include <algorithm>
#include <array>
#include <cfloat>
#include <string>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "ui/item_probe.h"
#include "ui/panel_placement.h"
#include "ui/widgets.h"

namespace ks::ui {
namespace {

// Rules a plan may set, in the order the graph panel offers them; index 0 leaves it to the panel.
const std::array<const char*, 6> kPlanRules{
    {"(the Graph panel's)", "compose", "highest", "random", "example", "global"}};

// A combo over the library's clips; true when `name` changed.
bool clip_combo(const char* label, std::string& name, std::span<const std::string> clips) {
  bool changed = false;
  if (ImGui::BeginCombo(label, name.empty() ? "(pick a clip)" : name.c_str())) {
    for (const std::string& clip : clips) {
      if (ImGui::Selectable(clip.c_str(), clip == name)) {
        name = clip;
        changed = true;
      }
    }
    ImGui::EndCombo();
  }
  return changed;
}

// The first clip's name, or empty.
std::string first_clip(std::span<const std::string> clips) {
  return clips.empty() ? std::string() : clips.front();
}

// The plan file's path and its Open and Save buttons.
void file_row(PlanPanelState& state, PlanPanelRequest& request) {
  ImGui::SetNextItemWidth(-ImGui::GetFontSize() * 8.0f);
  ImGui::InputTextWithHint("##plan_file", "plan.json", &state.file);
  note_item("plan.File");
  hover_tip("The plan file to open or save: the same format as kinesphere-cli synth --plan.");
  ImGui::SameLine();
  ImGui::BeginDisabled(state.file.empty());
  request.open = ImGui::Button("Open");
  note_item("plan.Open");
  ImGui::SameLine();
  request.save = ImGui::Button("Save");
  note_item("plan.Save");
  ImGui::EndDisabled();
}

// How long the dance is: the Graph panel's cuts (the plan leaves it open), seconds or cuts.
void length_row(PlanSpec& spec) {
  const int mode = spec.seconds ? 1 : spec.transitions ? 2 : 0;
  if (ImGui::RadioButton("Graph panel's cuts", mode == 0)) {
    spec.seconds.reset();
    spec.transitions.reset();
  }
  ImGui::SameLine();
  if (ImGui::RadioButton("Seconds", mode == 1) && mode != 1) {
    spec.seconds = 60.0;
    spec.transitions.reset();
  }
  ImGui::SameLine();
  if (ImGui::RadioButton("Cuts", mode == 2) && mode != 2) {
    spec.transitions = 12;
    spec.seconds.reset();
  }
  note_item("plan.Length");
  hover_tip(
      "How long the dance is: as many cuts as the Graph panel says, a number of seconds, "
      "or a number of cuts.");
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6.0f);
  if (spec.seconds) {
    ImGui::InputDouble("seconds##length", &*spec.seconds, 10.0, 60.0, "%.0f");
    spec.seconds = std::clamp(*spec.seconds, 1.0, 24.0 * 3600.0);
  } else if (spec.transitions) {
    ImGui::InputInt("cuts##length", &*spec.transitions);
    spec.transitions = std::clamp(*spec.transitions, 0, 200);
  }
}

// Where the dance starts: a clip and, optionally, a frame of it; "Here" takes the playhead's.
void start_row(PlanSpec& spec, const PlanPanelView& view) {
  bool fixed = spec.start.has_value();
  if (ImGui::Checkbox("Start in", &fixed)) {
    if (fixed) spec.start = PlanStartSpec{first_clip(view.clip_names), std::nullopt};
    if (!fixed) spec.start.reset();
  }
  hover_tip("Start the dance in this clip (at this frame, or where the rule likes).");
  if (!spec.start) return;
  ImGui::SameLine();
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 9.0f);
  clip_combo("##start_clip", spec.start->clip, view.clip_names);
  ImGui::SameLine();
  int frame = spec.start->frame.value_or(-1);
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 5.0f);
  if (ImGui::InputInt("frame", &frame, 0)) {
    spec.start->frame = frame >= 0 ? std::optional<int32_t>(frame) : std::nullopt;
  }
  hover_tip("The clip's frame to start on (30 per second); -1 lets the rule pick one.");
  ImGui::SameLine();
  ImGui::BeginDisabled(view.playhead_clip < 0);
  if (ImGui::Button("Here")) {
    spec.start->clip = view.clip_names[static_cast<size_t>(view.playhead_clip)];
    spec.start->frame = view.playhead_frame;
  }
  ImGui::EndDisabled();
  hover_tip("Start where the playhead is in the dance now.");
}

// One schedule entry: its kind and source, its seconds, and a button that removes it; false
// when it was removed.
bool target_row(PlanTargetSpec& t, int k, const PlanPanelView& view) {
  ImGui::PushID(k);
  const char* kinds[] = {"clip", "example", "own"};
  int kind = static_cast<int>(t.kind);
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 5.0f);
  if (ImGui::Combo("##kind", &kind, kinds, 3)) {
    t.kind = static_cast<PlanTargetKind>(kind);
    t.source = t.kind == PlanTargetKind::clip ? first_clip(view.clip_names) : std::string();
  }
  ImGui::SameLine();
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 10.0f);
  if (t.kind == PlanTargetKind::clip) clip_combo("##target", t.source, view.clip_names);
  if (t.kind == PlanTargetKind::example)
    ImGui::InputTextWithHint("##target", "take.bvh", &t.source);
  if (t.kind == PlanTargetKind::own) ImGui::TextDisabled("the start's own style");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 5.0f);
  ImGui::InputDouble("s##seconds", &t.seconds, 0.0, 0.0, "%.0f");
  t.seconds = std::max(t.seconds, 1.0);
  ImGui::SameLine();
  const bool keep = !ImGui::SmallButton("x");
  hover_tip("Remove this target.");
  ImGui::PopID();
  return keep;
}

// The style schedule: targets in dance order, each held for its seconds.
void schedule_rows(PlanSpec& spec, const PlanPanelView& view) {
  ImGui::TextDisabled("Style schedule (in order; the last one holds to the end)");
  for (size_t k = 0; k < spec.schedule.size();) {
    if (target_row(spec.schedule[k], static_cast<int>(k), view)) {
      ++k;
    } else {
      spec.schedule.erase(spec.schedule.begin() + static_cast<std::ptrdiff_t>(k));
    }
  }
  ImGui::BeginDisabled(view.clip_names.empty());
  if (ImGui::Button("Add target")) {
    const std::string clip = view.playhead_clip >= 0
                                 ? view.clip_names[static_cast<size_t>(view.playhead_clip)]
                                 : first_clip(view.clip_names);
    spec.schedule.push_back({PlanTargetKind::clip, clip, 30.0});
  }
  ImGui::EndDisabled();
  note_item("plan.Add target");
  hover_tip(
      "Add a style to reach: the character of a library clip (the one the playhead is "
      "in), held for 30 seconds.");
}

// The clips the dance may play, as check boxes, and the passages it must keep.
void clip_rows(PlanSpec& spec, const PlanPanelView& view) {
  if (ImGui::TreeNode("Clips it may play")) {
    for (const std::string& name : view.clip_names) {
      bool played = !clip_excluded(spec, name);
      if (ImGui::Checkbox(name.c_str(), &played)) set_clip_excluded(spec, name, !played);
    }
    for (const std::string& glob : spec.include) ImGui::TextDisabled("only: %s", glob.c_str());
    ImGui::TreePop();
  }
  for (size_t k = 0; k < spec.must.size();) {
    const PlanMustSpec& m = spec.must[k];
    ImGui::PushID(static_cast<int>(k));
    if (m.frames) {
      ImGui::Text("Keep %s, frames %d to %d", m.clip.c_str(), m.frames->from, m.frames->to);
    } else {
      ImGui::Text("Play %s", m.clip.c_str());
    }
    ImGui::SameLine();
    const bool remove = ImGui::SmallButton("x");
    ImGui::PopID();
    if (remove) {
      spec.must.erase(spec.must.begin() + static_cast<std::ptrdiff_t>(k));
    } else {
      ++k;
    }
  }
  ImGui::BeginDisabled(view.segment_clip < 0);
  if (ImGui::Button("Keep this")) {
    spec.must.push_back({view.clip_names[static_cast<size_t>(view.segment_clip)],
                         PlanFrames{view.segment_first, view.segment_last}});
  }
  ImGui::EndDisabled();
  note_item("plan.Keep this");
  hover_tip("Keep the passage the playhead is in: every dance with this plan plays it whole.");
}

// Blend, seed and rule: each set by the plan when ticked, else the program's own.
void settings_rows(PlanSpec& spec) {
  bool blend = spec.blend.has_value();
  if (ImGui::Checkbox("Blend", &blend)) spec.blend = blend ? std::optional<int>(10) : std::nullopt;
  if (spec.blend) {
    ImGui::SameLine();
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8.0f);
    ImGui::SliderInt("frames##blend", &*spec.blend, 1, 60);
  }
  hover_tip("How many frames each cut blends over (1 is a plain cut).");
  bool seeded = spec.seed.has_value();
  if (ImGui::Checkbox("Seed", &seeded))
    spec.seed = seeded ? std::optional<uint64_t>(1) : std::nullopt;
  if (spec.seed) {
    ImGui::SameLine();
    int seed = static_cast<int>(std::min<uint64_t>(*spec.seed, 1u << 30));
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6.5f);
    if (ImGui::InputInt("##plan_seed", &seed)) spec.seed = static_cast<uint64_t>(std::max(seed, 0));
  }
  int rule = 0;
  for (size_t k = 1; k < kPlanRules.size(); ++k) {
    if (spec.policy && parse_policy(kPlanRules[k]).ok() &&
        *parse_policy(kPlanRules[k]) == *spec.policy) {
      rule = static_cast<int>(k);
    }
  }
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 9.0f);
  if (ImGui::Combo("Rule##plan", &rule, kPlanRules.data(), static_cast<int>(kPlanRules.size()))) {
    spec.policy =
        rule == 0 ? std::nullopt : std::optional<PolicyKind>(*parse_policy(kPlanRules[rule]));
  }
  hover_tip(
      "The rule that composes with this plan; only compose follows the style schedule and "
      "the kept passages, the others keep to the clips it allows.");
}

}  // namespace

bool clip_excluded(const PlanSpec& spec, const std::string& name) {
  return std::find(spec.exclude.begin(), spec.exclude.end(), name) != spec.exclude.end();
}

void set_clip_excluded(PlanSpec& spec, const std::string& name, bool excluded) {
  std::erase(spec.exclude, name);
  if (excluded) spec.exclude.push_back(name);
}

PlanPanelRequest draw_plan_panel(PlanPanelState& state, const PlanPanelView& view, const Rect& rect,
                                 bool relayout) {
  place_next_panel(rect, relayout);
  ImGui::SetNextWindowCollapsed(state.folded_at_start, ImGuiCond_FirstUseEver);
  PlanPanelRequest request;
  const bool open = ImGui::Begin("Plan");
  note_item("plan.Window");
  if (!open) {
    ImGui::End();
    return request;
  }
  file_row(state, request);
  ImGui::Separator();
  length_row(state.spec);
  start_row(state.spec, view);
  schedule_rows(state.spec, view);
  clip_rows(state.spec, view);
  settings_rows(state.spec);
  ImGui::Separator();
  ImGui::BeginDisabled(view.clip_names.empty());
  request.compose = ImGui::Button("Compose with this plan");
  ImGui::EndDisabled();
  note_item("plan.Compose");
  hover_tip("Compose a new dance that follows this plan (Ctrl+Z brings the old one back).");
  ImGui::SameLine();
  ImGui::BeginDisabled(!view.followed);
  request.stop = ImGui::Button("Stop following");
  ImGui::EndDisabled();
  if (view.followed) ImGui::TextDisabled("The dance follows this plan.");
  if (!view.message.empty()) wrapped_text(kErrorColour, view.message);
  ImGui::End();
  return request;
}

}  // namespace ks::ui
