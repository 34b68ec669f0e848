#pragma once
// The paper's evaluation (LMA_SPEC §10) of MG, LMA MG and LMA MG* on one analysed library, as
// one function both front ends call: `kinesphere-cli eval` prints its figures, the desktop
// program's evaluation panel shows them. Nothing here reads a file; the caller gathers the
// analysis, the canonical motions, the style guide and the label costs.
//
// Every run r (0 … R − 1) of every method uses seed + r for the policy and starts from the same
// frame, drawn with seed + r among the frames of all three graphs where the policy's segments may
// start (its minimum segment length), so the methods are compared from the same start. Runs are
// independent items on the pool, each writing its own slot, so the figures do not depend on the
// thread count.
//
// With a plan (policy.plan), every run keeps to it as the policy does (its allowed clips; compose
// its schedule), starts in its start clip (and frame) when it names one, and is scored for plan
// adherence (plan_adherence.h).

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/base/result.h"
#include "core/eval/label_distance.h"
#include "core/eval/metrics.h"
#include "core/eval/plan_adherence.h"
#include "core/eval/style_labels.h"
#include "core/graph/motion_graph.h"
#include "core/jobs/progress.h"
#include "core/jobs/thread_pool.h"
#include "core/motion/canonical_motion.h"
#include "core/synthesis/composition.h"
#include "core/synthesis/policy.h"
#include "core/synthesis/style_guide.h"

namespace ks {

/// The three methods in evaluation order (MG, LMA MG, LMA MG*).
inline constexpr std::array<GraphMethod, 3> kEvaluationMethods = {
    GraphMethod::mg, GraphMethod::lmamg, GraphMethod::lmamg27};

/// Dance frames of the C-45 stretch (LMA_SPEC §10.4).
inline constexpr int64_t kEvaluationStretchFrames = 1000;

/// How the paper's policies are walked in an evaluation.
enum class EvaluationProtocol {
  /// The product's walk: transitions inside a clip only as the last fallback, the anti-cycle
  /// memory as configured.
  product,
  /// [S17] §5.3 as written: transitions inside a clip are candidates like any other (cost 0,
  /// same label) and there is no anti-cycle memory (avoid_recent = 0).
  paper,
};

/// The protocol's name as used on the command line ("product", "paper").
const char* protocol_name(EvaluationProtocol protocol);
/// Parses a protocol name; an Error lists the accepted names.
Result<EvaluationProtocol> parse_protocol(const std::string& name);
/// `policy` as `protocol` walks it (paper: same_clip on and avoid_recent 0; product: unchanged).
PolicyOptions protocol_policy(EvaluationProtocol protocol, PolicyOptions policy);

/// Builds the label costs of a library from its clip labels and a distance table (the 0/1
/// table when `table` is null): label_distance_matrix, then validate_label_costs against
/// `clip_count` clips. Errors name the table.
Result<LabelCosts> make_label_costs(const ClipLabels& labels, const LabelDistances& table,
                                    size_t clip_count);

/// Everything one evaluation reads; pointers are borrowed for the call.
struct EvaluationInput {
  /// The candidate table the three graphs are built from (the analysis's).
  const CandidateTable* candidates = nullptr;
  /// Frames at 30 fps of each clip (the graph builder's input), in analysis order.
  std::span<const int32_t> frame_counts;
  /// Canonical joints of each clip in analysis order (the smoothness reference and the dances'
  /// positions).
  std::span<const CanonicalMotion> canonical;
  /// Style guide of the library (and of the example, if any): every dance's drift is measured
  /// with it and the guided policies follow it.
  const StyleGuide* guide = nullptr;
  /// Clip labels and label distances.
  const LabelCosts* costs = nullptr;
  /// Thresholds and weights shared by the three graphs (params.method is ignored).
  GraphParams params;
  /// The policy of the runs (its seed, start and guide are set per run; a start clip or frame
  /// given here, as a plan gives them, is kept by every run's common start). policy.plan, when set,
  /// is the plan every run follows and is scored against.
  PolicyOptions policy;
  /// How the policy is walked (protocol_policy is applied to `policy`).
  EvaluationProtocol protocol = EvaluationProtocol::product;
  /// Runs per method, ≥ 1.
  int64_t runs = 3;
  /// Transitions per run, ≥ 1 (unless `frames` is set).
  int64_t transitions = 1000;
  /// When > 0, every run is a dance of this many frames instead (compose_frames, as a plan with a
  /// length in seconds asks) and `transitions` is not read.
  int64_t frames = 0;
  /// Seed of run 0 (run r uses seed + r).
  int64_t seed = 1;
  /// Blend window in frames (the smoothness figure's).
  int blend = 10;
  /// The example followed for the by-example divergence, or null for none.
  const CanonicalMotion* example = nullptr;
  /// The example's expected labels over time (required with an example).
  const LabelSchedule* schedule = nullptr;
  /// Pool of the graph builds and the runs; nullptr means shared_thread_pool().
  ThreadPool* pool = nullptr;
  /// Counters of the runs (one item per method and run), or null.
  StageProgress* progress = nullptr;
  /// Checked between runs; a cancelled evaluation returns with `cancelled` set.
  const CancelFlag* cancel = nullptr;
  /// The library's name, put before messages about it ("lib.ksa: ...").
  std::string library_name;
  /// Put instead before messages about a start clip or frame given in `policy` (a plan's
  /// "p.json: /start"); empty: the library's name.
  std::string start_source;
  /// The example's name, put before messages about it.
  std::string example_name;
};

/// What one method measured.
struct MethodEvaluation {
  /// The graph at the shared thresholds.
  MotionGraph graph;
  /// The dance of each run.
  std::vector<Composition> runs;
  /// The policy's counters of each run.
  std::vector<PolicyStats> stats;
  /// Label scores of each run's transitions.
  std::vector<TransitionScore> scores;
  /// Repetition figures of each run's dance.
  std::vector<RepetitionScore> repetition;
  /// Mean and spread over the runs.
  RunSummary summary;
  /// Label figures of the graph's edges (policy-independent).
  EdgeLabelScore edges;
  /// Velocity changes at the runs' cuts against the clips'.
  SmoothnessScore smoothness;
  /// Candidate transitions out of the first kEvaluationStretchFrames frames of MG's run 0.
  int64_t stretch_edges = 0;
  /// Style drift of each run.
  std::vector<double> drift;
  /// By-example divergence of each run (empty without an example).
  std::vector<double> divergence;
  /// Plan adherence of each run (empty without a plan).
  std::vector<PlanAdherence> adherence;
  /// Transitions scored for each run's divergence.
  std::vector<int64_t> divergence_scored;
};

/// The whole evaluation.
struct Evaluation {
  /// Methods evaluated: 3, or 2 when LMA MG* has no weight left (SPACE-only weights).
  int method_count = 0;
  /// Per method, in kEvaluationMethods order (the third unused when method_count is 2).
  std::array<MethodEvaluation, 3> methods;
  /// The common start of each run.
  std::vector<StartFrame> starts;
  /// Per-frame velocity changes inside every library clip (first and last frames left out).
  std::vector<double> clip_changes;
  /// Largest velocity change over stretches of blend + 2 frames of every clip.
  std::vector<double> clip_window_maxima;
  /// Transitions of each by-example run (0 without an example).
  int64_t example_transitions = 0;
  /// True when the cancel flag stopped the evaluation (the figures are then not filled in).
  bool cancelled = false;
};

/// One method's figures.
struct MethodFigures {
  /// Mean transition cost C over the runs (label distance of the transitions taken).
  double cost = 0.0;
  /// Sample standard deviation of the runs' costs.
  double cost_sd = 0.0;
  /// Share of the transitions taken whose two clips have the same label, mean over runs.
  double same_label_share = 0.0;
  /// Share of the graph's kept edges between different clips that join two clips of one label.
  double edge_same_label_share = 0.0;
  /// Chance level of edge_same_label_share for this graph's edges.
  double edge_chance = 0.0;
  /// Transition edges kept in the graph (after the pruning to the largest SCC).
  int64_t edges = 0;
  /// Transition edges passing the thresholds, before the pruning.
  int64_t edges_passing = 0;
  /// Share of the transitions taken that no earlier transition of the run took, mean over runs.
  double distinct_transition_share = 0.0;
  /// Share of dance frames replaying a clip frame of the previous minute, mean over runs.
  double repeat_share = 0.0;
  /// Longest run of such frames, seconds, mean over runs.
  double longest_repeat_s = 0.0;
  /// Share of segments after the first shorter than one second, mean over runs.
  double short_segment_share = 0.0;
  /// Style drift (1 − S from the dance's first window), mean over runs.
  double drift = 0.0;
  /// Sample standard deviation of the runs' drift.
  double drift_sd = 0.0;
  /// Per label (EvaluationFigures::label_names order): cross-clip edges leaving clips of it.
  std::vector<int64_t> label_edges;
  /// Per label: share of those edges landing on a clip of the same label.
  std::vector<double> label_edge_share;
};

/// The evaluation's figures, plain values for the panel and the library list.
struct EvaluationFigures {
  /// Methods measured (3, or 2 when LMA MG* has no weight left).
  int method_count = 0;
  /// MG, LMA MG, LMA MG* (the third unused when method_count is 2).
  std::array<MethodFigures, 3> methods;
  /// Chance level of the same-label share of the transitions taken.
  double chance = 0.0;
  /// 1 − passing LMA MG edges / passing MG edges (the paper's 3544 → 579).
  double edge_reduction = 0.0;
  /// The same over kept edges.
  double edge_reduction_kept = 0.0;
  /// 1 − passing LMA MG* edges / passing MG edges (0 without LMA MG*).
  double edge_reduction_lmamg27 = 0.0;
  /// Distinct labels, sorted.
  std::vector<std::string> label_names;
  /// Clips of each label.
  std::vector<int32_t> label_clips;
  /// Chance level of each label's edge share, (n_L − 1) / (n − 1).
  std::vector<double> label_chance;
  /// Label of each analysed clip (empty when unlabelled), in analysis order.
  std::vector<std::string> clip_labels;
  /// Clips without a label (file names).
  std::vector<std::string> unlabelled;
  /// CSV rows matching no clip.
  std::vector<std::string> unmatched_entries;
  /// Distance table labels no clip has.
  std::vector<std::string> unused_distance_labels;
  /// Where the distances came from ("0/1" for the default table).
  std::string distances;
  /// Runs per method and transitions per run measured.
  int runs = 0;
  /// See runs.
  int transitions = 0;
};

/// The figures of a finished evaluation with the labels and table it used (`runs` and
/// `transitions` copied from the input).
EvaluationFigures evaluation_figures(const Evaluation& evaluation, const ClipLabels& labels,
                                     const LabelCosts& costs, const LabelDistances& table, int runs,
                                     int transitions);

/// Mean and sample standard deviation (divisor n − 1; 0 for one value) of `values`.
std::pair<double, double> mean_and_sd(std::span<const double> values);

/// Builds the three graphs, runs R dances per method from common starts and scores them. Fails
/// on invalid inputs, when the graphs cannot be built or share no frame, or when a run fails;
/// messages name the library (or the example).
Result<Evaluation> run_evaluation(const EvaluationInput& input);

}  // namespace ks
