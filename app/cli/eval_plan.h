#pragma once
// kinesphere-cli eval --plan P.json: the plan file read with the command line winning over it, as
// synth reads it (synth_plan.h), and what the report says of it: the schedule's targets, each
// method's plan adherence and targets on time, and why plan adherence is null when it is.

#include <string>

#include "app/cli/args.h"
#include "app/cli/eval_command.h"
#include "core/eval/evaluation.h"
#include "core/eval/style_labels.h"
#include "core/synthesis/plan.h"

namespace ks::cli {

/// Reads the plan file at `path` into o.plan and takes its policy, seed, length (seconds or
/// transitions) and blend window into `o` where the command line (`parsed`) gave none. Errors name
/// the file and the field.
Status read_eval_plan(const std::string& path, const ParsedArgs& parsed, EvalOptions& o);

/// Fills the report's plan figures: the targets of `plan` with the labels that score them, each
/// method's mean plan adherence and share of targets on time, and the note saying why plan
/// adherence is null where it is.
void describe_plan(const ComposePlan& plan, const ClipLabels& labels, EvalReport& report);

/// Prints the plan's lines of the table for people (nothing without a plan).
void print_plan_lines(const EvalOptions& options, const EvalReport& report);

}  // namespace ks::cli
