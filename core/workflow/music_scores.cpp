#include "core/workflow/music_scores.h"

#include "core/analysis/kinematic_beats.h"
#include "core/eval/beat_alignment.h"
#include "core/motion/canonical_motion.h"

namespace ks {

Result<MusicScores> music_scores(const MusicDance& dance, const MusicTiming& timing,
                                 const AnalysedLibrary& library) {
  MusicScores s;
  const JointMap& map = library.maps[static_cast<size_t>(dance.composition.segments[0].clip)];
  Result<KinematicBeats> played = kinematic_beats(canonical_motion(played_dance(dance), map));
  if (!played) return played.error();
  s.kinematic_beats = static_cast<int>(played->times.size());
  Result<double> bas = beat_align_score(played->times, timing.section_beats);
  if (!bas) return bas.error();
  s.bas = *bas;
  Result<double> own = beat_align_score(dance.kinematic, timing.section_beats);
  if (!own) return own.error();
  s.bas_unwarped = *own;
  Result<double> share = cuts_on_beat_share(dance.cut_times, timing.cuts.times, 1.0 / 30.0);
  if (!share) return share.error();
  s.cuts_on_beat_share = *share;
  return s;
}

Result<double> library_bas(std::span<const CanonicalMotion> clips, const MusicTiming& timing) {
  double sum = 0.0;
  int64_t count = 0;
  for (const CanonicalMotion& clip : clips) {
    Result<KinematicBeats> beats = kinematic_beats(clip);
    if (!beats) return beats.error();
    std::vector<double> within;
    for (const double t : beats->times) {
      if (t <= timing.seconds()) within.push_back(t);
    }
    Result<double> bas = beat_align_score(within, timing.section_beats);
    if (!bas) return bas.error();
    sum += *bas * static_cast<double>(within.size());
    count += static_cast<int64_t>(within.size());
  }
  return count > 0 ? sum / static_cast<double>(count) : 0.0;
}

}  // namespace ks
