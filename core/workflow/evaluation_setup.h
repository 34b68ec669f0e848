#pragma once
// Everything the paper's evaluation (core/eval/evaluation.h) reads besides its sliders and run
// counts, gathered the same way for both front ends: the label rule and distance table (read
// first, before any library, so a bad file is said before the long work), then, on an analysed
// library, the clips' labels and their costs, the optional example with its expected labels over
// time, and the style guide.

#include <optional>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/eval/evaluation.h"
#include "core/eval/label_distance.h"
#include "core/eval/metrics.h"
#include "core/eval/style_labels.h"
#include "core/motion/canonical_motion.h"
#include "core/synthesis/style_guide.h"
#include "core/workflow/library_view.h"

namespace ks {

/// Where an evaluation's labels come from.
struct LabelSourceOptions {
  /// The label spec: `regex:PATTERN`, or the path of a `file,label` CSV.
  std::string label_spec;
  /// Path of a label distance CSV matrix; empty for 0 (same label) / 1 (different).
  std::string distances_path;
};

/// The label rule and distance table, read and checked but not yet applied to any clip.
struct LabelSources {
  /// The spec the rule was parsed from (quoted in messages).
  std::string spec;
  /// The parsed rule.
  LabelRule rule;
  /// The distance table read from distances_path, or nothing for the 0/1 table.
  std::optional<LabelDistances> distances;
};

/// Parses the label spec and reads the distance table. Errors are the rule's (bad regex, CSV
/// file:line) or the table's (file:line).
Result<LabelSources> read_label_sources(const LabelSourceOptions& options);

/// What else an evaluation follows.
struct EvaluationSetupOptions {
  /// The example BVH the by-example divergence follows (and the guided policies), or none.
  std::optional<std::string> example_path;
  /// The example's expected labels: a schedule `label@frame,…` or a label spec applied to the
  /// example's file name; none applies the library's rule to the example's file name.
  std::optional<std::string> example_labels;
};

/// Which part of make_evaluation_setup failed, so that a front end can tell a mistyped schedule
/// (a usage error) from an unreadable file.
enum class EvaluationSetupStep {
  /// Nothing failed.
  none,
  /// The library's labels or their costs.
  labels,
  /// Reading the example, or labelling it by a rule.
  example,
  /// A written schedule that does not fit the library's labels.
  schedule,
  /// The style guide.
  guide,
};

/// The owned inputs of one evaluation; input() lends them to run_evaluation.
struct EvaluationSetup {
  /// Labels of the library's clips.
  ClipLabels labels;
  /// The distance table used (the 0/1 table when none was read).
  LabelDistances distances;
  /// Clip labels with their distance matrix.
  LabelCosts costs;
  /// Frames at 30 fps of each clip, in analysis order.
  std::vector<int32_t> frame_counts;
  /// The example's canonical joints, when one is followed.
  std::optional<CanonicalMotion> example;
  /// The example's expected labels over time (with the example).
  std::optional<LabelSchedule> schedule;
  /// The example's name in messages (its path; empty without an example).
  std::string example_name;
  /// Style guide of the library and the example (borrows the library's canonical joints).
  StyleGuide guide;

  /// An evaluation input reading this setup and `library` (candidates, frame counts, canonical
  /// joints, guide, costs, example and names); the caller sets the sliders, policy, run counts,
  /// pool, progress and cancel flag. Both must outlive the input.
  EvaluationInput input(const LibraryView& library) const;
};

/// Labels the library's clips with the sources' rule (failing when it labels none), makes their
/// costs, reads the example and its schedule when asked and makes the style guide. Messages name
/// the library or the example; `failed`, when given, receives the step that failed.
Result<EvaluationSetup> make_evaluation_setup(const LabelSources& sources,
                                              const LibraryView& library,
                                              const EvaluationSetupOptions& options,
                                              EvaluationSetupStep* failed = nullptr);

}  // namespace ks
