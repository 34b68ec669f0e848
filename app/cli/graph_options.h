#pragma once
// Options shared by the commands that build graphs and walk them (graph, synth, eval): the
// sliders --tmg, --posture-norm paper|robust, --tlma, --weights b,e,s,p and the graph --method,
// read into GraphParams; the walk's --min-segment and --novelty-memory; and opening a .ksa as one
// of those commands' steps.

#include <set>
#include <string>

#include "app/cli/args.h"
#include "app/cli/command_steps.h"
#include "core/base/result.h"
#include "core/graph/motion_graph.h"
#include "core/io/analysed_library.h"
#include "core/synthesis/policy.h"

namespace ks::cli {

/// The valued options read_graph_options understands; add them to read_args's `valued` set.
/// `with_method` adds --method (graph builds every method, so it does not take one).
std::set<std::string> graph_option_names(bool with_method);

/// Parses "b,e,s,p" (four finite non-negative numbers) into the weights of `params`; false on
/// any other text.
bool parse_weights(const std::string& text, GraphParams& params);

/// Reads --tmg, --posture-norm, --tlma, --weights and --method (when given; defaults stay
/// otherwise) into `params` and validates the result. Errors are one line without the command's
/// prefix (usage errors: exit 2).
Status read_graph_options(const ParsedArgs& parsed, GraphParams& params);

/// Reads --min-segment SECONDS (when given) into `frames`: round(seconds × 30), at least one
/// frame and at most an hour. Errors are one line without the command's prefix.
Status read_min_segment(const ParsedArgs& parsed, int& frames);

/// Reads --novelty-memory SECONDS (when given) into `frames`: round(seconds × 30), 0 (off) to an
/// hour (PolicyOptions::novelty_memory). Errors are one line without the command's prefix.
Status read_novelty_memory(const ParsedArgs& parsed, int& frames);

/// Refuses a novelty memory for a policy that does not read it (all but highest and random).
Status check_novelty_memory(const PolicyOptions& policy);

/// Opens an analysed library (see open_analysed_library); the failure prints its error, which
/// names the file (exit 1).
Outcome<AnalysedLibrary> open_library_step(const std::string& path,
                                           const OpenLibraryOptions& options = {});

}  // namespace ks::cli
