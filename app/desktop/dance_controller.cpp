#include "app/desktop/dance_controller.h"

#include <algorithm>
#include <chrono>
#include <cinttypes>
#include <cstdio>

#include "app/desktop/library_controller.h"
#include "core/io/analysis_cache.h"
#include "core/synthesis/transition_blend.h"
#include "ui/clip_short_names.h"
#include "ui/timeline_geometry.h"

namespace ks::desktop {

namespace {

// The stale message of the analysis `made_with` a dance was made with, when its files changed
// since; else empty, also when it cannot be read (a cleared cache: the dance is then only
// checked against the new analysis).
std::string stale_reason(const std::string& made_with) {
  if (made_with.empty()) return "";
  Result<CachedAnalysis> old = load_analysis(made_with);
  if (!old || is_fresh(*old)) return "";
  return stale_analysis_error(made_with, old->recipe).message;
}

}  // namespace

DanceController::DanceController(LibraryController& library, ClipViewport& viewport)
    : library_(library), viewport_(viewport) {}

DanceController::~DanceController() {
  finish_preparing();
}

void DanceController::add_clips(const std::vector<std::string>& inputs) {
  // New clips are shown at once, so the user sees what was just added.
  if (const int first = library_.add(inputs); first >= 0) select(first);
}

void DanceController::select(int index) {
  current_ = index;
  preview_clip_.reset();
  showing_dance_ = false;
  const Clip& clip = library_.library().clips()[static_cast<size_t>(index)].clip;
  show_single({clip.name}, {{0, 0, std::max(clip.frame_count - 1, 0)}}, {0, clip.frame_count},
              clip);
}

void DanceController::show_single(std::vector<std::string> names,
                                  std::vector<ui::TimelineSegment> segments,
                                  std::vector<int64_t> starts, const Clip& clip) {
  single_name_ = std::move(names);
  single_segment_ = std::move(segments);
  single_starts_ = std::move(starts);
  viewport_.show(clip, true);
}

Status DanceController::preview_transition(const ui::HeatmapAction& a) {
  const std::span<const Clip> clips = composer_->clips();
  const int32_t i = a.candidate.frame_a, j = a.candidate.frame_b;
  const int32_t last_b = clips[static_cast<size_t>(a.clip_b)].frame_count - 1;
  Composition preview;
  preview.segments = {{a.clip_a, std::max(0, i - 60), i},
                      {a.clip_b, j + 1, std::min(last_b, j + 60)}};
  preview.transitions = {
      transition_from_candidate(composer_->table(), a.candidate.row, a.candidate.posture)};
  Result<Clip> baked = bake_composition(preview, clips, {}, "transition preview");
  if (!baked) return Error{"Cannot preview this transition: " + baked.error().message};
  preview_clip_ = std::move(baked).value();
  showing_dance_ = false;
  const int32_t cut = i - preview.segments[0].first + 1;
  current_ = -1;  // shown_clip() is the preview now
  show_single(
      {clip_names_[static_cast<size_t>(a.clip_a)], clip_names_[static_cast<size_t>(a.clip_b)]},
      {{0, preview.segments[0].first, i}, {1, j + 1, preview.segments[1].last}},
      {0, cut, preview_clip_->frame_count}, *preview_clip_);
  return Ok{};
}

const Clip* DanceController::shown_clip() const {
  if (showing_dance_) return composer_->dance();
  if (current_ < 0) return preview_clip_ ? &*preview_clip_ : nullptr;
  return &library_.library().clips()[static_cast<size_t>(current_)].clip;
}

PolicyOptions DanceController::policy_options() const {
  PolicyOptions options = base_policy_;
  options.kind = settings_.policy;
  options.seed = settings_.seed;
  options.guide = nullptr;  // the composer's own (the library's style, the example picked)
  options.plan = nullptr;   // the composer's own too (the plan followed)
  if (plan_settings_) {
    options.start_clip = plan_settings_->dance.policy.start_clip;
    options.start_frame = plan_settings_->dance.policy.start_frame;
  }
  return options;
}

Status DanceController::use_plan(const PlanSpec& spec) {
  if (Status valid = validate_plan(spec); !valid) {
    dance_message_ = valid.error().message;
    return valid;
  }
  plan_spec_ = spec;
  plan_settings_.reset();
  if (!composer_->has_library()) return Ok{};  // resolved once the analysis is ready
  if (Status s = apply_plan(); !s) return s;
  generate_dance();
  if (!dance_message_.empty()) return Error{dance_message_};
  return Ok{};
}

void DanceController::clear_plan() {
  plan_spec_.reset();
  plan_settings_.reset();
  (void)composer_->set_plan(std::nullopt);
}

// Resolves the plan in use against the composer's library and follows it.
Status DanceController::apply_plan() {
  plan_settings_.reset();
  (void)composer_->set_plan(std::nullopt);
  Result<DesktopPlan> resolved = resolve_desktop_plan(*plan_spec_, *composer_);
  Status followed =
      resolved ? composer_->set_plan(std::move(resolved->plan)) : Status(resolved.error());
  if (!followed) {
    dance_message_ = "The plan is not followed: " + followed.error().message;
    std::fprintf(stderr, "kinesphere: %s\n", dance_message_.c_str());
    return followed;
  }
  const PlanSpec& spec = *plan_spec_;
  const PlanSettings& set = resolved->settings;
  if (spec.policy) settings_.policy = set.dance.policy.kind;
  if (spec.seed) settings_.seed = set.dance.policy.seed;
  if (spec.transitions) settings_.transitions = std::clamp(set.dance.transitions, 1, 200);
  if (spec.blend || !spec.cut_blends.empty()) {
    blend_ = set.blend;
    if (Status b = composer_->set_blend(blend_); !b) dance_message_ = b.error().message;
  }
  plan_settings_ = set;
  return Ok{};
}

void DanceController::set_dance_options(const PolicyOptions& policy, const BlendOptions& blend) {
  base_policy_ = policy;
  if (Status valid = validate_blend_options(blend); !valid) {
    dance_message_ = "The project's blend is not used: " + valid.error().message;
    return;
  }
  blend_ = blend;
  if (Status s = composer_->set_blend(blend_); !s) dance_message_ = s.error().message;
}

// The example clip the panel picked, given to the composer when it changed (milliseconds).
void DanceController::sync_example() {
  if (!composer_->has_library() || composer_->guide().example() == settings_.example_clip) return;
  if (recompose_.busy()) return;  // a run reads the guide: changed once it ended
  if (Status s = composer_->set_example(settings_.example_clip); !s) {
    dance_message_ = "Cannot follow that clip: " + s.error().message;
    settings_.example_clip = composer_->guide().example();
  }
}

bool DanceController::adopt_analysis() {
  const std::shared_ptr<const CachedAnalysis>& result = library_.job().result();
  if (result && result.get() != adopted_ && !preparing_.valid()) {
    adopted_ = result.get();
    preparing_with_ = settings_;
    const GraphParams params = settings_.params;
    const PolicyOptions policy = policy_options();
    const int transitions = settings_.transitions;
    const BlendOptions blend = blend_;
    const int example = settings_.example_clip;
    const std::string made_with = pending_ ? pending_made_with_ : std::string();
    // The library is not changed while this runs (dropped files wait, see preparing()).
    preparing_ = std::async(
        std::launch::async, [this, result, params, policy, transitions, blend, example, made_with] {
          const ClipLibrary& clips = library_.library();
          PreparedComposer ready = prepare_composer(result, clips.clips(), clips.paths(), params,
                                                    policy, transitions, blend, example);
          ready.pending_stale = stale_reason(made_with);  // reads every input: off the UI thread
          return ready;
        });
  }
  if (!preparing_.valid() ||
      preparing_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
    return false;
  }
  take_over(preparing_.get());
  return composer_->has_library();
}

void DanceController::take_over(PreparedComposer ready) {
  recompose_.finish();  // a run reads the composer being replaced
  slider_steps_.clear();
  slider_step_open_ = false;
  drag_before_.reset();
  composer_ = std::move(ready.composer);
  built_params_ = ready.built_with;
  alternatives_cut_ = -2;
  graph_message_.clear();
  dance_message_.clear();
  if (!composer_->has_library()) {
    graph_message_ = ready.error;
    std::fprintf(stderr, "kinesphere: %s\n", graph_message_.c_str());
    return;
  }
  recipes_.clear();
  recipes_.remember(composer_->composition(), preparing_with_);  // the worker's first dance
  const bool restoring = pending_ && !pending_->composition.empty();
  restore_pending_dance(ready.pending_stale);  // an opened project's dance, with its history
  clip_names_.clear();
  short_names_.clear();
  for (const LibraryClip& clip : composer_->analysis()->clips) clip_names_.push_back(clip.name);
  short_names_ = ui::distinguishing_names(clip_names_);
  colours_ = ui::clip_colours(clip_names_);
  if (!composer_->has_graphs()) {
    graph_message_ = ready.error;
    return;
  }
  std::fprintf(stderr,
               "kinesphere: graphs rebuilt in %.2f ms: MG %" PRId64
               " transitions (%.1f %% of "
               "frames), %s %" PRId64 " transitions (%.1f %%)\n",
               composer_->rebuild_ms(), composer_->mg().stats.transitions_kept,
               100.0 * composer_->mg().stats.coverage,
               graph_method_name(composer_->lma().params.method),
               composer_->lma().stats.transitions_kept, 100.0 * composer_->lma().stats.coverage);
  // Sliders moved while the worker ran: the graphs follow them now (milliseconds).
  if (settings_.params != ready.built_with) rebuild_graphs();
  // A plan given before the analysis was ready: followed now; a restored dance stays as it was.
  if (plan_spec_ && apply_plan() && !restoring) generate_dance();
  settings_.example_clip = composer_->guide().example();  // -1 when the one asked was refused
  if (composer_->composition().empty()) {
    dance_message_ = ready.error + " (try lower Posture or Style thresholds in the Graph panel)";
    std::fprintf(stderr, "kinesphere: %s\n", ready.error.c_str());
    return;
  }
  showing_dance_ = true;
  shown_dance_version_ = -1;
  std::fprintf(
      stderr, "kinesphere: composed a dance of %zu transitions, %.1f s%s%s\n",
      composer_->composition().transitions.size(),
      play_seconds(composer_->composition().frame_count(), 30.0),
      composer_->dance() ? "" : "; it cannot be played: ", composer_->bake_error().c_str());
}

void DanceController::restore_pending_dance(const std::string& stale) {
  if (!pending_) return;
  ProjectComposition d = std::move(*pending_);
  pending_.reset();
  if (d.composition.empty()) return;
  if (!stale.empty()) {  // the project file keeps the dance; it is just not played here
    dance_message_ = "The project's dance was not restored: " + stale;
    std::fprintf(stderr, "kinesphere: %s\n", dance_message_.c_str());
    return;
  }
  const size_t undo = d.history.size(), redo = d.redo.size();
  if (Status s =
          composer_->restore(std::move(d.composition), std::move(d.history), std::move(d.redo));
      !s) {
    dance_message_ = "The project's dance does not fit its library: " + s.error().message;
    std::fprintf(stderr, "kinesphere: %s\n", dance_message_.c_str());
    return;
  }
  std::fprintf(stderr,
               "kinesphere: restored dance \"%s\" of the project: %zu transitions, %" PRId64
               " frames, %zu undo and %zu redo steps\n",
               d.name.c_str(), composer_->composition().transitions.size(),
               composer_->composition().frame_count(), undo, redo);
}

void DanceController::finish_preparing() {
  if (preparing_.valid()) preparing_.get();
}

void DanceController::reset() {
  finish_preparing();
  recompose_.finish();
  slider_steps_.clear();
  slider_step_open_ = false;
  drag_before_.reset();
  composer_ = std::make_unique<DanceComposer>();
  adopted_ = nullptr;
  showing_dance_ = false;
  shown_dance_version_ = -1;
  current_ = -1;
  preview_clip_.reset();
  clip_names_.clear();
  short_names_.clear();
  dance_segments_.clear();
  cut_scores_.clear();
  alternatives_.clear();
  alternatives_cut_ = -2;
  graph_message_.clear();
  dance_message_.clear();
  pending_.reset();
  plan_settings_.reset();  // the plan in use is resolved again against the next library
}

void DanceController::rebuild_graphs() {
  const Status built = composer_->rebuild(settings_.params);
  graph_message_ = built ? "" : built.error().message;
  built_params_ = settings_.params;
}

void DanceController::generate_dance() {
  const std::optional<double> seconds =
      plan_settings_ ? plan_settings_->dance.seconds : std::optional<double>();
  const Status made = composer_->generate(policy_options(), settings_.transitions, seconds);
  // A dance of so many seconds has as many cuts as it took: regenerating keeps that many.
  if (made && seconds) {
    settings_.transitions =
        std::clamp(static_cast<int>(composer_->composition().transitions.size()), 1, 200);
  }
  dance_message_ = made ? ""
                        : "Could not compose a dance: " + made.error().message +
                              " (try lower Posture or Style thresholds in the Graph panel)";
  if (made) {
    showing_dance_ = true;
    recipes_.remember(composer_->composition(), settings_);
  }
  shown_dance_version_ = -1;  // a new dance starts from its beginning, framed anew
}

void DanceController::generate_to_music(const MusicCuts& music, double seconds) {
  PolicyOptions options = policy_options();
  options.kind = PolicyKind::compose;
  options.music = &music;
  const Status made = composer_->generate(options, settings_.transitions, seconds);
  if (made) {
    settings_.transitions =
        std::clamp(static_cast<int>(composer_->composition().transitions.size()), 1, 200);
  }
  dance_message_ = made ? ""
                        : "Could not compose a dance to the music: " + made.error().message +
                              " (try lower Posture or Style thresholds in the Graph panel)";
  if (made) {
    showing_dance_ = true;
    recipes_.remember(composer_->composition(), settings_);
  }
  shown_dance_version_ = -1;
}

void DanceController::sync_dance() {
  if (!showing_dance_ || composer_->dance_version() == shown_dance_version_) return;
  const bool from_start = shown_dance_version_ < 0;
  shown_dance_version_ = composer_->dance_version();
  const Composition& dance = composer_->composition();
  dance_segments_.clear();
  cut_scores_.clear();
  for (const CompositionSegment& s : dance.segments) {
    dance_segments_.push_back({s.clip, s.first, s.last});
  }
  for (const CompositionTransition& t : dance.transitions) cut_scores_.push_back(t.score);
  if (const Clip* baked = composer_->dance()) {
    viewport_.show(*baked, from_start);
  } else if (!composer_->bake_error().empty()) {
    dance_message_ = "The dance cannot be played: " + composer_->bake_error();
  }
}

// Ranked again only when the cut, the dance or the graphs changed.
const std::vector<ui::TransitionAlternative>& DanceController::alternatives(int cut) {
  if (cut != alternatives_cut_ || composer_->dance_version() != alternatives_dance_ ||
      composer_->graph_version() != alternatives_graph_) {
    alternatives_cut_ = cut;
    alternatives_dance_ = composer_->dance_version();
    alternatives_graph_ = composer_->graph_version();
    alternatives_ = composer_->alternatives(cut);
  }
  return alternatives_;
}

void DanceController::apply(const ui::TimelineRequest& request, int cut) {
  Status done = Ok{};
  if (request.undo || request.redo || request.regenerate || request.pick >= 0) {
    recompose_.cancel();  // the dance is edited: a run for the dance as it was is not taken
    slider_step_open_ = false;
  }
  if (request.undo) {
    const Composition from = composer_->composition();
    if (composer_->undo()) restore_sliders(from, true);
  }
  if (request.redo && composer_->redo()) restore_sliders(composer_->composition(), false);
  if (request.regenerate) start_recompose(true);
  if (request.pick >= 0 && static_cast<size_t>(request.pick) < alternatives_.size()) {
    done = composer_->take_alternative(cut, alternatives_[static_cast<size_t>(request.pick)],
                                       policy_options());
  }
  if (request.cut_blend >= 1 && cut >= 0) done = set_cut_blend(cut, request.cut_blend);
  if (!done) dance_message_ = done.error().message;
  if (done && request.pick >= 0) {
    dance_message_.clear();
    recipes_.remember(composer_->composition(), settings_);
  }
}

ui::GraphView DanceController::graph_view() {
  ui::GraphView graph;
  graph.ready = composer_->has_graphs();
  if (composer_->has_graphs()) {
    graph.mg = &composer_->mg().stats;
    graph.lma = composer_->has_lma() ? &composer_->lma().stats : nullptr;
    graph.rebuild_ms = &composer_->rebuild_ms();
    graph.mixed_skeleton_cuts = composer_->mixed_skeleton_rows();
  }
  if (composer_->analysis() != nullptr) {
    graph.posture_floor = composer_->analysis()->recipe.min_posture;
  }
  if (composer_->has_graphs() && composer_->mg().library != nullptr) {
    ui::update_posture_histogram(posture_histogram_, *composer_->mg().library,
                                 settings_.params.posture_norm, graph.posture_floor);
    graph.posture_histogram = &posture_histogram_;
  }
  graph.message = &graph_message_;
  if (composer_->has_library()) {
    graph.rebuild = [this] { sliders_moved(); };
    graph.keep_dance = &keep_dance_;
    graph.composing = recomposing();
    graph.lma_note = composer_->lma_error();
    if (composer_->has_graphs()) graph.cannot_generate = composer_->generate_problem();
  }
  const Composition& dance = composer_->composition();
  graph.made_with = made_with_text(dance, recipes_.find(dance), settings_);
  for (size_t k = 0; k < policy_problems_.size(); ++k) {
    policy_problems_[k] = composer_->has_library()
                              ? composer_->guide().problem(static_cast<PolicyKind>(k))
                              : std::string();
  }
  graph.policy_problems = policy_problems_;
  const std::string& rule = policy_problems_[static_cast<size_t>(settings_.policy)];
  if (graph.cannot_generate.empty() && !rule.empty()) {
    graph.cannot_generate = std::string("the rule ") + policy_name(settings_.policy) + ": " + rule;
  }
  graph.clip_names = clip_names_;
  return graph;
}

void DanceController::after_graph_panel(const ui::GraphRequest& asked) {
  sync_example();
  if (asked.generate && composer_->generate_problem().empty()) start_recompose(false);
  poll_recompose();
  sync_dance();
}

TimelineFrame DanceController::timeline() {
  TimelineFrame shown;
  ui::TimelineView& view = shown.view;
  shown.dance = showing_dance_ && composer_->dance() != nullptr;
  if (shown.dance) {
    view.segment_starts = composer_->segment_starts();
    view.segments = dance_segments_;
    view.clip_names = clip_names_;
    view.short_names = short_names_;
    view.colours = &colours_;
    shown.cut = ui::nearest_cut(view.segment_starts, viewport_.frame());
    view.selected_cut = shown.cut;
    view.cut_scores = cut_scores_;
    view.alternatives = alternatives(shown.cut);
    if (shown.cut >= 0) view.cut_blend = composer_->blend().window_of(shown.cut);
    view.title = "Dance";
    view.is_dance = true;
    view.can_undo = composer_->can_undo();
    view.can_redo = composer_->can_redo();
    view.can_regenerate = composer_->has_graphs();
    view.ghost = &show_ghost_;
  } else if (current_ >= 0 || preview_clip_) {
    view.segment_starts = single_starts_;
    view.segments = single_segment_;
    view.clip_names = single_name_;
    view.title = single_name_.front();
    view.dance_available = composer_->dance() != nullptr;
  }
  view.message = dance_message_;
  return shown;
}

void DanceController::after_timeline(const ui::TimelineRequest& asked, const TimelineFrame& shown) {
  if (shown.dance) apply(asked, shown.cut);
  if (!shown.dance && asked.show_dance && composer_->dance() != nullptr) {
    showing_dance_ = true;
    shown_dance_version_ = -1;
  }
  sync_dance();
}

int DanceController::ghost_frame(int* cut_frame) const {
  if (!show_ghost_ || !showing_dance_ || composer_->dance() == nullptr) return -1;
  const std::vector<int64_t>& starts = composer_->segment_starts();
  if (starts.size() < 3) return -1;
  const int64_t now = viewport_.frame();
  const auto next = std::upper_bound(starts.begin() + 1, starts.end() - 1, now);
  if (next == starts.end() - 1 || *next - now > kGhostLead) return -1;
  if (cut_frame != nullptr) *cut_frame = static_cast<int>(*next);
  return static_cast<int>(std::min<int64_t>(
      *next + composer_->blend().window_of(static_cast<int32_t>(next - starts.begin() - 1)),
      composer_->dance()->frame_count - 1));
}

}  // namespace ks::desktop
