#include "ui/evaluation_panel.h"

#include <algorithm>
#include <array>
#include <cstdio>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "ui/panel_placement.h"
#include "ui/plain_words.h"
#include "ui/widgets.h"

namespace ks::ui {
namespace {

const ImVec4 kPaperColour(0.65f, 0.65f, 0.70f, 1.0f);
constexpr const char* kMethodNames[3] = {"MG", "LMA MG", "LMA MG*"};

// What each column of the results is, shown on its header.
constexpr std::array<const char*, 5> kColumnTips{{
    "",
    "MG, the Motion Graph: cuts wherever two poses look alike.",
    "LMA MG, the LMA Motion Graph: cuts only where the poses look alike and the movement keeps "
    "its character (body, effort, shape and space after Laban).",
    "LMA MG*: the LMA Motion Graph without Space, so how the dancer travels through the room "
    "does not count towards the style (the paper's ablation).",
    "Paper: the figures the paper behind Kinesphere's method reports for its own data set (MG / "
    "LMA MG), to compare with; they are not computed here.",
}};

// The names of the result rows, each said once.
constexpr std::array<const char*, 5> kRowNames{{"Cost of a cut", "Cuts within a style",
                                                "Links within a style", "Links in the graph",
                                                "Style drift"}};

// The table's header row, each column name with its explanation on hover.
void header_row() {
  ImGui::TableNextRow(ImGuiTableRowFlags_Headers);
  for (int column = 0; column < static_cast<int>(kColumnTips.size()); ++column) {
    if (!ImGui::TableSetColumnIndex(column)) continue;
    ImGui::TableHeader(ImGui::TableGetColumnName(column));
    if (*kColumnTips[static_cast<size_t>(column)] != '\0') {
      hover_tip(kColumnTips[static_cast<size_t>(column)]);
    }
  }
}

// One row of the results table: a name with its tooltip, a cell per method, the paper's value.
template <typename Cell>
void result_row(const char* name, const char* tooltip, const EvaluationFigures& f,
                const char* paper, Cell cell) {
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  ImGui::TextUnformatted(name);
  hover_tip(tooltip);
  for (int m = 0; m < 3; ++m) {
    ImGui::TableNextColumn();
    if (m < f.method_count) {
      cell(f.methods[static_cast<size_t>(m)]);
    } else {
      ImGui::TextDisabled("-");
      hover_tip(
          "LMA MG* leaves out SPACE; with only SPACE weighted it has nothing left to compare.");
    }
  }
  ImGui::TableNextColumn();
  ImGui::TextColored(kPaperColour, "%s", paper);
}

void results_table(const EvaluationFigures& f) {
  const ImGuiTableFlags flags =
      ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingFixedFit;
  if (!ImGui::BeginTable("results", 5, flags)) return;
  ImGui::TableSetupColumn("", ImGuiTableColumnFlags_WidthStretch);
  for (const char* name : kMethodNames) ImGui::TableSetupColumn(name);
  ImGui::TableSetupColumn("Paper");
  header_row();
  result_row(kRowNames[0],
             "How far apart, in style, the two clips of a cut are, averaged over the cuts the "
             "dances take (0: always the same style; with the 0/1 distances, the share of cuts "
             "that change style). Lower keeps the dance in character. In brackets: how much it "
             "varies from one run to the next.",
             f, "0.35 / 0.24 / 0.26",
             [](const MethodFigures& m) { ImGui::Text("%.3f (%.3f)", m.cost, m.cost_sd); });
  result_row(kRowNames[1],
             "How often a cut lands in a clip of the same style, over the cuts the dances take.", f,
             "-", [](const MethodFigures& m) { ImGui::Text("%.1f %%", 100 * m.same_label_share); });
  result_row(kRowNames[2],
             "Of all the links the graph offers between two different clips, how many join two "
             "clips of the same style: what any dance made from the graph can choose from.",
             f, "14 / 31 %",
             [](const MethodFigures& m) { ImGui::Text("%.1f %%", 100 * m.edge_same_label_share); });
  result_row(kRowNames[3], "How many transitions the graph keeps: the choices a dance has.", f,
             "3544 / 579",
             [](const MethodFigures& m) { ImGui::Text("%lld", static_cast<long long>(m.edges)); });
  result_row(kRowNames[4],
             "How far, in feel, the dance wanders from the way it started (0: it stays the same; "
             "1: as far as it gets). Needs no labels.",
             f, "-", [](const MethodFigures& m) { ImGui::Text("%.3f", m.drift); });
  ImGui::EndTable();
  ImGui::TextColored(kPaperColour,
                     "Paper: emotion distances (costs compare by order only), links of one clip.");
}

void per_label_table(const EvaluationFigures& f) {
  if (!ImGui::CollapsingHeader("Links within each style")) return;
  hover_tip(
      "For the clips of each style: how many of the graph's links to other clips stay in that "
      "style. Chance is what random links would give.");
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV |
                                ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_ScrollY;
  const float height = ImGui::GetTextLineHeightWithSpacing() *
                       std::min<float>(12.0f, static_cast<float>(f.label_names.size()) + 1.5f);
  if (!ImGui::BeginTable("per_label", 6, flags, ImVec2(0.0f, height))) return;
  ImGui::TableSetupScrollFreeze(0, 1);
  ImGui::TableSetupColumn("Style", ImGuiTableColumnFlags_WidthStretch);
  ImGui::TableSetupColumn("Clips");
  for (const char* name : kMethodNames) ImGui::TableSetupColumn(name);
  ImGui::TableSetupColumn("Chance");
  ImGui::TableHeadersRow();
  for (size_t l = 0; l < f.label_names.size(); ++l) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(f.label_names[l].c_str());
    ImGui::TableNextColumn();
    ImGui::Text("%d", l < f.label_clips.size() ? f.label_clips[l] : 0);
    for (int m = 0; m < 3; ++m) {
      ImGui::TableNextColumn();
      const MethodFigures& mf = f.methods[static_cast<size_t>(m)];
      if (m < f.method_count && l < mf.label_edge_share.size()) {
        ImGui::Text("%.1f %%", 100 * mf.label_edge_share[l]);
        if (ImGui::IsItemHovered()) {
          ImGui::SetTooltip("%lld links leave clips of this style",
                            static_cast<long long>(mf.label_edges[l]));
        }
      } else {
        ImGui::TextDisabled("-");
      }
    }
    ImGui::TableNextColumn();
    ImGui::Text("%.1f %%", l < f.label_chance.size() ? 100 * f.label_chance[l] : 0.0);
  }
  ImGui::EndTable();
}

// What the label rule left over: clips without a label, rows naming no clip, unused distances.
void label_notes(const EvaluationFigures& f) {
  if (f.unlabelled.empty() && f.unmatched_entries.empty() && f.unused_distance_labels.empty()) {
    return;
  }
  if (!ImGui::TreeNode("Label notes")) return;
  if (!f.unlabelled.empty()) {
    ImGui::Text("%d clip%s without a label (left out):", static_cast<int>(f.unlabelled.size()),
                f.unlabelled.size() == 1 ? "" : "s");
    for (const std::string& s : f.unlabelled) ImGui::BulletText("%s", s.c_str());
  }
  if (!f.unmatched_entries.empty()) {
    ImGui::Text("Label rows naming no clip:");
    for (const std::string& s : f.unmatched_entries) ImGui::BulletText("%s", s.c_str());
  }
  if (!f.unused_distance_labels.empty()) {
    ImGui::Text("Distance labels no clip has:");
    for (const std::string& s : f.unused_distance_labels) ImGui::BulletText("%s", s.c_str());
  }
  ImGui::TreePop();
}

void figures_section(const EvaluationFigures& f, bool stale) {
  if (stale) ImGui::TextDisabled("The last results, from before the current run:");
  ImGui::Text("%d run%s of %d cuts per graph; distances %s.", f.runs, f.runs == 1 ? "" : "s",
              f.transitions, f.distances.c_str());
  results_table(f);
  ImGui::Text("Chance of a cut within a style: %.1f %%", 100 * f.chance);
  hover_tip(
      "What cuts between randomly chosen clips would give, from how many clips each style has.");
  ImGui::Text("Links the LMA threshold removes: %.1f %% (paper 83.7 %%)", 100 * f.edge_reduction);
  hover_tip(
      "Of the Motion Graph's links, how many the LMA graph drops because the two moments do not "
      "feel alike, at the same pose threshold.");
  per_label_table(f);
  label_notes(f);
}

// Ends with the clips too short to analyse, when there are some.
std::string short_clips_note(const EvaluationView& view) {
  const int left_out = view.loaded_clips - view.clip_count;
  if (left_out <= 0) return "";
  return " (" + count_of(left_out, "more clip") + " too short to analyse)";
}

// The label rule, the button that fills in the dataset-1 rule, and what the rule as typed gives.
void label_rule_inputs(EvaluationSettings& settings, const EvaluationView& view,
                       EvaluationAction& action) {
  ImGui::SetNextItemWidth(-ImGui::GetFontSize() * 6.0f);
  if (ImGui::InputTextWithHint("Labels", "regex:", &settings.label_rule)) {
    action.labels_changed = true;
  }
  hover_tip(
      "How each clip's style is found: regex:PATTERN, whose first group in brackets is taken "
      "from the file name, or the path of a CSV file with rows file,label.");
  if (ImGui::SmallButton("Use file names like dataset-1_<action>_<style>_<take>")) {
    settings.label_rule = kDatasetOneLabelRule;
    action.labels_changed = true;
  }
  hover_tip("The Bandai-Namco dataset-1 names: the style is the third part of the file name.");
  if (!view.rule_message.empty()) {
    wrapped_text(kErrorColour, view.rule_message);
  } else if (view.labelled_clips >= 0) {
    ImGui::TextDisabled("%s", labelled_text(view).c_str());
    if (view.loaded_clips > view.clip_count) {
      hover_tip(
          "Counted over the analysed clips, which the evaluation uses: clips shorter than one "
          "movement window (35 frames) are left out of the analysis.");
    }
  }
}

// The label distances, and how many runs of how many cuts each graph makes.
void run_inputs(EvaluationSettings& settings) {
  ImGui::SetNextItemWidth(-ImGui::GetFontSize() * 6.0f);
  ImGui::InputTextWithHint("Distances", "0 same style, 1 different", &settings.distances_path);
  hover_tip(
      "Optional: a CSV table of how far apart two styles are (e.g. the paper's emotion table, "
      "assets/emotion_distances.csv). Without it every change of style costs 1.");
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 7.0f);
  if (ImGui::InputInt("Runs", &settings.runs)) settings.runs = std::clamp(settings.runs, 1, 1000);
  hover_tip("How many dances each graph makes; more runs give steadier numbers.");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8.0f);
  if (ImGui::InputInt("Cuts", &settings.transitions, 100, 1000)) {
    settings.transitions = std::clamp(settings.transitions, 1, 1000000);
  }
  hover_tip("How many cuts each dance has.");
}

// Run, Cancel with the progress while running, and how the last run ended.
void run_controls(const EvaluationSettings& settings, const EvaluationView& view,
                  EvaluationAction& action) {
  const bool running = view.status == EvaluationStatus::running;
  const bool can_run = !running && view.rule_message.empty() && !settings.label_rule.empty();
  ImGui::BeginDisabled(!can_run);
  if (ImGui::Button("Run")) action.run = true;
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
    ImGui::SetTooltip(settings.label_rule.empty()
                          ? "Give a label rule first."
                          : "Build the three graphs with the current sliders and make the dances "
                            "(each graph's dance starts from the same moment).");
  }
  if (running) {
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) action.cancel = true;
    ImGui::SameLine();
    ImGui::ProgressBar(static_cast<float>(view.progress), ImVec2(-1.0f, 0.0f));
  } else if (!view.policy.empty()) {
    ImGui::SameLine();
    ImGui::TextDisabled("walking rule: %.*s", static_cast<int>(view.policy.size()),
                        view.policy.data());
  }
  if (view.status == EvaluationStatus::failed && !view.message.empty()) {
    wrapped_text(kErrorColour, view.message);
  } else if (view.status == EvaluationStatus::cancelled) {
    ImGui::TextDisabled("Cancelled.");
  }
}

}  // namespace

std::string labelled_text(const EvaluationView& view) {
  return std::to_string(view.labelled_clips) + " of " + count_of(view.clip_count, "analysed clip") +
         " labelled, " + count_of(view.label_count, "style") + short_clips_note(view);
}

std::vector<std::string> evaluation_row_names() {
  return {kRowNames.begin(), kRowNames.end()};
}

std::vector<std::string> evaluation_column_tips() {
  std::vector<std::string> tips;
  for (size_t k = 0; k < kColumnTips.size(); ++k) {
    const char* name = k == 0 ? "" : k == 4 ? "Paper" : kMethodNames[k - 1];
    tips.push_back(std::string(name) + ": " + kColumnTips[k]);
  }
  return tips;
}

EvaluationAction draw_evaluation_panel(EvaluationSettings& settings, const EvaluationView& view,
                                       const Rect& rect, bool relayout) {
  EvaluationAction action;
  place_next_panel(rect, relayout);
  ImGui::SetNextWindowCollapsed(settings.folded_at_start, ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Evaluation")) {
    ImGui::End();
    return action;
  }
  if (view.status == EvaluationStatus::no_analysis) {
    ImGui::TextWrapped("The evaluation compares the graphs once the library is analysed.");
    ImGui::End();
    return action;
  }
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextUnformatted(
      "Does the LMA graph keep a dance in its style better than the Motion Graph? Give each "
      "clip a style label and compare.");
  ImGui::PopTextWrapPos();
  label_rule_inputs(settings, view, action);
  run_inputs(settings);
  run_controls(settings, view, action);
  if (view.figures != nullptr) {
    ImGui::Separator();
    figures_section(*view.figures, view.status != EvaluationStatus::finished);
  }
  ImGui::End();
  return action;
}

}  // namespace ks::ui
