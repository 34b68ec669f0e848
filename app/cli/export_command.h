#pragma once
// kinesphere-cli export, as its three steps: the options it reads, the report its run makes (a
// project's composition baked on its library's motions and written as .glb or .bvh) and the
// one-line summary it prints.

#include <cstdint>
#include <optional>
#include <string>

#include "app/cli/command_steps.h"
#include "app/cli/composition_output.h"

namespace ks::cli {

/// What `export` was asked to do.
struct ExportOptions {
  /// Path of the project file.
  std::string project;
  /// The composition to bake; nothing takes the project's only one.
  std::optional<std::string> composition;
  /// The analysis to use instead of the project's.
  std::optional<std::string> library;
  /// The output file (.glb or .bvh).
  std::string output;
  /// Frame rate, mesh and units of the written file (the blend and name come from the project).
  BakeOutputOptions bake;
};

/// The composition that was written.
struct ExportReport {
  /// Its name in the project.
  std::string name;
  /// Its segments.
  size_t segments = 0;
  /// Its frames at 30 fps.
  int64_t frames = 0;
};

/// Reads the arguments of `export`; a failure is a usage error (exit 2).
Outcome<ExportOptions> parse_export_options(const Args& args);

/// Loads the project, finds the composition, opens its analysis, bakes and writes it.
Outcome<ExportReport> run_export(const ExportOptions& options);

/// Prints what was written: file, composition, segments and frames.
void print_export(const ExportOptions& options, const ExportReport& report);

}  // namespace ks::cli
