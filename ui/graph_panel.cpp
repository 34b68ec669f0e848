#include "ui/graph_panel.h"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cinttypes>
#include <cstdio>
#include <initializer_list>
#include <string>

#include <imgui.h>

#include "ui/item_probe.h"
#include "ui/panel_placement.h"
#include "ui/widgets.h"

namespace ks::ui {
namespace {

// A slider over a double; returns true when it moved.
bool slider(const char* label, double& value, double lo, double hi, const char* tip) {
  float v = static_cast<float>(value);
  ImGui::SetNextItemWidth(-ImGui::GetFontSize() * 5.5f);
  const bool moved =
      ImGui::SliderFloat(label, &v, static_cast<float>(lo), static_cast<float>(hi), "%.3f");
  note_item(label);
  hover_tip(tip);
  if (moved) value = std::clamp(static_cast<double>(v), lo, hi);
  return moved;
}

struct MethodText {
  GraphMethod method;
  const char* label;
  const char* tip;
};

const std::array<MethodText, 3> kMethods{{
    {GraphMethod::mg, "Motion Graph (posture)",
     "Cut wherever two poses look alike, whatever their character: the classic motion graph."},
    {GraphMethod::lmamg, "LMA Motion Graph (style)",
     "Cut only where the poses look alike and the movement keeps its character (body, effort, "
     "shape and space after Laban), so the dance stays in one style."},
    {GraphMethod::lmamg27, "LMA MG* (style without Space)",
     "As the LMA Motion Graph, but without the Space component: how the dancer travels through "
     "the room does not count towards the style."},
}};

// Policy names offered, the composer first; parse_policy decides which of them this build knows,
// and GraphView::policy_problems which of them can run on this library now.
const std::array<const char*, kPolicyCount> kPolicyNames{
    {"compose", "highest", "random", "example", "global"}};

const char* policy_tip(PolicyKind kind) {
  if (kind == PolicyKind::highest) {
    return "Every three seconds or so, take the best-matching way on: the smoothest, most "
           "in-character cut the graph offers.";
  }
  if (kind == PolicyKind::random) {
    return "Every three seconds or so, take one of the good ways on at random, favouring cuts "
           "the dance has not used yet: more variety, and the same seed gives the same dance.";
  }
  if (kind == PolicyKind::compose) {
    return "Plan the cuts a few ahead: keep the character of the start (or the plan's targets), "
           "never replay what was just danced, cut where the poses and speeds match, and keep "
           "segments at least a second long.";
  }
  if (kind == PolicyKind::example) {
    return "Follow the clip picked below: at each cut go where the movement is most like that "
           "clip's at the same moment.";
  }
  if (kind == PolicyKind::global) {
    return "Look at the whole dance at once and keep it as close as possible to the character of "
           "its start (or of the clip picked below) from beginning to end.";
  }
  return "A way of choosing the cuts of the dance.";
}

std::string percent(double fraction) {
  char text[16];
  std::snprintf(text, sizeof text, "%.1f %%", 100.0 * fraction);
  return text;
}

void stats_row(const char* name, const char* tip, const std::string& mg, const std::string& lma) {
  ImGui::TableNextRow();
  ImGui::TableSetColumnIndex(0);
  ImGui::TextUnformatted(name);
  hover_tip(tip);
  ImGui::TableSetColumnIndex(1);
  ImGui::TextUnformatted(mg.c_str());
  ImGui::TableSetColumnIndex(2);
  ImGui::TextUnformatted(lma.c_str());
}

constexpr const char* kMgColumnTip =
    "MG, the Motion Graph: cuts wherever two poses look alike, whatever their character.";
constexpr const char* kLmaColumnTip =
    "LMA MG, the LMA Motion Graph: cuts only where the poses look alike and the movement keeps "
    "its character (body, effort, shape and space after Laban).";
constexpr const char* kLmaStarColumnTip =
    "LMA MG*, the LMA Motion Graph without Space: as LMA MG, but how the dancer travels "
    "through the room does not count towards the style.";

// The table's header row, each column name with its explanation on hover.
void header_row_with_tips(std::initializer_list<const char*> tips) {
  ImGui::TableNextRow(ImGuiTableRowFlags_Headers);
  int column = 0;
  for (const char* tip : tips) {
    if (!ImGui::TableSetColumnIndex(column)) continue;
    ImGui::TableHeader(ImGui::TableGetColumnName(column));
    if (*tip != '\0') hover_tip(tip);
    ++column;
  }
}

std::string count(int64_t n) {
  return std::to_string(n);
}

void stats_table(const GraphView& view, GraphMethod lma_method) {
  if (view.mg == nullptr) return;
  const GraphStats& mg = *view.mg;
  // Without the LMA graph (every style weight at 0 while the Motion Graph is walked) its
  // column shows dashes.
  const GraphStats none;
  const GraphStats& lma = view.lma != nullptr ? *view.lma : none;
  const bool has_lma = view.lma != nullptr;
  const auto lma_count = [&](int64_t n) { return has_lma ? count(n) : std::string("-"); };
  const ImGuiTableFlags flags =
      ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingStretchProp;
  if (!ImGui::BeginTable("graph stats", 3, flags)) return;
  ImGui::TableSetupColumn("", ImGuiTableColumnFlags_WidthStretch, 1.6f);
  ImGui::TableSetupColumn("MG", ImGuiTableColumnFlags_WidthStretch, 1.0f);
  ImGui::TableSetupColumn(lma_method == GraphMethod::lmamg27 ? "LMA MG*" : "LMA MG",
                          ImGuiTableColumnFlags_WidthStretch, 1.0f);
  header_row_with_tips(
      {"", kMgColumnTip, lma_method == GraphMethod::lmamg27 ? kLmaStarColumnTip : kLmaColumnTip});
  stats_row("Cuts kept",
            "Places where the dance can cut from one moment to another, after leaving out those "
            "that would lead into a dead end.",
            count(mg.transitions_kept), lma_count(lma.transitions_kept));
  stats_row("Cuts passing", "Places that pass the thresholds, before dead ends are removed.",
            count(mg.passing), lma_count(lma.passing));
  stats_row("Dead-end cuts",
            "Cuts that pass the thresholds but lead where the dance could never "
            "get out again, so they are left out.",
            count(mg.transitions_removed), lma_count(lma.transitions_removed));
  stats_row("Frames usable",
            "How much of the library the dance can reach and leave again: the share of all "
            "frames (with a full movement window) that stay in the graph.",
            percent(mg.coverage), has_lma ? percent(lma.coverage) : std::string("-"));
  stats_row("Frames kept", "Frames in the graph's largest connected part.", count(mg.frames_kept),
            lma_count(lma.frames_kept));
  ImGui::EndTable();
}

constexpr const char* kPostureTip =
    "The posture threshold: how alike two poses must be for the dance to cut between them. "
    "Higher means smoother, less visible cuts, but fewer of them.";
constexpr const char* kStyleTip =
    "The style threshold: how alike the character of the two movements must be (the LMA "
    "graphs only). Higher keeps the dance in one mood and quality.";

constexpr const char* kScaleTip =
    "What a posture of 1 and 0 mean. Paper: 0 is the most different pair of poses in the whole "
    "library (as in the published method and its evaluation), so one odd pose squeezes every "
    "cut near 1. Robust: 0 is where the 95 % most alike cuts end, so the slider spreads over "
    "the cuts that matter. The cuts are ranked the same either way.";

// Which normalisation of P the Posture slider is stated in; returns true when it changed.
bool posture_scale_combo(GraphParams& p) {
  struct ScaleText {
    PostureNormalisation normalisation;
    const char* label;
  };
  const ScaleText scales[] = {
      {PostureNormalisation::paper, "paper (largest distance)"},
      {PostureNormalisation::robust, "robust (95th percentile)"},
  };
  bool changed = false;
  const ScaleText* current = &scales[0];
  for (const ScaleText& s : scales) {
    if (s.normalisation == p.posture_norm) current = &s;
  }
  ImGui::SetNextItemWidth(-ImGui::GetFontSize() * 5.5f);
  if (ImGui::BeginCombo("Scale", current->label)) {
    for (const ScaleText& s : scales) {
      if (ImGui::Selectable(s.label, s.normalisation == p.posture_norm) &&
          s.normalisation != p.posture_norm) {
        p.posture_norm = s.normalisation;
        changed = true;
      }
      hover_tip(kScaleTip);
    }
    ImGui::EndCombo();
  }
  note_item("Posture scale");
  hover_tip(kScaleTip);
  return changed;
}

// The two thresholds: how alike poses, and (for the LMA graphs) movements, must be to cut; the
// posture's histogram and scale under its slider.
bool threshold_sliders(GraphParams& p, const GraphView& view) {
  ImGui::TextDisabled("Where may the dance cut?");
  const double lo = view.posture_histogram != nullptr ? view.posture_histogram->lo
                                                      : std::clamp(view.posture_floor, 0.0, 1.0);
  bool moved = slider("Posture", p.t_mg, lo, 1.0, kPostureTip);
  if (view.posture_histogram != nullptr) draw_posture_histogram(*view.posture_histogram, p.t_mg);
  moved |= posture_scale_combo(p);
  moved |= slider("Style", p.t_lma, 0.0, 1.0, kStyleTip);
  return moved;
}

// The weights of the four LMA components in the style distance, one slider each.
struct WeightText {
  const char* label;
  StyleComponent component;
  const char* tip;
};

const std::array<WeightText, 4> kWeights{{
    {"Body", StyleComponent::body,
     "How much the use of the body counts: which parts move, how far the limbs are from each "
     "other and from the centre."},
    {"Effort", StyleComponent::effort,
     "How much the dynamics count: speed, acceleration and sharpness of the movement (Laban's "
     "Effort: weight, time, flow)."},
    {"Shape", StyleComponent::shape,
     "How much the body's form counts: growing and shrinking, rising and sinking, opening and "
     "closing."},
    {"Space", StyleComponent::space,
     "How much the path through the room counts: how far and how directly the dancer travels."},
}};

bool style_weight_sliders(GraphParams& p) {
  ImGui::TextDisabled("What counts in the style?");
  bool moved = false;
  for (const WeightText& w : kWeights)
    moved |= slider(w.label, p.weights[w.component], 0.0, 1.0, w.tip);
  return moved;
}

// The graph the dance walks; returns true when another one was picked.
bool method_combo(GraphParams& p) {
  bool changed = false;
  const MethodText* current = &kMethods[0];
  for (const MethodText& m : kMethods) {
    if (m.method == p.method) current = &m;
  }
  ImGui::SetNextItemWidth(-ImGui::GetFontSize() * 5.5f);
  if (ImGui::BeginCombo("Graph", current->label)) {
    for (const MethodText& m : kMethods) {
      if (ImGui::Selectable(m.label, m.method == p.method) && m.method != p.method) {
        p.method = m.method;
        changed = true;
      }
      hover_tip(m.tip);
    }
    ImGui::EndCombo();
  }
  hover_tip(current->tip);
  return changed;
}

// Why there are no graphs yet, or how long they took and how they compare.
void graph_status(const GraphView& view, GraphMethod walked) {
  if (view.message != nullptr && !view.message->empty()) {
    wrapped_text(kErrorColour, *view.message);
  } else if (!view.ready) {
    ImGui::TextWrapped("The graphs are built once the analysis is ready.");
  } else {
    if (view.rebuild_ms != nullptr) ImGui::Text("Rebuilt in %.1f ms", *view.rebuild_ms);
    hover_tip(
        "How long the last change took to rebuild both graphs: the Motion Graph and the LMA "
        "graph it is compared with.");
    stats_table(view, compared_lma_method(walked));
    if (!view.lma_note.empty()) {
      ImGui::TextDisabled("No LMA column: %s", view.lma_note.c_str());
      hover_tip(
          "The posture-only Motion Graph does not read the style weights, so it is built and "
          "can generate; the LMA graph it is compared with needs some weight.");
    }
    if (view.mixed_skeleton_cuts > 0) {
      ImGui::TextDisabled("%lld cuts across skeletons left out",
                          static_cast<long long>(view.mixed_skeleton_cuts));
      hover_tip(
          "Some clips were recorded with another skeleton; a dance cannot flow from one "
          "skeleton into another, so those cuts are not offered.");
    }
  }
}

// Why `kind` cannot run (GraphView::policy_problems), or empty.
std::string policy_problem(const GraphView& view, PolicyKind kind) {
  const auto k = static_cast<size_t>(kind);
  return k < view.policy_problems.size() ? view.policy_problems[k] : std::string();
}

// The rule that picks the cuts; rules that cannot run now are shown disabled, saying why. The
// example rule can be picked while it lacks its clip: the clip combo below then asks for one.
void policy_combo(GraphSettings& s, const GraphView& view) {
  ImGui::SetNextItemWidth(-ImGui::GetFontSize() * 5.5f);
  if (ImGui::BeginCombo("Rule", policy_name(s.policy))) {
    for (const char* name : kPolicyNames) {
      const Result<PolicyKind> kind = parse_policy(name);
      if (!kind) continue;
      const std::string problem = policy_problem(view, *kind);
      const bool usable = problem.empty() || (*kind == PolicyKind::example && s.example_clip < 0 &&
                                              !view.clip_names.empty());
      if (ImGui::Selectable(name, *kind == s.policy, usable ? 0 : ImGuiSelectableFlags_Disabled)) {
        s.policy = *kind;
      }
      note_item((std::string("rule.") + name).c_str());
      if (usable) {
        hover_tip(policy_tip(*kind));
      } else if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
        ImGui::SetTooltip("This rule cannot run now: %s.", problem.c_str());
      }
    }
    ImGui::EndCombo();
  }
  note_item("Rule");
  hover_tip(policy_tip(s.policy));
}

// The library clip example follows (and global, when one is picked).
void example_combo(GraphSettings& s, const GraphView& view) {
  if (s.policy != PolicyKind::example && s.policy != PolicyKind::global) return;
  const bool known =
      s.example_clip >= 0 && static_cast<size_t>(s.example_clip) < view.clip_names.size();
  const char* none = s.policy == PolicyKind::example ? "(pick a clip)" : "(the start's own)";
  ImGui::SetNextItemWidth(-ImGui::GetFontSize() * 5.5f);
  if (ImGui::BeginCombo(
          "Follows", known ? view.clip_names[static_cast<size_t>(s.example_clip)].c_str() : none)) {
    if (s.policy == PolicyKind::global && ImGui::Selectable(none, s.example_clip < 0)) {
      s.example_clip = -1;
    }
    for (size_t k = 0; k < view.clip_names.size(); ++k) {
      if (ImGui::Selectable(view.clip_names[k].c_str(), static_cast<int>(k) == s.example_clip)) {
        s.example_clip = static_cast<int>(k);
      }
    }
    ImGui::EndCombo();
  }
  note_item("Follows");
  hover_tip("The library clip whose character the dance follows, moment by moment.");
}

// The number of cuts, the seed and Generate; returns true when Generate was pressed.
bool dance_controls(GraphSettings& s, const GraphView& view) {
  ImGui::SetNextItemWidth(-ImGui::GetFontSize() * 5.5f);
  ImGui::SliderInt("Cuts", &s.transitions, 1, 60);
  note_item("Cuts");
  s.transitions = std::clamp(s.transitions, 1, 200);
  hover_tip("How many cuts the generated dance has; about three seconds are danced between two.");
  int seed = static_cast<int>(std::min<uint64_t>(s.seed, 1u << 30));
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6.5f);
  if (ImGui::InputInt("Seed", &seed)) s.seed = static_cast<uint64_t>(std::max(seed, 0));
  hover_tip("The same seed always gives the same dance; change it for another one.");
  ImGui::SameLine();
  const bool can_generate = view.ready && view.cannot_generate.empty();
  ImGui::BeginDisabled(!can_generate);
  const bool generate = ImGui::Button("Generate", ImVec2(-FLT_MIN, 0.0f));
  ImGui::EndDisabled();
  note_item("Generate");
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
    ImGui::SetTooltip("%s", !view.cannot_generate.empty()
                                ? "Generate is off: the settings above cannot make a dance."
                                : "Compose a new dance from the library with these settings. The "
                                  "dance on the timeline is replaced (Ctrl+Z brings it back).");
  }
  if (!view.cannot_generate.empty()) {
    wrapped_text(kErrorColour, "Cannot generate: " + view.cannot_generate + ".");
  }
  if (view.keep_dance != nullptr) {
    ImGui::Checkbox("Keep dance", view.keep_dance);
    note_item("Keep dance");
    hover_tip(
        "On: moving a slider leaves the dance as it is. Off: the dance from the playhead on "
        "is composed again with the new settings, the part already danced kept.");
    if (view.composing) {
      ImGui::SameLine();
      ImGui::TextDisabled("composing...");
    }
  }
  if (!view.made_with.empty()) ImGui::TextWrapped("%s", view.made_with.c_str());
  return generate && can_generate;
}

}  // namespace

std::vector<const char*> graph_panel_tips() {
  std::vector<const char*> tips = {kPostureTip,  kScaleTip,     kStyleTip,
                                   kMgColumnTip, kLmaColumnTip, kLmaStarColumnTip};
  for (const MethodText& m : kMethods) tips.push_back(m.tip);
  for (const WeightText& w : kWeights) tips.push_back(w.tip);
  return tips;
}

GraphMethod compared_lma_method(GraphMethod walked) {
  return walked == GraphMethod::lmamg27 ? GraphMethod::lmamg27 : GraphMethod::lmamg;
}

GraphRequest draw_graph_panel(GraphSettings& s, const GraphView& view, const Rect& rect,
                              bool relayout) {
  place_next_panel(rect, relayout);
  GraphRequest request;
  if (!ImGui::Begin("Graph")) {
    ImGui::End();
    return request;
  }
  GraphParams& p = s.params;
  request.rebuild = threshold_sliders(p, view);
  request.rebuild |= method_combo(p);
  // Generate comes before the style weights and the counts, so that it stays on screen in the
  // smallest supported window (ui/panel_arrangement.h).
  ImGui::Separator();
  ImGui::TextDisabled("How is the dance chosen?");
  policy_combo(s, view);
  example_combo(s, view);
  const bool generate = dance_controls(s, view);
  ImGui::Separator();
  request.rebuild |= style_weight_sliders(p);
  // The graphs follow the sliders in the same frame, so the counts below are current; Generate
  // is acted on after the panel, with the settings as they are then.
  if (request.rebuild && view.rebuild) view.rebuild();
  ImGui::Separator();
  graph_status(view, p.method);
  request.generate = generate;
  ImGui::End();
  return request;
}

}  // namespace ks::ui
