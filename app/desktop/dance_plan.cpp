#include "app/desktop/dance_plan.h"

#include <string>

#include "core/workflow/library_view.h"

namespace ks::desktop {

Result<DesktopPlan> resolve_desktop_plan(const PlanSpec& spec, const DanceComposer& composer) {
  if (!composer.has_library()) return Error{plan_name(spec) + ": there is no analysed library yet"};
  const LibraryView library{"library", composer.analysis(), composer.guide().canonical()};
  Result<ResolvedPlan> resolved = resolve_plan(spec, library);
  if (!resolved) return resolved.error();
  const PolicyOptions& start = resolved->settings.dance.policy;
  // The graph follows the sliders, so only now can a start frame be checked against it.
  if (start.start_frame >= 0 && composer.has_graphs() &&
      !composer.walked().kept(start.start_clip, start.start_frame)) {
    return Error{plan_name(spec) + ": /start/frame: frame " + std::to_string(start.start_frame) +
                 " of clip \"" + spec.start->clip +
                 "\" is not in the graph at these thresholds (leave the frame out to let the rule "
                 "choose one)"};
  }
  return DesktopPlan{spec, std::move(resolved->plan), std::move(resolved->settings)};
}

}  // namespace ks::desktop
