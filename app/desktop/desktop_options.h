#pragma once
// The command line of the desktop program: kinesphere [PROJECT.json | INPUT...]
// [--screenshot OUT.png] [--frames N] [--window WxH] [--sweep-sliders] [--state-out FILE]
// [--autosave-seconds S] [--plan P.json] [--dump-state FILE] [--soak SECONDS --soak-folder DIR]
// [--compare A,B] [--ab-study RESULTS.csv].

#include <optional>
#include <string>
#include <vector>

#include "core/base/result.h"

namespace ks::desktop {

/// What the user asked for on the command line.
struct DesktopOptions {
  /// BVH files and folders to load; empty means the default library.
  std::vector<std::string> inputs;
  /// A project file to open (an argument ending in .json); its library replaces `inputs`.
  std::optional<std::string> project;
  /// When set, wait for the analysis, render `frames` frames, save the window to this PNG and
  /// exit.
  std::optional<std::string> screenshot;
  /// Frames to render before taking the screenshot (or, when `close_after_frames` is set,
  /// before the window closes itself).
  int frames = 60;
  /// True when --frames was given without --screenshot: the window closes itself after
  /// `frames` frames, as if the user closed it, without waiting for anything.
  bool close_after_frames = false;
  /// Size of the window in screen coordinates.
  int window_width = 1280;
  /// Height of the window in screen coordinates.
  int window_height = 720;
  /// Moves the Posture and Style sliders every frame, as a drag does, and reports how long the
  /// rebuilds took (for measuring; see docs/PERFORMANCE.md).
  bool sweep_sliders = false;
  /// When set, the program writes what it shows (title, messages, prompt, dance, where some
  /// controls are) to this JSON file whenever it changes, for tests that drive it with real
  /// input (app/desktop/state_report.h).
  std::optional<std::string> state_out;
  /// An audio file to play the dance to (the Music panel's track) from the start.
  std::optional<std::string> music;
  /// A plan file to follow (core/io/plan_file.h) once the library is analysed.
  std::optional<std::string> plan;
  /// When set, the session (app/desktop/session_dump.h) is written to this JSON file at exit.
  std::optional<std::string> dump_state;
  /// When above 0, the program drives itself for this many seconds and reports how it held up
  /// (app/desktop/soak_run.h), writing its project, exports and samples into `soak_folder`.
  double soak_seconds = 0.0;
  /// See soak_seconds.
  std::string soak_folder;
  /// When set, the program starts with two dancers side by side once the graphs are built: two
  /// methods or two plan files, "mg,lmamg" or "A.json,B.json" (app/desktop/compare_session.h).
  std::optional<std::string> compare;
  /// When set, the program starts the blind A/B study once the graphs are built, its answers
  /// appended to this CSV file (core/eval/ab_study.h).
  std::optional<std::string> ab_study;
  /// Seconds between autosaves of a changed session.
  double autosave_seconds = 30.0;
  /// True when the user asked for the usage text.
  bool help = false;
};

/// The clips loaded when no input is given: the CMU samples Debian ships with assimp.
inline constexpr const char* kDefaultLibrary = "/usr/share/assimp/models/BVH";

/// The usage text, ending with a newline.
const char* usage();

/// Parses argv; the error is one line naming the offending argument.
Result<DesktopOptions> parse_options(int argc, const char* const* argv);

}  // namespace ks::desktop
