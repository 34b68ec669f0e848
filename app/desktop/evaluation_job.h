#pragma once
// The paper's evaluation (MG vs LMA MG vs LMA MG*, core/eval/evaluation.h) as the desktop
// program runs it: on a background thread that hands the runs to a thread pool, so the window
// never waits. The UI thread starts a run from the evaluation panel, reads its progress every
// frame and calls poll() to take over the finished figures. A new start() cancels the run still
// going. Same inputs, same figures: the runs are seeded and independent of the thread count.

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "app/desktop/background_run.h"
#include "core/base/result.h"
#include "core/eval/evaluation.h"
#include "core/graph/motion_graph.h"
#include "core/io/analysis_cache.h"
#include "core/jobs/thread_pool.h"
#include "core/motion/clip_loader.h"
#include "core/synthesis/policy.h"

namespace ks::desktop {

/// What a run evaluates: copies of everything it reads, so the library may change meanwhile.
struct EvaluationRequest {
  /// The analysis as the program holds it (clips, candidate table, statistics).
  std::shared_ptr<const CachedAnalysis> analysis;
  /// The analysed clips as loaded (30 fps, metres) with their joint maps, in analysis order.
  std::vector<LoadedClip> clips;
  /// The label rule: `regex:PATTERN` or the path of a `file,label` CSV.
  std::string label_rule;
  /// Path of a label distance CSV matrix; empty for 0 (same label) / 1 (different).
  std::string distances_path;
  /// Thresholds and weights of the graphs (the graph panel's sliders; method ignored).
  GraphParams params;
  /// The walking rule of the runs.
  PolicyKind policy = PolicyKind::highest;
  /// Runs per method (R), 1 … 1000.
  int runs = 3;
  /// Transitions per run (N), 1 … 1e6.
  int transitions = 1000;
  /// Seed of run 0 (run r uses seed + r).
  int64_t seed = 1;
  /// Pool of the runs; nullptr means shared_thread_pool() (a run waits while another loop,
  /// e.g. a library analysis, holds that pool).
  ThreadPool* pool = nullptr;
};

/// Builds a request for the analysed clips: finds each analysed clip among the loaded ones by
/// file path (`clips[i]` was read from `paths[i]`) and copies it. Fails, naming the clip, when
/// an analysed clip is not loaded with the analysed length, or when analysis is null.
Result<EvaluationRequest> make_evaluation_request(std::shared_ptr<const CachedAnalysis> analysis,
                                                  std::span<const LoadedClip> clips,
                                                  std::span<const std::string> paths);

/// The label of every analysed clip under `label_rule` (empty for a clip the rule gives none),
/// in analysis order: what the library panel shows while the rule is being edited. Cheap for a
/// regex; a CSV rule reads its file. Errors are the rule's (bad regex, CSV file:line).
Result<std::vector<std::string>> clip_label_names(const std::string& label_rule,
                                                  std::span<const std::string> clip_paths);

/// The evaluation's figures (core/eval/evaluation.h), plain values for the panel and the library.
using EvaluationResult = EvaluationFigures;

/// The whole evaluation of a request on the calling thread: labels, distances, canonical joints,
/// style guide, then run_evaluation. `progress` and `cancel` may be null; a cancelled run fails
/// with the message "cancelled". What the job runs; tests call it directly.
Result<EvaluationResult> evaluate(const EvaluationRequest& request,
                                  StageProgress* progress = nullptr,
                                  const CancelFlag* cancel = nullptr);

/// Where the job is.
enum class EvaluationJobState {
  /// Nothing was started yet.
  idle,
  /// A run is working.
  running,
  /// The last run produced figures (see EvaluationJob::result).
  finished,
  /// The last run failed (see EvaluationJob::message).
  failed,
  /// The last run was cancelled before it finished.
  cancelled,
};

/// The background evaluation. Every member is called from the UI thread.
class EvaluationJob : private BackgroundRun<EvaluationResult, EvaluationJobState> {
 public:
  /// Starts a run of `request`; a run still going is cancelled and left to end on its own
  /// (poll() joins it), so this never waits. The last figures stay until the new ones are ready.
  void start(EvaluationRequest request);

  /// The last finished figures, or nullptr.
  const EvaluationResult* result() const { return BackgroundRun::result(); }

  /// Cancels (never waits), joins ended runs every frame (poll, true when a run ended), waits
  /// up to some seconds for the current run (tests, screenshots), and says where the job is, how
  /// far the running run is (0 to 1) and why the last run failed; see BackgroundRun. Destroying
  /// the job cancels every run and waits for its thread.
  using BackgroundRun::cancel;
  using BackgroundRun::message;
  using BackgroundRun::poll;
  using BackgroundRun::progress;
  using BackgroundRun::state;
  using BackgroundRun::wait;
};

}  // namespace ks::desktop
