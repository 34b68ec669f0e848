#include "app/desktop/evaluation_job.h"

#include <utility>

#include "app/desktop/analysed_clips.h"
#include "core/eval/style_labels.h"
#include "core/motion/canonical_motion.h"
#include "core/workflow/evaluation_setup.h"

namespace ks::desktop {

Result<EvaluationRequest> make_evaluation_request(std::shared_ptr<const CachedAnalysis> analysis,
                                                  std::span<const LoadedClip> clips,
                                                  std::span<const std::string> paths) {
  if (!analysis) return Error{"there is no analysed library to evaluate yet"};
  const AnalysedClipFinder finder(clips, paths);
  EvaluationRequest r;
  for (const LibraryClip& analysed : analysis->clips) {
    Result<LoadedClip> found = finder.find(analysed);
    if (!found) return found.error();
    r.clips.push_back(std::move(*found));
  }
  r.analysis = std::move(analysis);
  return r;
}

Result<std::vector<std::string>> clip_label_names(const std::string& label_rule,
                                                  std::span<const std::string> clip_paths) {
  Result<LabelRule> rule = parse_label_spec(label_rule);
  if (!rule) return rule.error();
  Result<ClipLabels> labels =
      label_clips(*rule, std::vector<std::string>(clip_paths.begin(), clip_paths.end()));
  if (!labels) return labels.error();
  std::vector<std::string> names;
  for (int32_t l : labels->clip_label) names.push_back(l >= 0 ? labels->names[l] : std::string());
  return names;
}

Result<EvaluationResult> evaluate(const EvaluationRequest& request, StageProgress* progress,
                                  const CancelFlag* cancel) {
  if (!request.analysis) return Error{"there is no analysed library to evaluate yet"};
  const CachedAnalysis& a = *request.analysis;
  if (request.clips.size() != a.clips.size()) {
    return Error{"the loaded clips do not match the analysed library"};
  }
  if (request.runs < 1 || request.runs > 1000) return Error{"runs must be from 1 to 1000"};
  if (request.transitions < 1 || request.transitions > 1000000) {
    return Error{"transitions must be from 1 to 1000000"};
  }
  if (request.label_rule.empty()) {
    return Error{"labels: give a rule (regex:PATTERN) or a file,label CSV"};
  }
  Result<LabelSources> sources = read_label_sources({request.label_rule, request.distances_path});
  if (!sources) return sources.error();

  std::vector<CanonicalMotion> canonical;
  canonical.reserve(request.clips.size());
  for (const LoadedClip& c : request.clips) canonical.push_back(canonical_motion(c.clip, c.map));
  if (cancel_requested(cancel)) return Error{"cancelled"};
  const LibraryView library{"library", &a, canonical};
  Result<EvaluationSetup> setup = make_evaluation_setup(*sources, library, {});
  if (!setup) return setup.error();

  EvaluationInput in = setup->input(library);
  in.params = request.params;
  in.policy.kind = request.policy;
  in.runs = request.runs;
  in.transitions = request.transitions;
  in.seed = request.seed;
  in.pool = request.pool;
  in.progress = progress;
  in.cancel = cancel;
  Result<Evaluation> ev = run_evaluation(in);
  if (!ev) return ev.error();
  if (ev->cancelled) return Error{"cancelled"};

  return evaluation_figures(*ev, setup->labels, setup->costs, setup->distances, request.runs,
                            request.transitions);
}

void EvaluationJob::start(EvaluationRequest request) {
  BackgroundRun::start(
      [request = std::move(request)](StageProgress& progress,
                                     const CancelFlag& cancel) -> RunOutcome<EvaluationResult> {
        Result<EvaluationResult> r = evaluate(request, &progress, &cancel);
        if (cancel.requested()) return std::nullopt;  // whatever it returned, it was stopped
        return r;
      });
}

}  // namespace ks::desktop
