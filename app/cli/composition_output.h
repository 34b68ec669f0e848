#pragma once
// What synth and export write for a composed dance: its JSON description, the baked clip as
// .glb or .bvh, and the project file entry holding it. Errors are values whose message names the
// file, as the CLI prints them.

#include <string>

#include "core/base/result.h"
#include "core/graph/motion_graph.h"
#include "core/io/analysed_library.h"
#include "core/synthesis/composition.h"
#include "core/synthesis/policy.h"
#include "core/synthesis/transition_blend.h"

namespace ks::cli {

/// The kinds of file a dance is written as, by extension.
enum class OutputFormat { json, glb, bvh, unknown };

/// The format an output path asks for (case-insensitive extension).
OutputFormat output_format(const std::string& path);

/// A composed dance and how it was made, as the JSON output describes it.
struct SynthDescription {
  /// The library the dance indexes.
  const AnalysedLibrary& library;
  /// The dance.
  const Composition& composition;
  /// The graph's sliders and method.
  const GraphParams& params;
  /// The policy and its seed.
  const PolicyOptions& policy;
  /// What the policy run counted.
  const PolicyStats& stats;
  /// What the graph kept.
  const GraphStats& graph;
  /// Blend window a baked export uses.
  const BlendOptions& blend;
  /// The example clip the policy followed (empty when none).
  std::string example;
};

/// The dance as indented JSON: method, policy, seed, params, blend, frames, segments (clip,
/// name, path, first, last), transitions (core/io/transition_json) and stats (policy counters,
/// graph edges and frames). Holds no timing, so the same inputs give the same text.
std::string synth_json(const SynthDescription& d);

/// How a dance is baked and written.
struct BakeOutputOptions {
  /// Blend window of the cuts.
  BlendOptions blend;
  /// Output frame rate; 0 keeps the library's 30 fps.
  double fps = 0.0;
  /// For .glb: write the skinned bone mesh.
  bool mesh = true;
  /// For .bvh: file units per metre; 0 writes the source clips' unit (--units source).
  double units_per_metre = 1.0;
  /// Name of the baked clip (the glTF animation's name).
  std::string name = "dance";
};

/// Bakes the dance on the library's motions (opened with load_motions) and writes it as .glb
/// or .bvh (by the extension of `path`).
Status bake_and_save(const AnalysedLibrary& library, const Composition& composition,
                     const std::string& path, const BakeOutputOptions& options);

/// Stores the dance as composition `name` of the project at `path` (created when absent; an
/// existing composition of that name is replaced, its old state pushed onto its undo history)
/// with the library, analysis, sliders, policy and blend window it was made with. Fails, e.g.,
/// on an existing file that is not a valid project ("... (not overwritten)").
Status store_in_project(const std::string& path, const AnalysedLibrary& library,
                        const SynthDescription& d, const std::string& name);

}  // namespace ks::cli
