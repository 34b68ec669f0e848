#include "app/desktop/heatmap_controller.h"

#include <algorithm>

#include "app/desktop/clip_library.h"
#include "app/desktop/dance_composer.h"
#include "core/graph/heatmap_kept.h"

namespace ks::desktop {
void HeatmapController::pick_first_clips(int clip_count) {
  settings_.clip_a = 0;
  settings_.clip_b = std::min<int>(1, clip_count - 1);
}

void HeatmapController::start(const DanceComposer& composer, const ClipLibrary& library,
                              const StyleWeights& weights) {
  message_.clear();
  kept_graph_ = -1;
  if (!composer.has_library()) return;
  Result<HeatmapRequest> request =
      make_heatmap_request(*composer.analysis(), composer.table(), library.clips(), library.paths(),
                           settings_.clip_a, settings_.clip_b, weights);
  if (!request) {
    message_ = request.error().message;
    return;
  }
  job_.start(std::move(request).value());
}

ui::HeatmapView HeatmapController::view(const DanceComposer& composer,
                                        std::span<const std::string> clip_names,
                                        const StyleWeights& weights) {
  if (job_.poll()) kept_graph_ = -1;
  ui::HeatmapView view;
  view.clip_names = clip_names;
  if (!composer.has_library()) return view;
  const PairHeatmap* h = job_.heatmap();
  // Weight sliders: S follows at once, without a new run.
  if (h != nullptr && h->weights != weights) job_.reweight(weights);
  if (!message_.empty() || job_.state() == HeatmapJobState::failed) {
    view.status = ui::HeatmapStatus::failed;
    view.message = message_.empty() ? job_.message() : message_;
  } else if (job_.state() == HeatmapJobState::running) {
    view.status = ui::HeatmapStatus::computing;
    view.progress = job_.progress();
  } else if (h != nullptr && h->clip_a == settings_.clip_a && h->clip_b == settings_.clip_b) {
    view.status = ui::HeatmapStatus::ready;
    view.heatmap = h;
    if (composer.has_graphs()) {
      if (kept_graph_ != composer.graph_version()) {
        kept_ = heatmap_candidates_kept(*h, composer.walked());
        kept_graph_ = composer.graph_version();
      }
      view.kept = kept_;
      view.graph_name =
          composer.walked().params.method == GraphMethod::mg ? "Motion Graph" : "LMA Motion Graph";
    }
  }
  return view;
}

bool HeatmapController::needs_pictures(const PairHeatmap& h) const {
  return &h != drawn_ || h.weights != drawn_weights_;
}

void HeatmapController::pictures_drawn(const PairHeatmap& h) {
  drawn_ = &h;
  drawn_weights_ = h.weights;
}

}  // namespace ks::desktop
