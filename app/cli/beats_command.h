#pragma once
// kinesphere-cli beats, as its three steps: the options it reads (a track, a BPM override, the
// meter and the downbeat), the report its run makes (the track decoded and its beat grid) and
// the printing of that report as text or JSON.

#include <optional>
#include <string>

#include "app/cli/command_steps.h"
#include "core/audio/music_beats.h"

namespace ks::cli {

/// What `beats` was asked to do.
struct BeatsOptions {
  /// The audio file.
  std::string track;
  /// The user's choices: tempo, meter, downbeat.
  MusicBeatOptions music;
  /// Print JSON instead of text.
  bool json = false;
};

/// The track and its grid.
struct BeatsReport {
  /// The decoded track's length, seconds.
  double seconds = 0.0;
  /// Its sample rate.
  int sample_rate = 0;
  /// Its channels.
  int channels = 0;
  /// The grid and what tracking found.
  MusicBeats beats;
};

/// Reads the arguments of `beats`; a failure is a usage error (exit 2).
Outcome<BeatsOptions> parse_beats_options(const Args& args);

/// Decodes the track and makes its grid; an unreadable file or a track without beats (and no
/// --bpm) is an error (exit 1) naming the file.
Outcome<BeatsReport> run_beats(const BeatsOptions& options);

/// Prints the tempo, the beats and the bars (and, on stderr, why tracking failed when a fixed
/// grid stood in for it).
void print_beats(const BeatsOptions& options, const BeatsReport& report);

}  // namespace ks::cli
