#pragma once
// What the desktop program measures of itself and prints when it ends: the UI thread's CPU
// time per frame while a dance plays, and, with --sweep-sliders, the wall time of the graph
// rebuild that each frame's slider step asks for. docs/PERFORMANCE.md quotes these lines.

#include <string>
#include <vector>

#include "core/graph/motion_graph.h"

namespace ks::desktop {

class DanceController;

/// CPU time of the calling thread in milliseconds (wall time where there is no such clock): what
/// the UI thread spends on a frame, whatever else the machine is doing.
double thread_cpu_ms();

/// Moves the sliders to step `step` of --sweep-sliders: Style by one step every frame (0.70 to
/// 0.90 and round again), Posture every fourth frame (0.85 to 0.95), as dragging them does.
void set_sweep_sliders(int step, GraphParams& params);

/// Frame times and slider rebuild times, and the report made of them.
class Telemetry {
 public:
  /// Counts one frame that took `ms` of UI thread time. Only frames while a dance plays count;
  /// the first of them also prepares the baked dance for drawing (once), so it is kept apart.
  void record_frame(double ms, bool dance_playing);
  /// Counts one --sweep-sliders rebuild that took `ms` of wall time.
  void record_sweep(double ms);
  /// One --sweep-sliders step: moves the sliders of `dance` (set_sweep_sliders) and acts as the
  /// panel does (the graphs rebuilt, the rest of the dance composed again in the background),
  /// timing the rebuild. Does nothing before the graphs exist.
  void sweep_sliders(DanceController& dance);
  /// Counts the UI thread time of a frame in which the sliders moved.
  void record_sweep_frame(double ms);
  /// The --sweep-sliders figures as one line of JSON: frames, UI thread time per frame and the
  /// rebuilds' wall time (p50, p90, max), and how many recomposed dances were taken over.
  std::string sweep_json() const;
  /// After the sweep: the last slider setting's dance was taken over, its composition taking
  /// `compose_ms` (wall) on the worker.
  void record_sweep_end(double compose_ms);
  /// Rebuilds timed so far.
  int sweeps() const { return static_cast<int>(sweep_ms_.size()); }
  /// Dance frames counted so far, the first one included.
  int dance_frames() const { return dance_frames_; }
  /// The lines printed when the program ends: the rebuilds' median, 90th percentile and
  /// maximum, and the dance frames' first, mean and maximum (with its frame); each line only
  /// when there is something to say, so an empty text when nothing was measured.
  std::string report() const;

 private:
  std::vector<double> sweep_ms_;
  std::vector<double> sweep_frame_ms_;
  int sweep_dances_ = 0;  // recomposed dances taken over while sweeping
  int last_dance_version_ = -1;
  double last_compose_ms_ = -1.0;
  int dance_frames_ = 0;
  double first_dance_frame_ms_ = 0.0;
  double frame_ms_sum_ = 0.0;
  double frame_ms_max_ = 0.0;
  int slowest_frame_ = 0;
};

}  // namespace ks::desktop
