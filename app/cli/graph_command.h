#pragma once
// kinesphere-cli graph, as its three steps: the options it reads, the report its run makes (MG,
// LMA MG and LMA MG* built from a .ksa, with how long opening and rebuilding took) and the
// printing of that report as JSON or as text.

#include <chrono>
#include <optional>
#include <string>

#include "app/cli/command_steps.h"
#include "core/graph/motion_graph.h"

namespace ks::cli {

/// What `graph` was asked to do.
struct GraphOptions {
  /// When the command started (open_ms counts from here).
  std::chrono::steady_clock::time_point started;
  /// Path of the analysed library (.ksa).
  std::string library;
  /// The sliders (the method is ignored: every method is built).
  GraphParams params;
  /// Print JSON instead of text.
  bool json = false;
};

/// What `graph` built and timed.
struct GraphReport {
  /// Where the library was read from.
  std::string library;
  /// Clips of the library.
  size_t clips = 0;
  /// The Motion Graph's counts.
  GraphStats mg;
  /// The LMA Motion Graph's counts.
  GraphStats lmamg;
  /// The 27-feature ablation's counts; nothing when only SPACE is weighted (it drops SPACE).
  std::optional<GraphStats> lmamg27;
  /// Milliseconds to read and check the cache.
  double cache_ms = 0.0;
  /// Milliseconds to index the candidates once.
  double index_ms = 0.0;
  /// Milliseconds of the first graph build.
  double first_build_ms = 0.0;
  /// Milliseconds from the start of the command to the first graph.
  double open_ms = 0.0;
  /// Median milliseconds of a rebuild after a slider change.
  double rebuild_ms = 0.0;
  /// The slowest of those rebuilds.
  double rebuild_ms_max = 0.0;
  /// How many rebuilds were timed.
  int rebuilds = 0;
};

/// Reads the arguments of `graph`; a failure is a usage error (exit 2).
Outcome<GraphOptions> parse_graph_options(const Args& args);

/// Opens the library, builds the three graphs and times the rebuilds.
Outcome<GraphReport> run_graph(const GraphOptions& options);

/// Prints the report on stdout: one JSON object, or text for people.
void print_graph(const GraphOptions& options, const GraphReport& report);

/// The report as one line of JSON (see print_graph).
std::string graph_json(const GraphOptions& options, const GraphReport& report);

}  // namespace ks::cli
