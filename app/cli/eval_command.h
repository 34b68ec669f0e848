#pragma once
// kinesphere-cli eval, as its three steps: the options it reads, the report its run makes (the
// paper's evaluation of MG, LMA MG and LMA MG* on an analysed library, LMA_SPEC §10) and the
// printing of that report as JSON or as a table.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/cli/command_steps.h"
#include "app/cli/eval_music.h"
#include "core/eval/evaluation.h"
#include "core/eval/style_rank.h"
#include "core/graph/motion_graph.h"
#include "core/io/plan_file.h"
#include "core/synthesis/policy.h"
#include "core/workflow/evaluation_setup.h"

namespace ks::cli {

/// What `eval` was asked to do.
struct EvalOptions {
  /// Path of the analysed library (.ksa).
  std::string library;
  /// The label spec and distance table.
  LabelSourceOptions labels;
  /// The example and its expected labels, if any.
  EvaluationSetupOptions example;
  /// Thresholds and weights of the three graphs.
  GraphParams params;
  /// The walking rule, its beam width and minimum segment length.
  PolicyOptions policy;
  /// How the policy is walked: the product's rules or the paper's (§5.3 as written).
  EvaluationProtocol protocol = EvaluationProtocol::product;
  /// Runs per method.
  int64_t runs = 3;
  /// Transitions per run (unless `seconds` is set).
  int64_t transitions = 1000;
  /// The runs' length in seconds, from a plan that gives one (when --transitions does not
  /// replace it); `transitions` is then not read.
  std::optional<double> seconds;
  /// The plan every run follows (--plan), with the command line's settings in place of its own.
  std::optional<PlanSpec> plan;
  /// Seed of run 0.
  int64_t seed = 1;
  /// Blend window of the smoothness figure, frames.
  int64_t blend = 10;
  /// Threads of the shared pool (0: leave it as it is).
  int64_t threads = 0;
  /// Print JSON instead of the table.
  bool json = false;
  /// The track the runs on music are composed on (--music), with its options.
  std::optional<MusicRequest> music;
};

/// One target of the plan's schedule, as the report names it.
struct EvalPlanTarget {
  /// What the target was made from (StyleTarget::name).
  std::string name;
  /// Dance frame from which it holds.
  int64_t from_frame = 0;
  /// Dance frames it holds (the last target holds on to the dance's end).
  int64_t frames = 0;
  /// The label that scores it: its clip's, or empty for an example outside the library, a clip
  /// without a label and `own` (whose label is each run's start clip's).
  std::string label;
  /// Whether the target is the start's own style.
  bool own = false;
};

/// What `eval` measured, with what the printout names.
struct EvalReport {
  /// Where the library was read from.
  std::string library;
  /// Names of the library's clips, in analysis order.
  std::vector<std::string> clip_names;
  /// The clips' labels.
  ClipLabels labels;
  /// The example's expected labels (with an example).
  std::optional<LabelSchedule> schedule;
  /// Frames of the example (0 without one).
  int64_t example_frames = 0;
  /// The evaluation itself.
  Evaluation evaluation;
  /// Its summary figures (chance, edge reductions, label reports).
  EvaluationFigures figures;
  /// 1 − LMA MG / MG candidate transitions along the first stretch of MG's run 0.
  double stretch_reduction = 0.0;
  /// 95th percentile of the velocity changes inside clips, per frame.
  double clip_p95 = 0.0;
  /// 95th percentile of the clips' largest changes over blend + 2 frames.
  double clip_window_p95 = 0.0;
  /// Mean and sample standard deviation of each method's by-example divergence.
  std::array<std::pair<double, double>, 3> divergence{};
  /// How S to each clip's mean style ranks the windows of its label (core/eval/style_rank.h).
  StyleRank style_rank;
  /// The same in the composer's movement-normalised space (StyleTargetSpace::residual).
  StyleRank style_rank_residual;
  /// With --plan: its schedule's targets.
  std::vector<EvalPlanTarget> plan_targets;
  /// With --plan: each method's plan adherence, mean over runs (none when no frame was scored).
  std::array<std::optional<double>, 3> plan_adherence{};
  /// With --plan: each method's share of schedule targets reached on time (none without any).
  std::array<std::optional<double>, 3> targets_on_time{};
  /// With --plan: why plan adherence is null, or empty when every method has one.
  std::string plan_note;
  /// With --music: the figures on the music.
  std::optional<EvalMusic> music;
};

/// Reads the arguments of `eval`; a failure is a usage error (exit 2).
Outcome<EvalOptions> parse_eval_options(const Args& args);

/// Reads the labels, opens the library, sets up and runs the evaluation.
Outcome<EvalReport> run_eval(const EvalOptions& options);

/// Prints the report on stdout: one JSON object, or the table for people.
void print_eval(const EvalOptions& options, const EvalReport& report);

/// The report as one line of JSON (see print_eval).
std::string eval_json(const EvalOptions& options, const EvalReport& report);

}  // namespace ks::cli
