#include "ui/posture_histogram.h"

#include <algorithm>
#include <cmath>

#include <imgui.h>

#include "ui/item_probe.h"
#include "ui/widgets.h"

namespace ks::ui {

void update_posture_histogram(PostureHistogram& h, const GraphLibrary& library,
                              PostureNormalisation normalisation, double floor) {
  const double lo =
      std::clamp(normalised_posture(floor, normalisation, library.robust_posture_ref), 0.0, 0.99);
  if (h.library == &library && h.normalisation == normalisation && h.lo == lo &&
      !h.counts.empty()) {
    return;
  }
  h.library = &library;
  h.normalisation = normalisation;
  h.reference = library.robust_posture_ref;
  h.lo = lo;
  h.counts =
      posture_histogram(library.posture, normalisation, h.reference, lo, kPostureHistogramBins);
}

double share_at_or_above(const PostureHistogram& h, double threshold) {
  int64_t total = 0;
  for (int64_t c : h.counts) total += c;
  if (total == 0 || h.counts.empty()) return 0.0;
  const double width = (1.0 - h.lo) / static_cast<double>(h.counts.size());
  double above = 0.0;
  for (size_t b = 0; b < h.counts.size(); ++b) {
    const double left = h.lo + width * static_cast<double>(b);
    const double part = std::clamp((left + width - threshold) / width, 0.0, 1.0);
    above += part * static_cast<double>(h.counts[b]);
  }
  return above / static_cast<double>(total);
}

void draw_posture_histogram(const PostureHistogram& h, double threshold) {
  const float width = std::max(ImGui::GetContentRegionAvail().x - ImGui::GetFontSize() * 5.5f,
                               ImGui::GetFontSize() * 6.0f);
  const float height = ImGui::GetFrameHeight() * 1.6f;
  const ImVec2 top_left = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("##posture_histogram", ImVec2(width, height));
  note_item("Posture histogram");
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 bottom_right(top_left.x + width, top_left.y + height);
  draw->AddRectFilled(top_left, bottom_right, ImGui::GetColorU32(ImGuiCol_FrameBg));
  int64_t most = 0;
  for (int64_t c : h.counts) most = std::max(most, c);
  const float bins = static_cast<float>(std::max<size_t>(h.counts.size(), 1));
  const float bar = width / bins;
  const ImU32 colour = ImGui::GetColorU32(ImGuiCol_PlotHistogram);
  for (size_t b = 0; b < h.counts.size() && most > 0; ++b) {
    if (h.counts[b] == 0) continue;
    // A log scale, so that a bin of a few cuts next to one of 100,000 still shows.
    const float share = static_cast<float>(std::log1p(static_cast<double>(h.counts[b])) /
                                           std::log1p(static_cast<double>(most)));
    const float x0 = top_left.x + bar * static_cast<float>(b);
    draw->AddRectFilled(ImVec2(x0, bottom_right.y - share * height),
                        ImVec2(x0 + std::max(bar - 1.0f, 1.0f), bottom_right.y), colour);
  }
  const double t = std::clamp((threshold - h.lo) / (1.0 - h.lo), 0.0, 1.0);
  const float x = top_left.x + static_cast<float>(t) * width;
  draw->AddLine(ImVec2(x, top_left.y), ImVec2(x, bottom_right.y), IM_COL32(230, 60, 60, 255), 2.0f);
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip(
        "How alike the poses are at every possible cut, from %.2f (left) to 1 (right); bar "
        "heights on a log scale. The red line is the posture threshold: the cuts to its right "
        "are kept (%.1f %% of them).",
        h.lo, 100.0 * share_at_or_above(h, threshold));
  }
}

}  // namespace ks::ui
