#pragma once
// The plan file (JSON): what a choreographer asks of a dance, by name, before it meets a library.
// core/workflow/plan_setup resolves it against an analysed library into the composer's
// ComposePlan (core/synthesis/plan.h) and the dance's settings; `synth --plan P.json` reads it,
// and the desktop program's Plan panel opens and saves it.
//
// Sections: the model, reading, writing.
//
// The format, every key optional (a schedule entry needs `seconds`, and exactly one of `clip`,
// `example` and `own`):
//
//   {"version": 1, "seconds": 120, "seed": 1, "policy": "highest",
//    "start": {"clip": "NAME", "frame": 0},
//    "schedule": [{"clip": "NAME", "seconds": 60}, {"example": "dir/take.bvh", "seconds": 40},
//                 {"own": true, "seconds": 20}],
//    "include": ["glob"], "exclude": ["glob"],
//    "must": [{"clip": "NAME"}, {"clip": "NAME", "from": 0, "to": 120}],
//    "blend": 10, "cut_blends": [{"cut": 3, "frames": 20}]}
//
// Clip names are file names without extension, as the library lists them; globs are fnmatch
// patterns over those names. `transitions` (a number of cuts) may stand instead of `seconds`.
// Frames are library frames at 30 fps; a passage's `to` is its last frame (inclusive). Cuts are
// numbered from 1, as the timeline shows them. An example path is relative to the plan file's
// folder.
//
// Reading validates every field: a wrong type, a value out of range, an unknown key or a
// contradiction is an Error naming the file and the field's JSON pointer
// ("p.json: /schedule/1/seconds: expected a number > 0, got 0"). Names are checked against a
// library only when the plan is resolved.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/synthesis/policy.h"

namespace ks {

/// Format version written by this build; files with a higher version are refused.
inline constexpr int kPlanFormatVersion = 1;

// ---- The model --------------------------------------------------------------------------------

/// Where the dance starts.
struct PlanStartSpec {
  /// Library clip, by name (non-empty).
  std::string clip;
  /// Start frame (30 fps), or none for the policy's choice within the clip.
  std::optional<int32_t> frame;
  /// Whether both say the same.
  bool operator==(const PlanStartSpec&) const = default;
};

/// What a schedule entry's style is taken from.
enum class PlanTargetKind {
  /// A library clip's mean style.
  clip,
  /// An example BVH file outside the library, read as the analysis read the library.
  example,
  /// The start's own style.
  own,
};

/// One entry of the style schedule.
struct PlanTargetSpec {
  /// What the style is taken from.
  PlanTargetKind kind = PlanTargetKind::own;
  /// The clip's name (clip), or the example's path as written (example; relative to the plan
  /// file's folder); empty for own.
  std::string source;
  /// How long the target holds, seconds (> 0).
  double seconds = 0.0;
  /// Whether both say the same.
  bool operator==(const PlanTargetSpec&) const = default;
};

/// A passage's frames: `from` … `to`, inclusive, at 30 fps.
struct PlanFrames {
  /// First frame (≥ 0).
  int32_t from = 0;
  /// Last frame (≥ from).
  int32_t to = 0;
  /// Whether both name the same frames.
  bool operator==(const PlanFrames&) const = default;
};

/// A clip that must appear, or a passage of it that must appear whole.
struct PlanMustSpec {
  /// Library clip, by name (non-empty).
  std::string clip;
  /// The passage, or none when the clip must merely appear.
  std::optional<PlanFrames> frames;
  /// Whether both say the same.
  bool operator==(const PlanMustSpec&) const = default;
};

/// A blend length for one cut.
struct PlanCutBlendSpec {
  /// The cut, numbered from 1 (the timeline's "Cut 1" is the dance's first transition).
  int32_t cut = 1;
  /// Blend window, frames (1 … 60, as BlendOptions).
  int frames = 10;
  /// Whether both say the same.
  bool operator==(const PlanCutBlendSpec&) const = default;
};

/// A plan file as plain data. Every field is optional; an empty plan asks for nothing.
struct PlanSpec {
  /// The file the plan was read from or saved to: messages name it and relative example paths
  /// are read from its folder; empty for a plan not yet saved (examples then relative to the
  /// working folder, messages say "plan").
  std::string path;
  /// The dance's length in seconds (> 0); at most one of seconds and transitions.
  std::optional<double> seconds;
  /// The dance's length as a number of cuts (≥ 0).
  std::optional<int32_t> transitions;
  /// Seed of the policy's random choices.
  std::optional<uint64_t> seed;
  /// The policy that walks the graph.
  std::optional<PolicyKind> policy;
  /// Where the dance starts.
  std::optional<PlanStartSpec> start;
  /// The style schedule, in dance order.
  std::vector<PlanTargetSpec> schedule;
  /// Globs of clips that may be played (empty: every clip).
  std::vector<std::string> include;
  /// Globs of clips that may not be played.
  std::vector<std::string> exclude;
  /// Clips and passages that must appear.
  std::vector<PlanMustSpec> must;
  /// Blend window of every cut, frames (1 … 60).
  std::optional<int> blend;
  /// Blend windows of single cuts (each cut at most once).
  std::vector<PlanCutBlendSpec> cut_blends;
  /// Whether both say the same (including the path).
  bool operator==(const PlanSpec&) const = default;
};

/// The path an example target is read from: as written when absolute, else inside the folder of
/// plan.path (or the working folder when the plan has no path).
std::string plan_example_path(const PlanSpec& plan, const PlanTargetSpec& target);

/// The plan's name in messages: its path, or "plan" when it has none.
std::string plan_name(const PlanSpec& plan);

// ---- Reading ----------------------------------------------------------------------------------

/// Parses a plan file's text; `path` names the file in errors and becomes PlanSpec::path.
Result<PlanSpec> parse_plan(const std::string& text, const std::string& path);

/// Reads and parses a plan file (at most 16 MiB).
Result<PlanSpec> read_plan_file(const std::string& path);

/// Checks a plan made in memory (e.g. by the Plan panel) as reading checks a file: the errors
/// parse_plan would give its text.
Status validate_plan(const PlanSpec& plan);

// ---- Writing ----------------------------------------------------------------------------------

/// The plan's JSON text (version first, then the keys that are set, in the order above). Fails
/// when the plan itself is invalid (the same checks as reading, so the text always reads back).
Result<std::string> encode_plan(const PlanSpec& plan);

/// Writes the plan to `path` atomically. Relative example paths are kept when `path` is in the
/// folder of plan.path, else made absolute so they still name the same files. Errors name
/// `path`.
Status save_plan(const PlanSpec& plan, const std::string& path);

}  // namespace ks
