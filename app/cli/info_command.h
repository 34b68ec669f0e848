#pragma once
// kinesphere-cli info, as its three steps: the options it reads, the report its run makes (what
// Kinesphere reads from each BVH file) and the printing of that report, file by file, as text or
// as one JSON object.

#include <optional>
#include <string>
#include <vector>

#include "app/cli/command_steps.h"
#include "core/motion/joint_map.h"

namespace ks::cli {

/// What `info` was asked to do.
struct InfoOptions {
  /// The BVH files and folders described (folders are searched recursively).
  std::vector<std::string> inputs;
  /// Metres per file unit given with --scale (0: each file's automatic scale).
  double scale = 0.0;
  /// Joint map corrections read from --joint-map.
  JointMapOverrides overrides;
  /// Print JSON instead of text.
  bool json = false;
};

/// What `info` read from one BVH file.
struct FileInfo {
  /// The file.
  std::string path;
  /// Lines for stderr about the file, in the order they were met.
  std::vector<std::string> problems;
  /// False when the file could not be read: then only `path` and `problems` are filled.
  bool readable = false;
  /// True when the file could not be read or not every role was found (exit code 1).
  bool failed = false;
  /// Joints of the skeleton.
  size_t joints = 0;
  /// Frames of the motion data.
  int frames = 0;
  /// Frames the header declares.
  int declared_frames = 0;
  /// Frames per second.
  double fps = 0.0;
  /// Channels of the skeleton.
  int channels = 0;
  /// Metres per file unit: the one given, else the automatic one.
  double scale = 0.0;
  /// The joint of each canonical role (by Role), nothing when it was not found.
  std::vector<std::optional<std::string>> roles;
  /// The reader's warnings.
  std::vector<std::string> warnings;
};

/// What `info` read from every file.
struct InfoReport {
  /// Inputs that do not exist or could not be searched, one line each for stderr.
  std::vector<std::string> missing;
  /// Every BVH file found, in order.
  std::vector<FileInfo> files;

  /// 1 when an input was missing or a file failed, else 0.
  int exit_code() const;
};

/// Reads the arguments of `info` and the joint map file; a failure is a usage error (exit 2) or
/// an unreadable joint map file (exit 1).
Outcome<InfoOptions> parse_info_options(const Args& args);

/// Finds the BVH files and reads each one; a file that cannot be read is a problem of its own.
InfoReport run_info(const InfoOptions& options);

/// Prints the report: the missing inputs, then file by file its problems on stderr and its
/// description on stdout, or (--json) one JSON object on stdout once every file is done.
void print_info(const InfoOptions& options, const InfoReport& report);

}  // namespace ks::cli
