#pragma once
// The file steps CLI commands share, reporting on stderr in the CLI's one-line form: loading a
// clip (warnings printed, errors named), loading a project (its paths that lead out of its folder
// printed as warnings) and saving an output file atomically.

#include <optional>
#include <string>
#include <string_view>

#include "core/io/project_file.h"
#include "core/motion/clip_loader.h"

namespace ks::cli {

/// Loads a clip at 30 fps; prints its warnings, or its error (and returns nothing).
std::optional<LoadedClip> load_clip_reporting(const std::string& path);

/// Loads a project file; prints "warning: " and each of its outside_paths lines on stderr.
Result<Project> load_project_reporting(const std::string& path);

/// Writes `bytes` to `path` atomically; returns the exit code (0, or 1 after printing the error).
int save_reporting(const std::string& path, std::string_view bytes);

}  // namespace ks::cli
