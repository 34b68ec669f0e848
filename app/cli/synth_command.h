#pragma once
// kinesphere-cli synth, as its three steps: the options it reads, the report its run makes (a
// dance composed on the graph of a .ksa and written as JSON, baked as .glb or .bvh, and/or stored
// in a project) and the one-line summary it prints.

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/cli/command_steps.h"
#include "app/cli/composition_output.h"
#include "app/cli/synth_music.h"
#include "core/graph/motion_graph.h"
#include "core/io/plan_file.h"
#include "core/synthesis/transition_blend.h"
#include "core/workflow/dance_duration.h"

namespace ks::cli {

/// What `synth` was asked to do.
struct SynthOptions {
  /// Path of the analysed library (.ksa).
  std::string library;
  /// The sliders and the method of the graph walked.
  GraphParams params;
  /// The policy with its seed, and the dance's length.
  DanceDurationOptions dance;
  /// The example the guided policies follow, if any.
  std::optional<std::string> example;
  /// Blend window of the baked cuts (and stored in a project).
  BlendOptions blend;
  /// The output file (.json, .glb or .bvh), if any.
  std::optional<std::string> output;
  /// Its format (json when there is no output).
  OutputFormat format = OutputFormat::json;
  /// The project file the dance is stored in, if any.
  std::optional<std::string> project;
  /// The dance's name (the composition's in a project, the baked clip's).
  std::string name = "dance";
  /// For .glb: write the skinned bone mesh.
  bool mesh = true;
  /// For .bvh: file units per metre; 0 writes the source clips' unit (--units source).
  double units_per_metre = 1.0;
  /// The plan (--plan), with the command line's settings in place of its own.
  std::optional<PlanSpec> plan;
  /// The track the dance is composed on (--music), with its options.
  std::optional<MusicRequest> music;
};

/// The dance that was written.
struct SynthReport {
  /// Segments of the dance.
  size_t segments = 0;
  /// Transitions of the dance.
  size_t transitions = 0;
  /// Frames of the dance at 30 fps.
  int64_t frames = 0;
  /// Cuts of compose that replay a long span shortly after playing it (PolicyStats::long_replays).
  int64_t long_replays = 0;
  /// Frames the walked graph keeps (the motion a dance can use).
  int64_t graph_frames = 0;
  /// Targets of the style schedule not reached within the first quarter of their time.
  std::vector<std::string> late_targets;
  /// The plan's must-appear clips and passages with the dance frame each begins at.
  std::vector<std::pair<std::string, int64_t>> musts;
  /// On music: the tempo, the seconds the dance plays (warped) and the cuts off the beats.
  double music_bpm = 0.0, music_seconds = 0.0;
  /// On music: cuts that reached no beat (or bar).
  int64_t music_cuts_off = 0;
};

/// Reads the arguments of `synth`; a failure is a usage error (exit 2).
Outcome<SynthOptions> parse_synth_options(const Args& args);

/// Opens the library, builds the graph, composes the dance and writes it.
Outcome<SynthReport> run_synth(const SynthOptions& options);

/// Prints what was written: file, segments, transitions, frames, method, policy and seed.
void print_synth(const SynthOptions& options, const SynthReport& report);

}  // namespace ks::cli
