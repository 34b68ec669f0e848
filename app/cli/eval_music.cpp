#include "app/cli/eval_music.h"

#include "core/eval/beat_alignment.h"
#include "core/jobs/thread_pool.h"
#include "core/synthesis/skeleton_groups.h"
#include "core/workflow/music_scores.h"

namespace ks::cli {

Result<EvalMusic> evaluate_music(const MusicRequest& request, const Evaluation& ev,
                                 const AnalysedLibrary& library, const GraphParams& params,
                                 const PolicyOptions& policy, int64_t runs, int64_t seed,
                                 const BlendOptions& blend) {
  Result<MusicTiming> timing = open_music(request);
  if (!timing) return timing.error();
  // Each method's graph as synth builds it: transitions only between clips of one skeleton, so
  // every dance can be baked and played.
  const std::vector<int32_t> groups = skeleton_groups(library.motions);
  std::vector<MotionGraph> graphs;
  for (int m = 0; m < ev.method_count; ++m) {
    GraphParams p = params;
    p.method = kEvaluationMethods[static_cast<size_t>(m)];
    Result<MotionGraph> g =
        build_motion_graph(library.analysis.candidates, library.frame_counts, p, groups);
    if (!g) return Error{library.path + ": " + g.error().message};
    graphs.push_back(std::move(*g));
  }
  EvalMusic out;
  out.timing = std::move(*timing);
  Result<double> baseline = library_bas(library.canonical, out.timing);
  if (!baseline) return baseline.error();
  out.bas_library = *baseline;
  // Every (method, run) is one item writing its own slot: the figures do not depend on threads.
  const int64_t items = ev.method_count * runs;
  std::vector<std::optional<Result<MusicScores>>> scores(static_cast<size_t>(items));
  shared_thread_pool().parallel_for(items, [&](int64_t i, int) {
    PolicyOptions p = policy;
    p.seed = static_cast<uint64_t>(seed + i % runs);
    const MotionGraph& graph = graphs[static_cast<size_t>(i / runs)];
    Result<MusicDance> dance = compose_to_music(graph, library, p, out.timing, blend);
    scores[static_cast<size_t>(i)] =
        dance ? music_scores(*dance, out.timing, library) : Result<MusicScores>(dance.error());
  });
  for (int64_t i = 0; i < items; ++i) {
    const Result<MusicScores>& s = *scores[static_cast<size_t>(i)];
    if (!s) return s.error();
    MusicMethodFigures& m = out.methods[static_cast<size_t>(i / runs)];
    m.bas += s->bas / static_cast<double>(runs);
    m.bas_unwarped += s->bas_unwarped / static_cast<double>(runs);
    m.cuts_on_beat_share += s->cuts_on_beat_share / static_cast<double>(runs);
    m.runs.push_back(s->bas);
  }
  return out;
}

nlohmann::ordered_json eval_music_json(const MusicRequest& request, const EvalMusic& music) {
  const MusicTiming& t = music.timing;
  return {{"track", request.track},
          {"section", {t.start, t.end}},
          {"bpm", t.beats.grid.bpm},
          {"beats", t.section_beats.size()},
          {"seconds", t.seconds()},
          {"sigma", kBeatAlignSigma},
          {"fps", 30},
          {"cut_on", request.options.cut_on == CutOn::bars ? "bars" : "beats"},
          {"warp", t.cuts.warp},
          {"rhythm_weight", t.cuts.rhythm}};
}

nlohmann::ordered_json method_music_json(const EvalMusic& music, int method) {
  const MusicMethodFigures& m = music.methods[static_cast<size_t>(method)];
  return {{"bas", m.bas},
          {"bas_unwarped", m.bas_unwarped},
          {"bas_library", music.bas_library},
          {"cuts_on_beat_share", m.cuts_on_beat_share},
          {"run_bas", m.runs}};
}

}  // namespace ks::cli
