#pragma once
// The similarity map in the desktop program, without any drawing: the clips picked in the
// heatmap panel, the background job computing their map, new weights applied to the map in
// hand, the marks of the candidates the walked graph kept, and whether the map's pictures need
// drawing again. The pictures themselves (GL textures) are the program's.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "app/desktop/heatmap_job.h"
#include "ui/heatmap_panel.h"
#include "ui/panel_settings.h"

namespace ks::desktop {

class ClipLibrary;
class DanceComposer;

/// The map of two clips and what the heatmap panel shows of it.
class HeatmapController {
 public:
  /// Picks the first two clips of a library of `clip_count` clips (the first twice when there
  /// is one).
  void pick_first_clips(int clip_count);
  /// Starts the map of the picked clips (cancelling the one running) from the composer's
  /// analysis, `library`'s motions and the style weights `weights`. A request that cannot be
  /// made shows its reason in the panel.
  void start(const DanceComposer& composer, const ClipLibrary& library,
             const StyleWeights& weights);
  /// Stops the running map, if any (the library is being replaced).
  void cancel() { job_.cancel(); }
  /// Shows `message` in the panel as why the map failed (e.g. a preview that cannot be made).
  void set_message(std::string message) { message_ = std::move(message); }

  /// What the panel shows this frame (without pictures; see needs_pictures): polls the job,
  /// gives the map in hand the weights `weights` when they moved, and marks the candidates
  /// the composer's walked graph keeps. `clip_names` are the analysed clips.
  ui::HeatmapView view(const DanceComposer& composer, std::span<const std::string> clip_names,
                       const StyleWeights& weights);
  /// True when `heatmap` or its weights changed since pictures_drawn(heatmap).
  bool needs_pictures(const PairHeatmap& heatmap) const;
  /// The pictures of `heatmap` with its current weights were drawn.
  void pictures_drawn(const PairHeatmap& heatmap);

  /// The panel's settings.
  ui::HeatmapSettings& settings() { return settings_; }
  /// The background job.
  const HeatmapJob& job() const { return job_; }
  /// The same, to wait for it (tests, the screenshot mode).
  HeatmapJob& job() { return job_; }

 private:
  HeatmapJob job_;
  ui::HeatmapSettings settings_;
  std::string message_;                 // why the last request could not be made
  std::vector<uint8_t> kept_;           // per candidate of the map: kept in the walked graph
  int kept_graph_ = -1;                 // graph_version() the marks were made for (-1: redo)
  const PairHeatmap* drawn_ = nullptr;  // what the pictures show, and with which weights
  StyleWeights drawn_weights_;
};

}  // namespace ks::desktop
