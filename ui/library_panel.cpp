#include "ui/library_panel.h"

#include <algorithm>
#include <filesystem>

#include <imgui.h>

#include "ui/item_probe.h"
#include "ui/library_columns.h"
#include "ui/panel_placement.h"
#include "ui/plain_words.h"
#include "ui/widgets.h"

namespace ks::ui {
namespace {

void clip_tooltip(const LoadedClip& loaded) {
  const Clip& clip = loaded.clip;
  ImGui::BeginTooltip();
  ImGui::PushTextWrapPos(ImGui::GetFontSize() * 28.0f);
  ImGui::TextUnformatted(clip.path.c_str());
  ImGui::Text("Recorded at %.0f frames per second (%s).", loaded.source_fps,
              count_of(loaded.source_frames, "frame").c_str());
  ImGui::Text("Kinesphere plays and compares every clip at %.0f frames per second (%s).", clip.fps,
              count_of(clip.frame_count, "frame").c_str());
  ImGui::TextUnformatted("Click to watch this clip.");
  for (const std::string& warning : loaded.warnings) {
    ImGui::TextColored(kErrorColour, "Note: %s", warning.c_str());
  }
  ImGui::PopTextWrapPos();
  ImGui::EndTooltip();
}

// The widest clip name and label of the listing (< 0 without labels), in pixels.
void widest_texts(const LibraryListing& listing, float& name, float& label) {
  name = 0.0f;
  label = listing.labels.empty() ? -1.0f : ImGui::CalcTextSize("Label").x;
  for (const LoadedClip& loaded : listing.clips) {
    name = std::max(name, ImGui::CalcTextSize(loaded.clip.name.c_str()).x);
  }
  for (const std::string& l : listing.labels)
    label = std::max(label, ImGui::CalcTextSize(l.c_str()).x);
}

void clip_table(const LibraryListing& listing, int& picked) {
  float name_width = 0.0f, label_width = -1.0f;
  widest_texts(listing, name_width, label_width);
  // The number columns give way before the names are squeezed (ui/library_columns.h).
  const LibraryColumns shown = library_columns(ImGui::GetContentRegionAvail().x, name_width,
                                               label_width, ImGui::CalcTextSize("Frames").x,
                                               2.0f * ImGui::GetStyle().CellPadding.x + 1.0f);
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV |
                                ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_ScrollY;
  // Leave room below the table for the failures and the hint.
  const float table_height = listing.failed.empty() ? -ImGui::GetFrameHeightWithSpacing()
                                                    : ImGui::GetContentRegionAvail().y * 0.6f;
  if (!ImGui::BeginTable("clips", shown.count(), flags, ImVec2(0.0f, table_height))) return;
  ImGui::TableSetupScrollFreeze(0, 1);
  ImGui::TableSetupColumn("Clip", ImGuiTableColumnFlags_WidthStretch);
  if (shown.frames) ImGui::TableSetupColumn("Frames");
  if (shown.fps) ImGui::TableSetupColumn("FPS");
  if (shown.joints) ImGui::TableSetupColumn("Joints");
  if (shown.length) ImGui::TableSetupColumn("Length");
  if (shown.label) ImGui::TableSetupColumn("Label");
  ImGui::TableHeadersRow();
  for (int i = 0; i < static_cast<int>(listing.clips.size()); ++i) {
    const LoadedClip& loaded = listing.clips[static_cast<size_t>(i)];
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::PushID(i);
    const bool selected = i == listing.current;
    if (ImGui::Selectable(loaded.clip.name.c_str(), selected,
                          ImGuiSelectableFlags_SpanAllColumns)) {
      picked = i;
    }
    if (ImGui::IsItemHovered()) clip_tooltip(loaded);
    ImGui::PopID();
    if (shown.frames && ImGui::TableNextColumn()) ImGui::Text("%d", loaded.source_frames);
    if (shown.fps && ImGui::TableNextColumn()) ImGui::Text("%.0f", loaded.source_fps);
    if (shown.joints && ImGui::TableNextColumn()) ImGui::Text("%d", loaded.clip.joint_count());
    if (shown.length && ImGui::TableNextColumn()) {
      ImGui::Text("%.1f s", play_seconds(loaded.clip.frame_count, loaded.clip.fps));
    }
    if (shown.label) {
      ImGui::TableNextColumn();
      const size_t k = static_cast<size_t>(i);
      if (k < listing.labels.size() && !listing.labels[k].empty()) {
        ImGui::TextUnformatted(listing.labels[k].c_str());
      } else {
        ImGui::TextDisabled("none");
        if (ImGui::IsItemHovered()) {
          ImGui::SetTooltip(
              "The label rule gives this clip no style; the evaluation leaves it out.");
        }
      }
    }
  }
  ImGui::EndTable();
}

void failure_list(const LibraryListing& listing, int& fix) {
  ImGui::Separator();
  ImGui::TextColored(kErrorColour, "Could not open %d file%s",
                     static_cast<int>(listing.failed.size()),
                     listing.failed.size() == 1 ? "" : "s");
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip(
        "These files are not in the library. Fix or replace them and drop them on "
        "the window again.");
  }
  const float list_height = -ImGui::GetFrameHeightWithSpacing();
  if (!ImGui::BeginChild("failed", ImVec2(0.0f, list_height))) {
    ImGui::EndChild();
    return;
  }
  for (size_t k = 0; k < listing.failed.size(); ++k) {
    const FailedFile& failed = listing.failed[k];
    const std::string name = std::filesystem::path(failed.path).filename().string();
    ImGui::TextColored(kErrorColour, "%s", name.c_str());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", failed.path.c_str());
    if (k < listing.fixable.size() && listing.fixable[k] != 0) {
      ImGui::SameLine();
      ImGui::PushID(static_cast<int>(k));
      if (ImGui::SmallButton("Fix joints...")) fix = static_cast<int>(k);
      if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip(
            "Kinesphere could not tell which joint is which body part. Pick them yourself.");
      }
      ImGui::PopID();
    }
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextUnformatted(failed.message.c_str());
    ImGui::PopTextWrapPos();
  }
  ImGui::EndChild();
}

}  // namespace

LibraryAction draw_library_panel_actions(const LibraryListing& listing, const Rect& rect,
                                         bool relayout) {
  place_next_panel(rect, relayout);
  LibraryAction action;
  int& picked = action.picked;
  if (ImGui::Begin("Library")) {
    if (listing.clips.empty()) {
      ImGui::TextWrapped("No clips yet. Add BVH files or folders of them to build the library:");
      if (ImGui::Button("Add clips...")) action.add_clips = true;
      note_item("library.Add clips");
      hover_tip("The same as File > Add clips...: pick BVH files or folders to analyse.");
      if (ImGui::Button("Add the CMU demo clips")) action.add_demo = true;
      hover_tip("The four CMU motion capture samples that come with assimp, to try things out.");
    } else {
      clip_table(listing, picked);
    }
    if (!listing.failed.empty()) failure_list(listing, action.fix_failed);
    ImGui::TextDisabled("Drop BVH files or folders here to add them.");
  }
  ImGui::End();
  return action;
}

}  // namespace ks::ui
