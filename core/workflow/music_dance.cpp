#include "core/workflow/music_dance.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/analysis/kinematic_beats.h"
#include "core/motion/canonical_motion.h"
#include "core/synthesis/dance_length.h"
#include "core/workflow/dance_duration.h"

namespace ks {
namespace {

// The times of `times` (track seconds) within [start, end], as dance seconds.
std::vector<double> within(const std::vector<double>& times, double start, double end) {
  std::vector<double> out;
  for (const double t : times) {
    if (t >= start && t <= end) out.push_back(t - start);
  }
  return out;
}

// Plays the last segment from its played start on to the section's end, as far as its clip goes.
void end_at_section(Composition& c, double last_cut_time, double seconds,
                    std::span<const int32_t> frame_counts) {
  CompositionSegment& s = c.segments.back();
  const int64_t frames = std::max<int64_t>(1, std::llround((seconds - last_cut_time) * 30.0));
  const int64_t last = std::min<int64_t>(s.first + frames - 1, frame_counts[s.clip] - 1);
  s.last = static_cast<int32_t>(std::max<int64_t>(last, s.first));
}

}  // namespace

Result<MusicTiming> music_timing(const AudioTrack& track, const MusicDanceOptions& o) {
  if (!(o.warp >= 0.0 && o.warp <= 0.5)) return Error{"--warp must be from 0 to 0.5"};
  if (!(o.rhythm >= 0.0 && o.rhythm <= 1000.0)) {
    return Error{"--rhythm-weight must be from 0 to 1000"};
  }
  Result<MusicBeats> beats = music_beats(track, o.beats);
  if (!beats) return beats.error();
  MusicTiming t;
  t.beats = std::move(*beats);
  t.track_seconds = track.seconds();
  t.start = o.section_start;
  t.end = o.section_end.value_or(t.track_seconds);
  const std::string name = track.path.empty() ? "track" : track.path;
  if (!(t.start >= 0.0) || !(t.end <= t.track_seconds + 1e-9) || !(t.end - t.start >= 1.0)) {
    char line[200];
    std::snprintf(line, sizeof(line),
                  "%s: the section %.2f:%.2f s must lie within the track's %.2f s and last at "
                  "least a second",
                  name.c_str(), t.start, t.end, t.track_seconds);
    return Error{line};
  }
  t.section_beats = within(t.beats.grid.beats, t.start, t.end);
  t.section_bars = within(t.beats.grid.bars, t.start, t.end);
  t.cuts.times = o.cut_on == CutOn::bars ? t.section_bars : t.section_beats;
  t.cuts.warp = o.warp;
  t.cuts.beats = t.section_beats;
  t.cuts.rhythm = o.rhythm;
  if (t.cuts.times.size() < 2) {
    return Error{name + ": the section holds fewer than two " +
                 (o.cut_on == CutOn::bars ? "bars" : "beats") + " to cut on"};
  }
  return t;
}

Result<MusicDance> compose_to_music(const MotionGraph& graph, const AnalysedLibrary& library,
                                    PolicyOptions policy, const MusicTiming& timing,
                                    const BlendOptions& blend) {
  if (policy.kind != PolicyKind::compose) {
    return Error{std::string("composing on music needs the compose policy, not ") +
                 policy_name(policy.kind)};
  }
  if (library.motions.empty() || library.maps.size() != library.motions.size()) {
    return Error{library.path + ": composing on music needs the library's motions"};
  }
  policy.music = &timing.cuts;
  MusicDance d;
  Result<Composition> composed = compose_frames(graph, library.analysis.candidates, policy,
                                                dance_frames(timing.seconds()), &d.stats);
  if (!composed) return composed.error();
  d.composition = std::move(*composed);
  Composition& c = d.composition;
  const size_t cuts = c.transitions.size();
  if (d.stats.cut_music_times.size() < cuts) {
    return Error{"internal error: the composer placed fewer cuts on the music than it made"};
  }
  d.stats.cut_music_times.resize(cuts);
  d.stats.cuts_off_music = 0;
  for (size_t k = 0; k < cuts; ++k) {
    if (d.stats.cut_terms.size() > k && d.stats.cut_terms[k].beat > 0.0) ++d.stats.cuts_off_music;
  }
  d.cut_times = d.stats.cut_music_times;
  end_at_section(c, cuts == 0 ? 0.0 : d.cut_times.back(), timing.seconds(), library.frame_counts);
  const std::vector<int64_t> starts = segment_start_frames(c);
  for (size_t k = 0; k < cuts; ++k) d.cut_source_times.push_back(starts[k + 1] / 30.0);

  Result<Clip> baked = bake_composition(c, library.motions, blend, "dance");
  if (!baked) return Error{library.path + ": " + baked.error().message};
  d.baked = std::move(*baked);
  const CanonicalMotion canonical =
      canonical_motion(d.baked, library.maps[static_cast<size_t>(c.segments[0].clip)]);
  Result<KinematicBeats> kb = kinematic_beats(canonical);
  if (!kb) return Error{library.path + ": " + kb.error().message};
  d.kinematic = kb->times;

  // The fixed pairs: the start, every cut where the composer played it, and the end at the last
  // segment's own speed.
  const double own_end = static_cast<double>(c.frame_count()) / 30.0;
  std::vector<TimePair> fixed = {{0.0, 0.0}};
  if (timing.cuts.warp > 0.0) {
    for (size_t k = 0; k < cuts; ++k) fixed.push_back({d.cut_source_times[k], d.cut_times[k]});
  }
  const TimePair last = fixed.back();
  fixed.push_back({own_end, last.played + (own_end - last.source)});
  Result<TimeWarp> warp =
      beat_warp(fixed, d.kinematic, timing.section_beats, timing.cuts.warp, &d.matched);
  if (!warp) return Error{library.path + ": " + warp.error().message};
  d.warp = std::move(*warp);
  if (timing.cuts.warp == 0.0) d.cut_times = d.cut_source_times;
  return d;
}

Clip played_dance(const MusicDance& dance) {
  return warp_clip(dance.baked, dance.warp);
}

}  // namespace ks
