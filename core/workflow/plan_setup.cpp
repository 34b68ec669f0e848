#include "core/workflow/plan_setup.h"

#include <fnmatch.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "core/analysis/style_library.h"
#include "core/io/json_fields.h"
#include "core/workflow/example_motion.h"

namespace ks {
namespace {

// Frames of a schedule target of `seconds` seconds at 30 fps.
int64_t target_frames(double seconds) {
  return std::llround(seconds * 30.0);
}

// Seconds for messages, to the millisecond ("86400", "0.5", "40.033").
std::string seconds_text(double seconds) {
  char text[48];
  std::snprintf(text, sizeof text, "%.3f", seconds);
  std::string out = text;
  while (out.back() == '0') out.pop_back();
  if (out.back() == '.') out.pop_back();
  return out;
}

// Frames as seconds for messages.
std::string as_seconds(int64_t frames) {
  return seconds_text(static_cast<double>(frames) / 30.0);
}

// ---- Settings ---------------------------------------------------------------------------------

Status read_length(const PlanSpec& plan, DanceDurationOptions& dance) {
  if (plan.seconds) {
    if (*plan.seconds > kMaxDanceSeconds) {
      return field_error("/seconds", "a dance lasts at most a day (" +
                                         seconds_text(kMaxDanceSeconds) + " s), got " +
                                         seconds_text(*plan.seconds));
    }
    dance.seconds = *plan.seconds;
  }
  if (plan.transitions) {
    if (*plan.transitions > kMaxDanceTransitions) {
      return field_error("/transitions",
                         "a dance has at most " + std::to_string(kMaxDanceTransitions) +
                             " transitions, got " + std::to_string(*plan.transitions));
    }
    dance.transitions = *plan.transitions;
  }
  return Ok{};
}

Status read_cut_blends(const PlanSpec& plan, BlendOptions& blend) {
  for (size_t k = 0; k < plan.cut_blends.size(); ++k) {
    const PlanCutBlendSpec& b = plan.cut_blends[k];
    if (plan.transitions && b.cut > *plan.transitions) {
      return field_error(json_child(json_child("/cut_blends", k), "cut"),
                         "the dance has " + std::to_string(*plan.transitions) +
                             " cuts, so no cut " + std::to_string(b.cut));
    }
    blend.cuts.push_back({b.cut - 1, b.frames});
  }
  if (Status s = validate_blend_options(blend); !s) {
    return field_error("/cut_blends", s.error().message);
  }
  return Ok{};
}

// ---- Clips ------------------------------------------------------------------------------------

// The clip called `name`; an error at `pointer` when no clip or several have that name.
Result<int32_t> find_clip(const CachedAnalysis& a, const std::string& name,
                          const std::string& pointer) {
  std::vector<size_t> found;
  for (size_t c = 0; c < a.clips.size(); ++c) {
    if (a.clips[c].name == name) found.push_back(c);
  }
  if (found.empty()) return field_error(pointer, "no clip named \"" + name + "\" in the library");
  if (found.size() > 1) {
    return field_error(pointer, std::to_string(found.size()) + " clips are named \"" + name +
                                    "\" (" + a.clips[found[0]].path + ", " +
                                    a.clips[found[1]].path + "); rename one");
  }
  return static_cast<int32_t>(found[0]);
}

// Checks that `frame` is a frame of `clip`.
Status check_frame(const CachedAnalysis& a, int32_t clip, int32_t frame,
                   const std::string& pointer) {
  const LibraryClip& c = a.clips[static_cast<size_t>(clip)];
  if (frame < c.frames) return Ok{};
  return field_error(pointer, "frame " + std::to_string(frame) + " is outside clip \"" + c.name +
                                  "\" (" + std::to_string(c.frames) + " frames, 0 to " +
                                  std::to_string(c.frames - 1) + ")");
}

bool matches(const std::string& glob, const std::string& name) {
  return fnmatch(glob.c_str(), name.c_str(), 0) == 0;
}

// Why the plan's globs leave `name` out ("excluded by /exclude/1"), or "" when they keep it.
std::string exclusion(const PlanSpec& plan, const std::string& name) {
  for (size_t k = 0; k < plan.exclude.size(); ++k) {
    if (matches(plan.exclude[k], name)) return "excluded by " + json_child("/exclude", k);
  }
  const bool included =
      plan.include.empty() || std::any_of(plan.include.begin(), plan.include.end(),
                                          [&](const std::string& g) { return matches(g, name); });
  return included ? "" : "matched by no /include glob";
}

// The allowed flags of the plan's globs (empty without globs).
Result<std::vector<bool>> allowed_clips(const PlanSpec& plan, const CachedAnalysis& a) {
  for (const auto* globs : {&plan.include, &plan.exclude}) {
    const std::string list = globs == &plan.include ? "/include" : "/exclude";
    for (size_t k = 0; k < globs->size(); ++k) {
      const std::string& g = (*globs)[k];
      if (std::none_of(a.clips.begin(), a.clips.end(),
                       [&](const LibraryClip& c) { return matches(g, c.name); })) {
        return field_error(json_child(list, k), "\"" + g + "\" matches no clip of the library");
      }
    }
  }
  std::vector<bool> allowed;
  if (plan.include.empty() && plan.exclude.empty()) return allowed;
  for (const LibraryClip& c : a.clips) allowed.push_back(exclusion(plan, c.name).empty());
  if (std::none_of(allowed.begin(), allowed.end(), [](bool b) { return b; })) {
    return field_error(plan.exclude.empty() ? "/include" : "/exclude",
                       "no clip of the library is left to play");
  }
  return allowed;
}

// A clip that must be played (the start, a must clip): an error when the globs leave it out.
Status check_playable(const PlanSpec& plan, const CachedAnalysis& a, int32_t clip,
                      const std::string& pointer, const char* role) {
  const std::string& name = a.clips[static_cast<size_t>(clip)].name;
  const std::string why = exclusion(plan, name);
  if (why.empty()) return Ok{};
  return field_error(pointer, std::string(role) + " \"" + name + "\" is " + why);
}

// ---- Style targets ----------------------------------------------------------------------------

Status check_style_stage(const LibraryView& library, const std::string& pointer) {
  if (library.analysis->style_stats.window_count > 0) return Ok{};
  return field_error(pointer, library.name +
                                  " has no style statistics (analysed with --no-style); a style "
                                  "target needs them");
}

// The mean style of library clip `clip`, its windows scored as the style guide scores them.
Result<StyleVectors> clip_style(const LibraryView& library, int32_t clip,
                                const std::string& pointer) {
  if (Status s = check_style_stage(library, pointer); !s) return s.error();
  if (library.canonical.size() != library.analysis->clips.size()) {
    return field_error(pointer, library.name + " was opened without its motions");
  }
  // Each clip's vectors depend only on the clip and the frozen statistics, so one clip alone
  // gives the rows the whole library's guide has.
  Result<std::vector<StyleVectors>> v = library_style_vectors(
      library.canonical.subspan(static_cast<size_t>(clip), 1), library.analysis->style_stats);
  if (!v) return field_error(pointer, v.error().message);
  return mean_style(v->front());
}

// The mean style of an example BVH, read as the analysis read the library.
Result<StyleVectors> example_style(const PlanSpec& plan, const PlanTargetSpec& target,
                                   const LibraryView& library, const std::string& pointer) {
  if (Status s = check_style_stage(library, pointer); !s) return s.error();
  const std::string path = plan_example_path(plan, target);
  Result<CanonicalMotion> motion = load_example(library.analysis->recipe, ExampleOptions{path});
  if (!motion) return field_error(pointer, motion.error().message);
  LibraryStyle frozen;
  frozen.stats = library.analysis->style_stats;
  Result<StyleVectors> v = score_example(*motion, frozen);
  if (!v) return field_error(pointer, path + ": " + v.error().message);
  return mean_style(*v);
}

Result<StyleTarget> resolve_target(const PlanSpec& plan, size_t k, const LibraryView& library) {
  const PlanTargetSpec& t = plan.schedule[k];
  const std::string ptr = json_child("/schedule", k);
  StyleTarget out;
  out.frames = target_frames(t.seconds);
  if (out.frames < 1) {
    return field_error(json_child(ptr, "seconds"),
                       seconds_text(t.seconds) + " s is shorter than one frame (1/30 s)");
  }
  Result<StyleVectors> style = StyleVectors{};
  if (t.kind == PlanTargetKind::own) {
    out.name = "own style";
    out.own = true;
  } else if (t.kind == PlanTargetKind::clip) {
    const std::string cp = json_child(ptr, "clip");
    Result<int32_t> clip = find_clip(*library.analysis, t.source, cp);
    if (!clip) return clip.error();
    out.name = "clip " + t.source;
    out.clip = *clip;
    style = clip_style(library, *clip, cp);
  } else {
    out.name = "example " + t.source;
    style = example_style(plan, t, library, json_child(ptr, "example"));
  }
  if (!style) return style.error();
  out.style = std::move(*style);
  return out;
}

// The schedule, cut at the dance's end when its length in frames is known.
Status resolve_schedule(const PlanSpec& plan, const LibraryView& library, ComposePlan& out) {
  const int64_t dance = plan.seconds ? dance_frames(*plan.seconds) : -1;  // -1: not known
  int64_t start = 0;
  for (size_t k = 0; k < plan.schedule.size(); ++k) {
    Result<StyleTarget> t = resolve_target(plan, k, library);
    if (!t) return t.error();
    if (dance >= 0 && start >= dance) {
      return field_error(json_child("/schedule", k),
                         "starts at " + as_seconds(start) + " s, when the " + as_seconds(dance) +
                             " s dance is over (the schedule is longer than the dance)");
    }
    if (dance >= 0) t->frames = std::min(t->frames, dance - start);
    start += t->frames;
    out.schedule.push_back(std::move(*t));
  }
  return Ok{};
}

// ---- Start and must ---------------------------------------------------------------------------

Status resolve_start(const PlanSpec& plan, const CachedAnalysis& a, PolicyOptions& policy) {
  if (!plan.start) return Ok{};
  Result<int32_t> clip = find_clip(a, plan.start->clip, "/start/clip");
  if (!clip) return clip.error();
  if (Status s = check_playable(plan, a, *clip, "/start/clip", "the start clip"); !s) return s;
  policy.start_clip = *clip;
  if (plan.start->frame) {
    if (Status s = check_frame(a, *clip, *plan.start->frame, "/start/frame"); !s) return s;
    policy.start_frame = *plan.start->frame;
  }
  return Ok{};
}

Status resolve_must(const PlanSpec& plan, const CachedAnalysis& a, ComposePlan& out) {
  for (size_t k = 0; k < plan.must.size(); ++k) {
    const PlanMustSpec& m = plan.must[k];
    const std::string ptr = json_child("/must", k);
    Result<int32_t> clip = find_clip(a, m.clip, json_child(ptr, "clip"));
    if (!clip) return clip.error();
    if (Status s = check_playable(plan, a, *clip, json_child(ptr, "clip"), "the must clip"); !s) {
      return s;
    }
    const std::string name = ptr + " (" + m.clip;
    if (!m.frames) {
      out.must.push_back(must_clip(*clip, name + ")"));
      continue;
    }
    for (auto [frame, key] : {std::pair{m.frames->from, "from"}, std::pair{m.frames->to, "to"}}) {
      if (Status s = check_frame(a, *clip, frame, json_child(ptr, key)); !s) return s;
    }
    out.must.push_back(must_passage(*clip, m.frames->from, m.frames->to,
                                    name + ", frames " + std::to_string(m.frames->from) + " to " +
                                        std::to_string(m.frames->to) + ")"));
  }
  return Ok{};
}

// The settings, with errors that do not yet name the plan.
Result<PlanSettings> settings_of(const PlanSpec& plan) {
  PlanSettings out;
  if (plan.policy) out.dance.policy.kind = *plan.policy;
  if (plan.seed) out.dance.policy.seed = *plan.seed;
  if (Status s = read_length(plan, out.dance); !s) return s.error();
  if (plan.blend) out.blend.window = *plan.blend;
  if (Status s = read_cut_blends(plan, out.blend); !s) return s.error();
  return out;
}

Result<ResolvedPlan> resolve(const PlanSpec& plan, const LibraryView& library) {
  Result<PlanSettings> settings = settings_of(plan);
  if (!settings) return settings.error();
  ResolvedPlan out{{}, std::move(*settings)};
  const CachedAnalysis& a = *library.analysis;
  Result<std::vector<bool>> allowed = allowed_clips(plan, a);
  if (!allowed) return allowed.error();
  out.plan.allowed = std::move(*allowed);
  if (Status s = resolve_start(plan, a, out.settings.dance.policy); !s) return s.error();
  if (Status s = resolve_schedule(plan, library, out.plan); !s) return s.error();
  if (Status s = resolve_must(plan, a, out.plan); !s) return s.error();
  std::vector<int32_t> frame_counts;
  for (const LibraryClip& c : a.clips) frame_counts.push_back(c.frames);
  if (Status s = validate_compose_plan(out.plan, frame_counts); !s) {
    return Error{"internal error: " + s.error().message};
  }
  return out;
}

// The result, its error prefixed with the plan's name.
template <class T>
Result<T> named(const PlanSpec& plan, Result<T> r) {
  if (!r) return Error{plan_name(plan) + ": " + r.error().message};
  return r;
}

}  // namespace

Result<PlanSettings> plan_settings(const PlanSpec& plan) {
  if (Status s = validate_plan(plan); !s) return s.error();
  return named(plan, settings_of(plan));
}

Result<ResolvedPlan> resolve_plan(const PlanSpec& plan, const LibraryView& library) {
  if (Status s = validate_plan(plan); !s) return s.error();
  if (library.analysis == nullptr) return Error{plan_name(plan) + ": there is no library"};
  return named(plan, resolve(plan, library));
}

}  // namespace ks
