#include "app/desktop/dance_composer.h"

#include <algorithm>
#include <chrono>

#include "app/desktop/analysed_clips.h"
#include "core/synthesis/skeleton_groups.h"
#include "core/synthesis/transition_blend.h"
#include "core/workflow/dance_duration.h"
#include "ui/graph_panel.h"

namespace ks::desktop {

Result<std::vector<Clip>> clips_in_analysis_order(const CachedAnalysis& analysis,
                                                  std::span<const LoadedClip> clips,
                                                  std::span<const std::string> paths) {
  const AnalysedClipFinder finder(clips, paths);
  std::vector<Clip> ordered;
  ordered.reserve(analysis.clips.size());
  for (const LibraryClip& analysed : analysis.clips) {
    Result<LoadedClip> found = finder.find(analysed);
    if (!found) return found.error();
    ordered.push_back(std::move(found->clip));
  }
  return ordered;
}

Status DanceComposer::set_library(std::shared_ptr<const CachedAnalysis> analysis,
                                  std::vector<Clip> clips) {
  analysis_.reset();
  guide_.clear();
  plan_.reset();
  table_ = nullptr;
  built_ = false;
  editor_.reset();
  dance_.reset();
  if (!analysis) return Error{"no analysis"};
  if (clips.size() != analysis->clips.size()) {
    return Error{"the analysis and the clips given differ in number"};
  }
  std::vector<int32_t> frame_counts;
  for (const Clip& clip : clips) frame_counts.push_back(clip.frame_count);
  // A transition between two skeletons could never be played: the graphs leave such rows out,
  // so every dance they allow can be baked.
  const std::vector<int32_t> group = skeleton_groups(clips);
  const CandidateTable& all = analysis->candidates;
  mixed_rows_ = 0;
  for (size_t k = 0; k < all.size(); ++k) {
    const auto a = static_cast<size_t>(all.src_clip[k]), b = static_cast<size_t>(all.dst_clip[k]);
    mixed_rows_ += a < group.size() && b < group.size() && group[a] != group[b];
  }
  if (Status s = builder_.set_library(all, frame_counts, group); !s) return s;
  table_ = &all;
  analysis_ = std::move(analysis);
  clips_ = std::move(clips);
  editor_.emplace(std::move(frame_counts));
  dance_changed();
  return Ok{};
}

void DanceComposer::set_motions(std::vector<CanonicalMotion> canonical) {
  if (has_library()) guide_.set_library(*analysis_, std::move(canonical));
}

Status DanceComposer::set_blend(const BlendOptions& blend) {
  if (Status s = validate_blend_options(blend); !s) return s;
  const bool same = blend.window == blend_.window && blend.cuts == blend_.cuts;
  blend_ = blend;
  if (!same && has_library()) {
    std::vector<std::optional<ComposeCutTerms>> terms = std::move(terms_);
    dance_changed();  // baked again with the new windows; the cuts and their terms stay
    terms_ = std::move(terms);
  }
  return Ok{};
}

Status DanceComposer::set_plan(std::optional<ComposePlan> plan) {
  if (plan) {
    if (!has_library()) return Error{"no analysis"};
    std::vector<int32_t> frame_counts;
    for (const Clip& clip : clips_) frame_counts.push_back(clip.frame_count);
    if (Status s = validate_compose_plan(*plan, frame_counts); !s) return s;
    plan_allowed_ = ComposePlan{};
    plan_allowed_.allowed = plan->allowed;
  }
  plan_ = std::move(plan);
  return Ok{};
}

PolicyOptions DanceComposer::prepared(const PolicyOptions& options) const {
  PolicyOptions o = guide_.guided(options);
  if (o.plan == nullptr && plan_) o.plan = o.kind == PolicyKind::compose ? &*plan_ : &plan_allowed_;
  return o;
}

Status DanceComposer::rebuild(const GraphParams& params) {
  if (!has_library()) return Error{"no analysis"};
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  GraphParams mg = params;
  mg.method = GraphMethod::mg;
  GraphParams lma = params;
  lma.method = ui::compared_lma_method(params.method);
  // The Motion Graph reads only T_MG and its scale: the style sliders leave it as it is.
  const bool mg_current =
      built_ && mg_.params.t_mg == params.t_mg && mg_.params.posture_norm == params.posture_norm;
  walked_mg_ = params.method == GraphMethod::mg;
  Status built = mg_current ? Status(Ok{}) : builder_.build(mg, mg_);
  lma_error_.clear();
  if (built) {
    Status lma_built = builder_.build(lma, lma_);
    // The posture-only method walks the Motion Graph, which reads no style weight: weights it
    // ignores never keep it from generating, only the LMA column goes.
    if (!lma_built && walked_mg_) {
      lma_error_ = lma_built.error().message;
    } else {
      built = lma_built;
    }
  }
  rebuild_ms_ = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  built_ = static_cast<bool>(built);
  ++graph_version_;
  return built;
}

const Composition& DanceComposer::composition() const {
  static const Composition kEmpty;
  return editor_ ? editor_->composition() : kEmpty;
}

std::string DanceComposer::generate_problem() const {
  if (!built_) return "the graphs are not built";
  const GraphStats& s = walked().stats;
  if (s.transitions_kept > 0) return "";
  const char* graph = walked_mg_ ? "the Motion Graph" : "the LMA graph";
  return std::string("with these settings ") + graph + " keeps no cut (" +
         std::to_string(s.passing) + " pass the thresholds, " +
         (s.frames_kept > 0 ? "none of them leads back" : "0 % of frames usable") +
         "): lower Posture" + (walked_mg_ ? "" : " or Style") + " first";
}

Status DanceComposer::generate(const PolicyOptions& options, int transitions,
                               std::optional<double> seconds) {
  if (std::string problem = generate_problem(); !problem.empty()) return Error{problem};
  DanceDurationOptions duration;
  duration.policy = prepared(options);
  duration.transitions = transitions;
  duration.seconds = seconds;
  Result<ComposedDance> dance = compose_for_duration(walked(), *table_, duration);
  if (!dance) return dance.error();
  if (Status s = editor_->set(std::move(dance->composition)); !s) return s;
  dance_changed();
  terms_.assign(dance->stats.cut_terms.begin(), dance->stats.cut_terms.end());
  return Ok{};
}

Status DanceComposer::regenerate_from(int64_t frame, const PolicyOptions& asked, int transitions) {
  const PolicyOptions options = prepared(asked);
  if (!built_) return Error{"the graphs are not built"};
  if (composition().empty()) return generate(options, transitions);
  CutTermsList terms = terms_;
  const Status s = editor_->edit([&](Composition& d) -> Status {
    return compose_rest(walked(), *table_, options, frame, starts_, transitions, d, terms);
  });
  if (s) composed(std::move(terms));
  return s;
}

Result<RecomposeRequest> DanceComposer::recompose_request(int64_t frame, const PolicyOptions& asked,
                                                          int transitions,
                                                          std::optional<double> seconds) const {
  if (std::string problem = generate_problem(); !problem.empty()) return Error{problem};
  RecomposeRequest r;
  r.options = prepared(asked);
  if (r.options.plan != nullptr) r.plan = *r.options.plan;
  r.options.plan = nullptr;
  r.graph = std::make_shared<const MotionGraph>(walked());  // rebuilds go on meanwhile
  r.table = table_;
  r.clips = clips_;
  r.blend = blend_;
  r.dance = composition();
  r.starts = starts_;
  r.terms = terms_;
  r.frame = composition().empty() ? -1 : frame;
  r.transitions = transitions;
  r.seconds = seconds;
  r.dance_version = dance_version_;
  return r;
}

Status DanceComposer::adopt(RecomposedDance made, bool replace) {
  if (!editor_ || made.dance_version != dance_version_) {
    return Error{"the dance changed while it was being composed"};
  }
  // In place of the last step: the undo step before it stays, the replaced dance goes.
  const bool undone = replace && editor_->undo();
  Composition next = std::move(made.dance);
  const Status s = editor_->edit([&](Composition& d) -> Status {
    d = std::move(next);
    return Ok{};
  });
  if (!s) {
    if (undone) editor_->redo();
    return s;
  }
  const bool same_blend = made.blend.window == blend_.window && made.blend.cuts == blend_.cuts;
  if (!same_blend) {  // the blend changed meanwhile: baked again (milliseconds)
    dance_changed();
  } else {
    ++dance_version_;
    starts_ = segment_start_frames(composition());
    dance_ = std::move(made.baked);
    bake_error_ = std::move(made.bake_error);
  }
  terms_ = std::move(made.terms);
  return Ok{};
}

Status DanceComposer::take_alternative(int cut, const ui::TransitionAlternative& alternative,
                                       const PolicyOptions& asked) {
  const PolicyOptions options = prepared(asked);
  if (!built_) return Error{"the graphs are not built"};
  const Composition& now = composition();
  if (cut < 0 || static_cast<size_t>(cut) >= now.transitions.size()) {
    return Error{"no such cut"};
  }
  if (alternative.row < 0 || static_cast<size_t>(alternative.row) >= table_->size()) {
    return Error{"no such transition"};
  }
  const int more = static_cast<int>(now.transitions.size()) - cut - 1;
  // The picked cut has no terms: the user chose it, not the composer.
  std::vector<std::optional<ComposeCutTerms>> terms = terms_before(static_cast<size_t>(cut));
  terms.emplace_back();
  const Status s = editor_->edit([&](Composition& d) -> Status {
    d.segments.resize(static_cast<size_t>(cut) + 1);
    d.transitions.resize(static_cast<size_t>(cut));
    d.segments.back().last = alternative.src_frame;
    const CompositionTransition t =
        transition_from_candidate(*table_, alternative.row, alternative.score);
    d.transitions.push_back(t);
    d.segments.push_back({t.dst_clip, t.dst_frame + 1, t.dst_frame + 1});
    PolicyStats stats;
    Status rest = extend_composition(walked(), *table_, options, more, d, &stats);
    terms.insert(terms.end(), stats.cut_terms.begin(), stats.cut_terms.end());
    return rest;
  });
  if (s) composed(std::move(terms));
  return s;
}

Status DanceComposer::restore(Composition current, std::vector<Composition> undo,
                              std::vector<Composition> redo) {
  if (!editor_) return Error{"no analysis"};
  if (Status s = editor_->restore(std::move(current), std::move(undo), std::move(redo)); !s) {
    return s;
  }
  dance_changed();
  return Ok{};
}

bool DanceComposer::undo() {
  if (!editor_ || !editor_->undo()) return false;
  dance_changed();
  return true;
}

bool DanceComposer::redo() {
  if (!editor_ || !editor_->redo()) return false;
  dance_changed();
  return true;
}

std::vector<ui::TransitionAlternative> DanceComposer::alternatives(int cut) const {
  const Composition& c = composition();
  if (!built_ || cut < 0 || static_cast<size_t>(cut) >= c.transitions.size()) return {};
  const CompositionSegment& before = c.segments[static_cast<size_t>(cut)];
  const CompositionTransition& t = c.transitions[static_cast<size_t>(cut)];
  ui::AlternativeQuery query;
  query.src_clip = t.src_clip;
  query.src_frame = t.src_frame;
  query.earliest_frame = before.first;
  query.current_row = t.candidate_row;
  std::vector<ui::TransitionAlternative> out = ui::rank_alternatives(walked(), query);
  const size_t k = static_cast<size_t>(cut);
  for (ui::TransitionAlternative& a : out) {
    if (a.current && k < terms_.size()) a.terms = terms_[k];
  }
  return out;
}

std::vector<std::optional<ComposeCutTerms>> DanceComposer::terms_before(size_t cuts) const {
  std::vector<std::optional<ComposeCutTerms>> out(
      terms_.begin(), terms_.begin() + static_cast<std::ptrdiff_t>(std::min(cuts, terms_.size())));
  out.resize(cuts);
  return out;
}

void DanceComposer::composed(std::vector<std::optional<ComposeCutTerms>> terms) {
  dance_changed();
  terms_ = std::move(terms);
}

void DanceComposer::dance_changed() {
  ++dance_version_;
  terms_.clear();
  const Composition& c = composition();
  starts_ = segment_start_frames(c);
  dance_.reset();
  bake_error_.clear();
  if (c.empty()) return;
  Result<Clip> baked = bake_composition(c, clips_, blend_, "dance");
  if (baked) {
    dance_ = std::move(baked).value();
  } else {
    bake_error_ = baked.error().message;
  }
}

PreparedComposer prepare_composer(std::shared_ptr<const CachedAnalysis> analysis,
                                  std::span<const LoadedClip> clips,
                                  std::span<const std::string> paths, const GraphParams& params,
                                  const PolicyOptions& policy, int transitions,
                                  const BlendOptions& blend, int example) {
  PreparedComposer out;
  out.composer = std::make_unique<DanceComposer>();
  out.built_with = params;
  if (!analysis) {
    out.error = "Cannot compose: no analysis";
    return out;
  }
  Result<std::vector<Clip>> ordered = clips_in_analysis_order(*analysis, clips, paths);
  const Status set = ordered ? out.composer->set_library(analysis, std::move(ordered).value())
                             : Status(ordered.error());
  if (!set) {
    out.error = "Cannot compose: " + set.error().message;
    return out;
  }
  // The style guide reads every clip's joints: here, off the UI thread. A library without it
  // still plays the paper's posture and similarity rules; problem() says why the others cannot.
  Result<std::vector<CanonicalMotion>> canonical =
      canonical_in_analysis_order(*analysis, clips, paths);
  if (canonical) out.composer->set_motions(std::move(canonical).value());
  if (example >= 0) (void)out.composer->set_example(example);
  if (Status b = out.composer->set_blend(blend); !b) {
    out.error = "Cannot bake with the project's blend: " + b.error().message;
  }
  if (Status built = out.composer->rebuild(params); !built) {
    out.error = built.error().message;
    return out;
  }
  if (Status made = out.composer->generate(policy, transitions); !made) {
    out.error = "Could not compose a dance: " + made.error().message;
  }
  return out;
}

}  // namespace ks::desktop
