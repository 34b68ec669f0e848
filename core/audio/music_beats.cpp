#include "core/audio/music_beats.h"

#include <utility>

namespace ks {
namespace {

// A grid error, naming the track.
Error named(const AudioTrack& track, const Error& e) {
  return Error{(track.path.empty() ? std::string("the track") : track.path) + ": " + e.message};
}

}  // namespace

Result<MusicBeats> music_beats(const AudioTrack& track, const MusicBeatOptions& options) {
  MusicBeats out;
  Result<BeatTrack> tracked = track_beats(track, options.tracking);
  if (tracked) {
    out.tracked = std::move(*tracked);
  } else if (!options.bpm) {
    return tracked.error();
  } else {
    out.tracking_problem = tracked.error().message;
  }
  Result<BeatGrid> grid = Error{""};
  if (options.bpm) {
    const double phase = options.downbeat ? *options.downbeat
                         : out.tracked    ? fitted_phase(out.tracked->beats, *options.bpm)
                                          : 0.0;
    grid = fixed_grid(*options.bpm, phase, track.seconds(), options.beats_per_bar);
  } else {
    const double downbeat = options.downbeat ? *options.downbeat : out.tracked->beats.front();
    grid = beat_grid(out.tracked->beats, options.beats_per_bar, downbeat);
  }
  if (!grid) return named(track, grid.error());
  out.grid = std::move(*grid);
  return out;
}

}  // namespace ks
