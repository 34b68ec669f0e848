#pragma once
// A plan file (core/io/plan_file) resolved against an analysed library: clip names become clip
// indices, style targets become one-row style vectors, seconds become frames at 30 fps and globs
// become allowed flags, into the composer's ComposePlan (core/synthesis/plan); and the dance's
// settings (policy, seed, start, length, blend windows) in the form the composer's callers take.
// Label-free: nothing here reads labels. Both front ends resolve plans this way.
//
// Sections: settings, resolution.
//
// Style targets. A clip target is the mean of the clip's window style vectors (mean_style), as
// the style guide builds them: LMA features scaled with the library's frozen statistics. An
// example is read as the analysis read the library (load_example) and scored with the same
// statistics. "own" is left for the composer, which takes the start clip's mean style.
//
// Durations. A target of S seconds holds round(30 S) frames (at least one, else an error). With
// `seconds` the dance has round(30 seconds) frames; a schedule longer than the dance is cut at
// its end: the target the dance ends in is shortened to the frames left, and a target that
// would start at or after the end is an error, since it would get no time at all. A schedule
// shorter than the dance: its last target holds to the end. With `transitions` the dance's
// length is known only once composed, so the targets keep their frames.
//
// Clips. `include` globs (fnmatch, over clip names) keep the clips they match (every clip when
// there are none), then `exclude` globs drop theirs; a glob that matches no clip is an error (a
// typo would otherwise change the dance silently). The start clip and the must clips must
// remain; a target clip may be excluded (its style is followed without playing it).
//
// Errors name the plan and the field's JSON pointer:
// "p.json: /schedule/0/clip: no clip named "x" in the library".

#include <cstdint>

#include "core/base/result.h"
#include "core/io/plan_file.h"
#include "core/synthesis/plan.h"
#include "core/synthesis/transition_blend.h"
#include "core/workflow/dance_duration.h"
#include "core/workflow/library_view.h"

namespace ks {

// ---- Settings ---------------------------------------------------------------------------------

/// What a plan sets besides the ComposePlan.
struct PlanSettings {
  /// The policy's kind and seed, its start (start_clip and start_frame −1 where the plan leaves
  /// them to the policy) and the dance's length; the other policy options are the defaults.
  DanceDurationOptions dance;
  /// The dance's blend window and single cuts' (numbered from 0 here, from 1 in the file).
  BlendOptions blend;
};

/// The settings that need no library: policy, seed, length and blend windows (the start stays
/// −1). Fails on a plan that reading would refuse (validate_plan), a length beyond the dance's
/// limits (a day, kMaxDanceTransitions) and a cut blend beyond the dance's cuts.
Result<PlanSettings> plan_settings(const PlanSpec& plan);

// ---- Resolution -------------------------------------------------------------------------------

/// A plan resolved against one library.
struct ResolvedPlan {
  /// What the composer reads (validated against the library's frame counts).
  ComposePlan plan;
  /// The dance's settings, with the start clip and frame resolved.
  PlanSettings settings;
};

/// Resolves `plan` (checked as plan_settings checks it) against `library`: its analysis (clips,
/// recipe, frozen statistics) and, when the schedule names a library clip, its canonical motions.
/// Fails, naming the field, on an unknown or ambiguous clip name, an unreadable or too short
/// example, a library without style statistics for a style target, a target shorter than a frame or
/// starting after the dance's end, a start frame or passage outside its clip, a glob that matches
/// no clip, globs that leave no clip or exclude the start or a must clip, and a cut blend beyond
/// the dance's cuts.
Result<ResolvedPlan> resolve_plan(const PlanSpec& plan, const LibraryView& library);

}  // namespace ks
