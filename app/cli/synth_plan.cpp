#include "app/cli/synth_plan.h"

#include "core/io/plan_file.h"
#include "core/workflow/library_view.h"
#include "core/workflow/plan_setup.h"

namespace ks::cli {

Status read_synth_plan(const std::string& path, const ParsedArgs& parsed, SynthOptions& o) {
  Result<PlanSpec> spec = read_plan_file(path);
  if (!spec) return spec.error();
  // The command line's values replace the plan's, so the plan is checked as it will be used.
  DanceDurationOptions& dance = o.dance;
  if (parsed.get("--policy")) spec->policy = dance.policy.kind;
  if (parsed.get("--seed")) spec->seed = dance.policy.seed;
  if (parsed.get("--seconds") || parsed.get("--transitions")) {
    spec->seconds = dance.seconds;
    spec->transitions.reset();
    if (!dance.seconds) spec->transitions = dance.transitions;
  } else if (!spec->seconds && !spec->transitions) {
    spec->transitions = dance.transitions;  // synth's default length
  }
  if (parsed.get("--blend")) spec->blend = o.blend.window;
  Result<PlanSettings> settings = plan_settings(*spec);
  if (!settings) return settings.error();
  if (spec->policy) dance.policy.kind = settings->dance.policy.kind;
  if (spec->seed) dance.policy.seed = settings->dance.policy.seed;
  dance.seconds = settings->dance.seconds;
  dance.transitions = settings->dance.transitions;
  o.blend = settings->blend;
  o.plan = std::move(*spec);
  return Ok{};
}

Result<ComposePlan> resolve_synth_plan(const SynthOptions& o, const AnalysedLibrary& library,
                                       PolicyOptions& policy) {
  Result<ResolvedPlan> resolved = resolve_plan(*o.plan, library_view(library));
  if (!resolved) return resolved.error();
  policy.start_clip = resolved->settings.dance.policy.start_clip;
  policy.start_frame = resolved->settings.dance.policy.start_frame;
  return std::move(resolved->plan);
}

Status attach_plan(const ComposePlan& plan, const PlanSpec& spec, PolicyOptions& policy) {
  // The seam for the composer (policy `compose`), the one policy that reads a ComposePlan: it
  // becomes `if (policy.kind == PolicyKind::compose) { policy.plan = &plan; return Ok{}; }`.
  // The paper's policies read none of it, so a plan that asks for more than its settings is
  // refused rather than walked as if it asked for nothing.
  const char* asked = !plan.schedule.empty()                                    ? "/schedule"
                      : !spec.include.empty()                                   ? "/include"
                      : !spec.exclude.empty()                                   ? "/exclude"
                      : !plan.must_clips.empty() || !plan.must_passages.empty() ? "/must"
                                                                                : nullptr;
  if (asked == nullptr) return Ok{};
  return Error{plan_name(spec) + ": " + asked + ": the " + policy_name(policy.kind) +
               " policy does not follow a plan's schedule, clips or passages (only its seed, "
               "length, start and blends)"};
}

}  // namespace ks::cli
