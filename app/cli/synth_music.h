#pragma once
// kinesphere-cli synth --music TRACK and eval --music TRACK: the options that say how a dance is
// composed on a track (--music-section A:B, --cut-on beats|bars, --warp W, --bpm X, --meter N,
// --offset S) and the JSON block that lists the beats used and where each cut falls.

#include <optional>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "app/cli/args.h"
#include "core/base/result.h"
#include "core/workflow/music_dance.h"
#include "core/workflow/music_scores.h"

namespace ks::cli {

/// A track and what the user chose about it.
struct MusicRequest {
  /// The audio file.
  std::string track;
  /// Section, cut times, warp, tempo override, meter and downbeat.
  MusicDanceOptions options;
};

/// Adds the music options' names to the ones a command reads.
void add_music_names(std::set<std::string>& valued);

/// Reads --music and its options; nothing without --music (then the other music options are an
/// error).
Result<std::optional<MusicRequest>> read_music_request(const ParsedArgs& parsed);

/// Reads the track and finds its beats in the section; errors name the track.
Result<MusicTiming> open_music(const MusicRequest& request);

/// The "music" block of synth's JSON: track, section, tempo, cut_on, warp, the beats used (track
/// seconds), and per cut its dance time (played), its time at the dance's own speed, its track
/// time and whether it is on a beat (within one frame); the dance's BAS as played and at its own
/// timing, with σ and the frame rate, and its share of cuts on a beat.
/// Writes the dance as it is played (warped) as .glb or .bvh, named `name`; a .glb's animation
/// starts at the track time `timing`'s section starts at, so it lines up with the whole track.
Status save_music_dance(const MusicDance& dance, const MusicTiming& timing, const std::string& path,
                        const std::string& name, bool mesh, double units_per_metre);

nlohmann::ordered_json music_synth_json(const MusicRequest& request, const MusicTiming& timing,
                                        const MusicDance& dance, const MusicScores& scores);

}  // namespace ks::cli
