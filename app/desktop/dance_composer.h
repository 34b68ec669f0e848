#pragma once
// The composing side of the desktop program, without any drawing: the motion graphs of the
// analysed library (the Motion Graph and an LMA graph, both rebuilt whenever a slider moves),
// the dance composed from them with its undo history, and the dance baked into one clip for the
// viewport (once per edit, never per frame).

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "app/desktop/composer_guide.h"
#include "app/desktop/recompose.h"
#include "core/base/result.h"
#include "core/graph/motion_graph.h"
#include "core/io/analysis_cache.h"
#include "core/jobs/thread_pool.h"
#include "core/motion/clip.h"
#include "core/motion/clip_loader.h"
#include "core/synthesis/composition.h"
#include "core/synthesis/policy.h"
#include "core/synthesis/transition_blend.h"
#include "ui/transition_alternatives.h"

namespace ks::desktop {

/// The loaded clips in the analysis's clip order, matched by file path (the same file, however
/// it was spelled) and frame count. Fails, naming the clip, when an analysed clip is not loaded
/// or was loaded with another length. `paths[i]` is the file `clips[i]` was read from.
Result<std::vector<Clip>> clips_in_analysis_order(const CachedAnalysis& analysis,
                                                  std::span<const LoadedClip> clips,
                                                  std::span<const std::string> paths);

/// Graphs, dance and edit history of one analysed library. Used from one thread at a time (made
/// on a worker, then handed to the UI thread). Not copied or moved: it points into itself.
class DanceComposer {
 public:
  DanceComposer() = default;
  DanceComposer(const DanceComposer&) = delete;
  DanceComposer& operator=(const DanceComposer&) = delete;

  /// Takes a finished analysis and its clips (in the analysis's order, see
  /// clips_in_analysis_order); the graphs are built by the next rebuild(). The dance and its
  /// history are cleared. On error nothing is kept.
  Status set_library(std::shared_ptr<const CachedAnalysis> analysis, std::vector<Clip> clips);
  /// Gives the library's clips' canonical joints (analysis order, see
  /// canonical_in_analysis_order), from which the style guide of compose, global and example is
  /// built (a worker's job on a big library). Without them those policies cannot run.
  void set_motions(std::vector<CanonicalMotion> canonical);
  /// The style guide and the example clip the policies read.
  const ComposerGuide& guide() const { return guide_; }
  /// Makes library clip `clip` the example of example and global (−1: none); see
  /// ComposerGuide::set_example.
  Status set_example(int clip) { return guide_.set_example(clip); }
  /// Follows `plan` (checked against the library first; on error nothing changes) in the edits
  /// from now on; nullopt drops it. compose reads all of it; the other rules only the clips it
  /// allows, so that switching the rule never refuses the plan.
  Status set_plan(std::optional<ComposePlan> plan);
  /// The plan followed, or nullptr.
  const ComposePlan* plan() const { return plan_ ? &*plan_ : nullptr; }
  /// The blend windows the dance is baked with.
  const BlendOptions& blend() const { return blend_; }
  /// Bakes the dance with `blend` from now on (checked first; on error nothing changes). The
  /// dance itself stays; its baked clip changes, and so does dance_version() when it differs.
  Status set_blend(const BlendOptions& blend);
  /// True once set_library succeeded.
  bool has_library() const { return analysis_ != nullptr; }
  /// The analysis in use, or nullptr.
  const CachedAnalysis* analysis() const { return analysis_.get(); }
  /// The library's clips, in the analysis's order.
  std::span<const Clip> clips() const { return clips_; }
  /// The candidate table the graphs are built from (the analysis's; the graphs leave out the
  /// rows between clips of different skeletons, which a dance cannot blend).
  const CandidateTable& table() const { return *table_; }
  /// How many candidate transitions join clips of different skeletons and were left out.
  int64_t mixed_skeleton_rows() const { return mixed_rows_; }

  /// Rebuilds the Motion Graph (only when T_MG changed) and the LMA graph compared with it
  /// (ui::compared_lma_method of params.method) from the sliders; the dance walks the graph of
  /// params.method. Fails when the walked graph cannot be built; when only the compared LMA
  /// graph cannot (the posture-only method with every style weight at 0), it succeeds without
  /// it and lma_error() says why. The dance is left as it is.
  Status rebuild(const GraphParams& params);
  /// True once a rebuild built the graph the dance walks.
  bool has_graphs() const { return built_; }
  /// True when the last rebuild also built the LMA graph compared with the Motion Graph.
  bool has_lma() const { return built_ && lma_error_.empty(); }
  /// Why the last rebuild left the compared LMA graph out, or empty.
  const std::string& lma_error() const { return lma_error_; }
  /// Milliseconds the last rebuild of both graphs took (a reference, so a panel can read it
  /// after a rebuild it triggered).
  const double& rebuild_ms() const { return rebuild_ms_; }
  /// The Motion Graph.
  const MotionGraph& mg() const { return mg_; }
  /// The LMA graph it is compared with.
  const MotionGraph& lma() const { return lma_; }
  /// The graph the dance walks.
  const MotionGraph& walked() const { return walked_mg_ ? mg_ : lma_; }
  /// Increases with every rebuild.
  int graph_version() const { return graph_version_; }

  /// Why no dance can be generated on the graphs as built, before trying: no graph yet, or
  /// the walked graph keeps no cut (the thresholds leave nothing usable). Empty when it can.
  std::string generate_problem() const;
  /// Replaces the dance with a new one of `transitions` cuts, or `seconds` long when given (one
  /// undo step). Here and in the other edits, options without a guide get the composer's own
  /// (ComposerGuide::guided), and options without a plan the plan set (set_plan).
  Status generate(const PolicyOptions& options, int transitions,
                  std::optional<double> seconds = std::nullopt);
  /// Keeps the dance up to dance frame `frame` and composes the rest anew, `transitions` cuts in
  /// all (at least one after the playhead); the first new cut comes after `frame`.
  Status regenerate_from(int64_t frame, const PolicyOptions& options, int transitions);
  /// What a background run needs to do regenerate_from(frame, …) (frame ≥ 0) or generate(…)
  /// (frame −1, or no dance yet) off this thread: a copy of the walked graph, the dance and the
  /// policy with the composer's guide and a copy of its plan. Fails as generate would.
  Result<RecomposeRequest> recompose_request(int64_t frame, const PolicyOptions& options,
                                             int transitions,
                                             std::optional<double> seconds = std::nullopt) const;
  /// Takes the dance a run of recompose_request() made, as one undo step, or with `replace` in
  /// place of the current dance (the step before it stays: one step for a whole slider drag).
  /// Fails, changing nothing, when the dance changed since the request.
  Status adopt(RecomposedDance made, bool replace = false);
  /// Replaces the transition at cut `cut` by `alternative` (from alternatives(cut)) and composes
  /// the rest anew so the dance keeps its number of cuts.
  Status take_alternative(int cut, const ui::TransitionAlternative& alternative,
                          const PolicyOptions& options);
  /// Goes back one edit; false when there is none.
  bool undo();
  /// Restores the last undone edit; false when there is none.
  bool redo();
  /// Replaces the dance and its whole undo/redo history (a saved project's), validated against
  /// the library; on error nothing changes.
  Status restore(Composition current, std::vector<Composition> undo, std::vector<Composition> redo);
  /// The edit history, or nullptr before set_library (see CompositionEditor::undo_history).
  const CompositionEditor* editor() const { return editor_ ? &*editor_ : nullptr; }
  /// Whether there is an edit to undo.
  bool can_undo() const { return editor_ && editor_->can_undo(); }
  /// Whether there is an undone edit to restore.
  bool can_redo() const { return editor_ && editor_->can_redo(); }

  /// The current dance (empty before the first generate()).
  const Composition& composition() const;
  /// Dance frame at which each segment starts, plus the total.
  const std::vector<int64_t>& segment_starts() const { return starts_; }
  /// The dance baked into one clip, or nullptr (no dance, or it could not be baked).
  const Clip* dance() const { return dance_ ? &*dance_ : nullptr; }
  /// Why the dance could not be baked, or empty.
  const std::string& bake_error() const { return bake_error_; }
  /// Increases whenever the dance changes (edit, undo, redo, new library).
  int dance_version() const { return dance_version_; }

  /// The ranked alternatives at cut `cut` of the dance in the walked graph; the current one
  /// carries the composer's terms when it chose that cut.
  std::vector<ui::TransitionAlternative> alternatives(int cut) const;

 private:
  void dance_changed();
  // `options` with the composer's guide and plan where they bring none.
  PolicyOptions prepared(const PolicyOptions& options) const;
  // The terms of the dance's first `cuts` cuts (none for those it lacks).
  std::vector<std::optional<ComposeCutTerms>> terms_before(size_t cuts) const;
  // A dance composed by an edit, with the composer's terms of its cuts.
  void composed(std::vector<std::optional<ComposeCutTerms>> terms);

  std::shared_ptr<const CachedAnalysis> analysis_;
  std::vector<Clip> clips_;
  const CandidateTable* table_ = nullptr;  // the analysis's table
  int64_t mixed_rows_ = 0;
  // Rebuilds run on the calling thread and one helper of the composer's own pool, never on the
  // program's pool, which an analysis may keep busy.
  ThreadPool pool_{2};
  MotionGraphBuilder builder_{&pool_};
  MotionGraph mg_, lma_;
  bool walked_mg_ = false;
  bool built_ = false;
  std::string lma_error_;
  double rebuild_ms_ = 0.0;
  int graph_version_ = 0;
  std::optional<CompositionEditor> editor_;
  std::vector<int64_t> starts_;
  std::optional<Clip> dance_;
  std::string bake_error_;
  int dance_version_ = 0;
  // The composer's terms of each cut of the dance, when the composer chose it in this session
  // (none for a cut the user picked, a paper policy's, or one restored by undo or from a file).
  std::vector<std::optional<ComposeCutTerms>> terms_;
  ComposerGuide guide_;
  BlendOptions blend_;
  std::optional<ComposePlan> plan_;
  ComposePlan plan_allowed_;  // plan_'s allowed flags alone, for the rules other than compose
};

/// A composer made ready from a finished analysis, off the UI thread (see prepare_composer).
struct PreparedComposer {
  /// The composer: with its library, graphs and first dance as far as they could be made.
  std::unique_ptr<DanceComposer> composer;
  /// The first thing that failed (clips not matching, graphs, dance), or empty.
  std::string error;
  /// The slider values the graphs were built with.
  GraphParams built_with;
  /// Why an opened project's dance may not be restored: the stale message of the analysis it
  /// was made with, or empty (see DanceController::set_pending).
  std::string pending_stale;
};

/// Everything a new analysis needs before the dance can play: matches the loaded clips to it
/// (clips_in_analysis_order), gives them to a new composer, builds the graphs with `params` and
/// composes a first dance of `transitions` cuts with `policy`, baked with `blend`; the style
/// guide is built from the clips first, and the example picked when `example` ≥ 0. For a big
/// library this takes a good part of a second, so the program runs it on a worker thread; `clips`
/// and `paths` must not change meanwhile.
PreparedComposer prepare_composer(std::shared_ptr<const CachedAnalysis> analysis,
                                  std::span<const LoadedClip> clips,
                                  std::span<const std::string> paths, const GraphParams& params,
                                  const PolicyOptions& policy, int transitions,
                                  const BlendOptions& blend = {}, int example = -1);

}  // namespace ks::desktop
