#pragma once
// The desktop program's controllers wired as the program wires them, with a viewport that only
// records what it was asked to show: for the controller tests, without a window.

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "app/desktop/dance_controller.h"
#include "app/desktop/evaluation_controller.h"
#include "app/desktop/heatmap_controller.h"
#include "app/desktop/joint_fix_controller.h"
#include "app/desktop/library_controller.h"
#include "app/desktop/project_controller.h"
#include "tests/fault_support.h"
#include "tests/test_support.h"

namespace ks::test {

/// A fresh, empty folder for one test (fresh_folder), made the cache folder (XDG_CACHE_HOME)
/// that an unsaved session autosaves into.
inline std::filesystem::path fresh_cache_folder(const std::string& name) {
  const std::filesystem::path folder = fresh_folder(name);
  ::setenv("XDG_CACHE_HOME", folder.c_str(), 1);
  return folder;
}

/// A viewport that records the clips shown and has a playhead the test moves.
class RecordingViewport final : public desktop::ClipViewport {
 public:
  /// Records the call.
  void show(const Clip& clip, bool from_start) override {
    shown.push_back(clip.name);
    from_starts.push_back(from_start);
    frame_count = clip.frame_count;
  }
  /// The playhead.
  int64_t frame() const override { return playhead; }

  /// Name of every clip shown, in order.
  std::vector<std::string> shown;
  /// Whether each was shown from its start.
  std::vector<bool> from_starts;
  /// Frames of the clip shown last.
  int frame_count = 0;
  /// The frame the playhead is on.
  int64_t playhead = 0;
};

/// The controllers of one session; analyses are not saved (no cache folder).
struct Controllers {
  /// Project files: the recent list is kept in `recent_file`.
  explicit Controllers(const std::string& recent_file = "")
      : project(library, dance, evaluation, heatmap, joints, recent_file, false) {}

  /// The viewport.
  RecordingViewport viewport;
  /// Joint fixes.
  desktop::JointFixController joints;
  /// The library and its analysis.
  desktop::LibraryController library{joints, ""};
  /// The dance and the timeline.
  desktop::DanceController dance{library, viewport};
  /// The similarity map.
  desktop::HeatmapController heatmap;
  /// The labels and the evaluation.
  desktop::EvaluationController evaluation;
  /// The project.
  desktop::ProjectController project;

  /// Loads the CMU clips 01_01 and 01_03 with Posture 0.7 and Style 0.5 (thresholds that keep
  /// cuts between them) and waits for their first dance (see adopt).
  bool adopt_cmu_pair() {
    dance.settings().params.t_mg = 0.7;
    dance.settings().params.t_lma = 0.5;
    dance.add_clips({cmu_bvh("01_01.bvh"), cmu_bvh("01_03.bvh")});
    return adopt();
  }

  /// Waits up to `seconds` for the analysis, then for the composer made from it; true once a
  /// composer with the library is taken over.
  bool adopt(double seconds = 300.0) {
    if (!library.job().wait(seconds)) return false;
    library.report_analysis();
    dance.adopt_analysis();  // starts making the composer ready
    dance.wait_for_preparation();
    return dance.adopt_analysis();
  }
};

}  // namespace ks::test
