#pragma once
// kinesphere-cli synth --plan P.json: the plan file read with the command line winning over it,
// then resolved against the opened library and handed to the policy.

#include <string>

#include "app/cli/args.h"
#include "app/cli/synth_command.h"
#include "core/graph/motion_graph.h"
#include "core/io/analysed_library.h"
#include "core/synthesis/plan.h"
#include "core/workflow/library_view.h"

namespace ks::cli {

/// Reads the plan file at `path` and merges it with a command's settings: where the command line
/// (`parsed`) gave --policy, --seed, --seconds or --transitions, or --blend, the values in `dance`
/// and `blend` replace the plan's; elsewhere the plan's go into `dance` and `blend`, and a plan
/// without a length takes dance's. The command line wins. The plan's per-cut blends always apply,
/// and the plan is checked with the length the dance will have. Errors name the file and the
/// field.
Result<PlanSpec> read_plan_settings(const std::string& path, const ParsedArgs& parsed,
                                    DanceDurationOptions& dance, BlendOptions& blend);

/// read_plan_settings for synth: the plan into o.plan, its settings into o.dance and o.blend.
Status read_synth_plan(const std::string& path, const ParsedArgs& parsed, SynthOptions& o);

/// Resolves `spec` against `library` into `plan`, sets the start clip and frame of `policy` from
/// it and hands `plan` to the policy (attach_plan). Errors name the plan file and the field.
Status apply_plan(const PlanSpec& spec, const LibraryView& library, ComposePlan& plan,
                  PolicyOptions& policy);

/// apply_plan for synth, where a start frame must also be a frame of `graph`.
Status apply_synth_plan(const PlanSpec& spec, const AnalysedLibrary& library,
                        const MotionGraph& graph, ComposePlan& plan, PolicyOptions& policy);

/// Hands `plan` to `policy` (which must not outlive it): refused, naming the plan's field, when
/// the plan asks for what the policy does not read.
Status attach_plan(const ComposePlan& plan, const PlanSpec& spec, PolicyOptions& policy);

}  // namespace ks::cli
