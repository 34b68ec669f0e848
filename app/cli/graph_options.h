#pragma once
// Options shared by the commands that build graphs and walk them (graph, synth, eval): the
// sliders --tmg, --tlma, --weights b,e,s,p and the graph --method, read into GraphParams with
// one-line usage errors; opening a .ksa with its errors reported; and GraphParams as JSON.

#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>

#include "app/cli/args.h"
#include "core/graph/motion_graph.h"
#include "core/io/analysed_library.h"

namespace ks::cli {

/// The valued options read_graph_options understands; add them to parse_args's `valued` set.
/// `with_method` adds --method (graph builds every method, so it does not take one).
std::set<std::string> graph_option_names(bool with_method);

/// Parses "b,e,s,p" (four finite non-negative numbers) into the weights of `params`; false on
/// any other text.
bool parse_weights(const std::string& text, GraphParams& params);

/// Reads --tmg, --tlma, --weights and --method (when given; defaults stay otherwise) into
/// `params` and validates the result. On error prints one line "kinesphere-cli <command>: ..."
/// to stderr and returns false (a usage error: exit 2).
bool read_graph_options(const std::string& command, const ParsedArgs& parsed, GraphParams& params);

/// The parameters as JSON: {"method", "tmg", "tlma", "weights": [b, e, s, p]}.
nlohmann::ordered_json graph_params_json(const GraphParams& params);

/// Opens an analysed library (see open_analysed_library); prints the error on stderr (it names
/// the file) and returns nothing when it cannot (exit 1).
std::optional<AnalysedLibrary> open_library_reporting(const std::string& path,
                                                      const OpenLibraryOptions& options = {});

}  // namespace ks::cli
