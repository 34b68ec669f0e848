#include "core/eval/style_rank.h"

#include <algorithm>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/analysis/style_residual.h"
#include "core/synthesis/plan.h"

namespace ks {

Result<StyleRank> style_rank(const StyleGuide& guide, const StyleWeights& weights,
                             const ClipLabels& labels, StyleTargetSpace space) {
  const size_t n = guide.library.size();
  if (labels.clip_label.size() != n) {
    return Error{"style rank: " + std::to_string(labels.clip_label.size()) + " labels for " +
                 std::to_string(n) + " clips"};
  }
  std::optional<StyleNeighbourhood> hood;
  std::vector<StyleVectors> residual;
  if (space == StyleTargetSpace::residual) {
    Result<StyleNeighbourhood> h =
        style_neighbourhood(guide.library, weights, guide.style, -1, guide.takes);
    if (!h) return Error{"style rank: " + h.error().message};
    residual = residual_library(guide.library, *h);
    hood = std::move(*h);
  }
  const std::vector<StyleVectors>& library = hood ? residual : guide.library;
  StyleRank out;
  double sum = 0.0;
  std::vector<std::pair<double, bool>> windows;  // S to the target, same label
  for (size_t a = 0; a < n; ++a) {
    const int32_t label = labels.clip_label[a];
    if (label < 0 || labels.label_clip_count[static_cast<size_t>(label)] < 2) continue;
    Result<StyleVectors> target = mean_style(guide.library[a]);
    if (!target) continue;  // a clip without windows has no style to rank by
    if (hood) *target = subtract_style(*target, hood->offsets[a]);
    windows.clear();
    for (size_t b = 0; b < n; ++b) {
      if (b == a || labels.clip_label[b] < 0) continue;
      const StyleVectors& v = library[b];
      for (int frame : v.anchors) {
        Result<double> s = guide_style_similarity(guide, weights, *target, 0, v, frame);
        if (!s) return s.error();
        windows.emplace_back(*s, labels.clip_label[b] == label);
      }
    }
    if (windows.size() < 2) continue;
    std::sort(windows.begin(), windows.end(),
              [](const auto& x, const auto& y) { return x.first > y.first; });
    double pct = 0.0;
    int64_t same = 0;
    const double last = static_cast<double>(windows.size() - 1);
    for (size_t r = 0, tie = 0; r < windows.size(); ++r) {
      if (r > 0 && windows[r].first != windows[r - 1].first) tie = r;
      if (!windows[r].second) continue;
      pct += 1.0 - static_cast<double>(tie) / last;
      ++same;
    }
    if (same == 0) continue;
    sum += pct / static_cast<double>(same);
    ++out.clips;
  }
  if (out.clips > 0) out.same_label = sum / static_cast<double>(out.clips);
  return out;
}

}  // namespace ks
