#pragma once
// kinesphere-cli synth --plan P.json: the plan file read with the command line winning over it,
// then resolved against the opened library and handed to the policy.

#include <string>

#include "app/cli/args.h"
#include "app/cli/synth_command.h"
#include "core/io/analysed_library.h"
#include "core/synthesis/plan.h"

namespace ks::cli {

/// Reads the plan file at `path` into o.plan and takes its policy, seed, length and blend
/// windows into `o` where the command line (`parsed`) gave none: the command line wins. The
/// plan's per-cut blends always apply, and the plan is checked with the length the dance will
/// have. Errors name the file and the field.
Status read_synth_plan(const std::string& path, const ParsedArgs& parsed, SynthOptions& o);

/// Resolves o.plan against `library`, sets the start clip and frame of `policy` from it, and
/// returns what the composer reads. Errors name the file and the field, including a plan whose
/// schedule, globs or must clips the policy would not follow.
Result<ComposePlan> resolve_synth_plan(const SynthOptions& o, const AnalysedLibrary& library,
                                       PolicyOptions& policy);

/// Hands `plan` to `policy` (which must outlive neither): refused, naming the plan's field, when
/// the plan asks for what the policy does not read.
Status attach_plan(const ComposePlan& plan, const PlanSpec& spec, PolicyOptions& policy);

}  // namespace ks::cli
