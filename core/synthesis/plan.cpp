#include "core/synthesis/plan.h"

#include <string>

#include "core/analysis/style_residual.h"

namespace ks {
namespace {

Status check_clip(int32_t clip, size_t clip_count, const std::string& field) {
  if (clip < 0 || static_cast<size_t>(clip) >= clip_count) {
    return Error{field + ": clip " + std::to_string(clip) + " is not in the library (" +
                 std::to_string(clip_count) + " clips)"};
  }
  return Ok{};
}

Status check_schedule(const ComposePlan& plan, size_t clip_count) {
  for (size_t i = 0; i < plan.schedule.size(); ++i) {
    const StyleTarget& t = plan.schedule[i];
    const std::string field = "schedule/" + std::to_string(i);
    if (t.frames < 1) return Error{field + ": a target must last at least one frame"};
    if (!t.own && t.style.rows() != 1) {
      return Error{field + ": a target needs one style row, got " + std::to_string(t.style.rows())};
    }
    if (t.clip != -1) {
      if (Status s = check_clip(t.clip, clip_count, field); !s) return s;
    }
  }
  return Ok{};
}

}  // namespace

Status validate_compose_plan(const ComposePlan& plan, std::span<const int32_t> frame_counts) {
  const size_t n = frame_counts.size();
  if (!plan.allowed.empty()) {
    if (plan.allowed.size() != n) {
      return Error{"include: " + std::to_string(plan.allowed.size()) + " flags for " +
                   std::to_string(n) + " clips"};
    }
    bool any = false;
    for (bool a : plan.allowed) any = any || a;
    if (!any) return Error{"include: every clip of the library is excluded"};
  }
  if (Status s = check_schedule(plan, n); !s) return s;
  for (size_t i = 0; i < plan.must.size(); ++i) {
    const PlanMust& p = plan.must[i];
    const std::string field = "must/" + std::to_string(i);
    if (Status s = check_clip(p.clip, n, field); !s) return s;
    if (!plan.allows(p.clip)) return Error{field + ": the clip is excluded"};
    if (!p.passage() && p.last == -1) continue;
    if (p.first < 0 || p.last < p.first || p.last >= frame_counts[static_cast<size_t>(p.clip)]) {
      return Error{field + ": frames " + std::to_string(p.first) + " to " + std::to_string(p.last) +
                   " are not inside the clip (" +
                   std::to_string(frame_counts[static_cast<size_t>(p.clip)]) + " frames)"};
    }
  }
  return Ok{};
}

Result<StyleVectors> mean_style(const StyleVectors& clip) {
  return clip_mean_style(clip);
}

}  // namespace ks
