#include "ui/compare_lanes.h"

#include <imgui.h>

#include <algorithm>

#include "ui/item_probe.h"
#include "ui/panel_placement.h"
#include "ui/transport_controls.h"
#include "ui/widgets.h"

namespace ks::ui {
namespace {

// One lane's bar: the lane's colour, a dark line at each cut (unless blind: how often a dance
// cuts would tell the methods apart), the playhead in white.
void draw_lane_bar(Transport& transport, const CompareLane& lane, uint32_t colour, int64_t frames,
                   const char* id, bool blind) {
  const float width = std::max(ImGui::GetContentRegionAvail().x, 10.0f);
  const float height = ImGui::GetFrameHeight() * 1.2f;
  const ImVec2 at = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton(id, ImVec2(width, height));
  note_item(id);
  if (ImGui::IsItemActive() && frames > 1) {
    const float t = std::clamp((ImGui::GetIO().MousePos.x - at.x) / width, 0.0f, 1.0f);
    const int frame = static_cast<int>(t * static_cast<float>(frames - 1));
    transport.seek(std::min(frame, std::max(transport.frame_count() - 1, 0)));
  }
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const int64_t total = lane.starts.empty() ? 0 : lane.starts.back();
  if (total <= 0 || frames <= 0) {
    draw->AddRect(at, ImVec2(at.x + width, at.y + height), IM_COL32(90, 90, 90, 255));
    return;
  }
  const auto x_of = [&](int64_t frame) {
    return at.x + width * static_cast<float>(frame) / static_cast<float>(frames);
  };
  draw->AddRectFilled(at, ImVec2(x_of(total), at.y + height), colour);
  for (size_t k = 1; !blind && k + 1 < lane.starts.size(); ++k) {
    const float x = x_of(lane.starts[k]);
    draw->AddLine(ImVec2(x, at.y), ImVec2(x, at.y + height), IM_COL32(20, 20, 24, 255), 2.0f);
  }
  const float head = x_of(transport.frame());
  draw->AddLine(ImVec2(head, at.y - 2.0f), ImVec2(head, at.y + height + 2.0f),
                IM_COL32(255, 255, 255, 255), 2.0f);
}

}  // namespace

CompareLanesRequest draw_compare_lanes(Transport& transport, const CompareLanesView& view,
                                       const Rect& rect, bool relayout) {
  place_next_panel(rect, relayout);
  CompareLanesRequest request;
  for (size_t k = 0; k < 2; ++k) {
    request.methods[k] = view.lanes[k].method;
    request.seeds[k] = view.lanes[k].seed;
  }
  if (!ImGui::Begin("Timeline")) {
    ImGui::End();
    return request;
  }
  draw_transport_controls(transport, view.blind ? "Blind A/B study" : "Side by side");
  ImGui::SameLine();
  if (ImGui::SmallButton("Leave comparing")) request.leave = true;
  note_item("compare.Leave");
  hover_tip("Back to the single dance and its timeline (F2 or F3 too).");
  // Both lanes on one scale, the longer dance's; the shared playhead stops at the shorter's end.
  int64_t frames = 0;
  for (const CompareLane& lane : view.lanes) {
    if (!lane.starts.empty()) frames = std::max(frames, lane.starts.back());
  }
  const char* ids[2] = {"compare.lane0", "compare.lane1"};
  for (size_t k = 0; k < 2; ++k) {
    const CompareLane& lane = view.lanes[k];
    const ImVec4 c = ImGui::ColorConvertU32ToFloat4(kCompareLaneColours[k]);
    ImGui::TextColored(c, "%s", lane.title.c_str());
    if (!view.blind) {
      ImGui::SameLine();
      ImGui::PushID(static_cast<int>(k));
      ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6.0f);
      const char* methods[] = {"MG", "LMA MG"};
      request.recompose |= ImGui::Combo("##method", &request.methods[k], methods, 2);
      ImGui::SameLine();
      ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6.0f);
      if (ImGui::InputInt("seed", &request.seeds[k], 1, 10)) {
        request.seeds[k] = std::max(request.seeds[k], 0);
        request.recompose = true;
      }
      ImGui::PopID();
      ImGui::SameLine();
      ImGui::TextDisabled("%s", lane.figures.c_str());
    }
    draw_lane_bar(transport, lane, kCompareLaneColours[k], frames, ids[k], view.blind);
  }
  if (!view.message.empty()) wrapped_text(kErrorColour, view.message);
  ImGui::End();
  return request;
}

}  // namespace ks::ui
