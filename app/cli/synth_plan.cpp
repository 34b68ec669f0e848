#include "app/cli/synth_plan.h"

#include "core/io/plan_file.h"
#include "core/workflow/plan_setup.h"

namespace ks::cli {

Result<PlanSpec> read_plan_settings(const std::string& path, const ParsedArgs& parsed,
                                    DanceDurationOptions& dance, BlendOptions& blend) {
  Result<PlanSpec> spec = read_plan_file(path);
  if (!spec) return spec.error();
  // The command line's values replace the plan's, so the plan is checked as it will be used.
  if (parsed.get("--policy")) spec->policy = dance.policy.kind;
  if (parsed.get("--seed")) spec->seed = dance.policy.seed;
  if (parsed.get("--seconds") || parsed.get("--transitions")) {
    spec->seconds = dance.seconds;
    spec->transitions.reset();
    if (!dance.seconds) spec->transitions = dance.transitions;
  } else if (!spec->seconds && !spec->transitions) {
    spec->transitions = dance.transitions;  // the command's default length
  }
  if (parsed.get("--blend")) spec->blend = blend.window;
  Result<PlanSettings> settings = plan_settings(*spec);
  if (!settings) return settings.error();
  if (spec->policy) dance.policy.kind = settings->dance.policy.kind;
  if (spec->seed) dance.policy.seed = settings->dance.policy.seed;
  dance.seconds = settings->dance.seconds;
  dance.transitions = settings->dance.transitions;
  blend = settings->blend;
  return spec;
}

Status read_synth_plan(const std::string& path, const ParsedArgs& parsed, SynthOptions& o) {
  Result<PlanSpec> spec = read_plan_settings(path, parsed, o.dance, o.blend);
  if (!spec) return spec.error();
  o.plan = std::move(*spec);
  return Ok{};
}

Status apply_plan(const PlanSpec& spec, const LibraryView& library, ComposePlan& plan,
                  PolicyOptions& policy) {
  Result<ResolvedPlan> resolved = resolve_plan(spec, library);
  if (!resolved) return resolved.error();
  policy.start_clip = resolved->settings.dance.policy.start_clip;
  policy.start_frame = resolved->settings.dance.policy.start_frame;
  plan = std::move(resolved->plan);
  return attach_plan(plan, spec, policy);
}

Status apply_synth_plan(const PlanSpec& spec, const AnalysedLibrary& library,
                        const MotionGraph& graph, ComposePlan& plan, PolicyOptions& policy) {
  if (Status s = apply_plan(spec, library_view(library), plan, policy); !s) return s;
  // The graph depends on the sliders, so only here can a start frame be checked against it.
  if (policy.start_frame >= 0 && !graph.kept(policy.start_clip, policy.start_frame)) {
    return Error{plan_name(spec) + ": /start/frame: frame " + std::to_string(policy.start_frame) +
                 " of clip \"" + spec.start->clip + "\" is not in the " +
                 graph_method_name(graph.params.method) +
                 " graph at these thresholds (leave the frame out to let the policy choose one)"};
  }
  return Ok{};
}

Status attach_plan(const ComposePlan& plan, const PlanSpec& spec, PolicyOptions& policy) {
  // Every policy keeps out of the clips a plan excludes; only compose follows its style schedule
  // and plays its must-appear clips and passages, so a plan that asks another policy for them is
  // refused rather than walked as if it asked for nothing.
  const char* asked = policy.kind == PolicyKind::compose ? nullptr
                      : !plan.must.empty()               ? "/must"
                      : !plan.schedule.empty()           ? "/schedule"
                                                         : nullptr;
  if (asked != nullptr) {
    return Error{plan_name(spec) + ": " + asked + ": the " + policy_name(policy.kind) +
                 " policy does not compose " +
                 (asked[1] == 'm' ? "must-appear clips and passages" : "a style schedule") +
                 " (the compose policy does)"};
  }
  policy.plan = &plan;
  return Ok{};
}

}  // namespace ks::cli
