#pragma once
// A plan (core/io/plan_file, the format `synth --plan` reads) as the desktop program uses it:
// resolved against the composer's library by core/workflow/plan_setup (clip names to indices,
// style targets to style vectors, seconds to frames), with the dance's settings it carries
// (policy, seed, start, length, blend windows) and its start checked against the graph walked
// now. Label-free, as every plan.

#include "app/desktop/dance_composer.h"
#include "core/base/result.h"
#include "core/io/plan_file.h"
#include "core/synthesis/plan.h"
#include "core/workflow/plan_setup.h"

namespace ks::desktop {

/// A plan resolved against the composer's library.
struct DesktopPlan {
  /// The plan as written (or edited in the Plan panel).
  PlanSpec spec;
  /// What the composer reads (set with DanceComposer::set_plan).
  ComposePlan plan;
  /// The dance's settings: policy and seed (where the plan sets them), start, length, blend.
  PlanSettings settings;
};

/// Resolves `spec` against the library of `composer` (its analysis and the clips' joints) and
/// checks a start frame against the graph it walks. Errors name the plan and the field's JSON
/// pointer ("p.json: /schedule/0/clip: no clip named ..."); a composer without a library is an
/// error too.
Result<DesktopPlan> resolve_desktop_plan(const PlanSpec& spec, const DanceComposer& composer);

}  // namespace ks::desktop
