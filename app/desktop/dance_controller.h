#pragma once
// The dance and the timeline in the desktop program, without any drawing: what the viewport
// plays (a library clip, a transition preview or the composed dance), the composer made ready
// from each new analysis off the UI thread, the graph panel's settings and the rebuilds they
// ask for, the timeline's segments, cuts and alternatives, and the edits the timeline asks for.
// The viewport itself (stage, transport, camera) is the program's: it is reached through
// ClipViewport.

#include <array>
#include <cstdint>
#include <future>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "app/desktop/dance_composer.h"
#include "app/desktop/dance_plan.h"
#include "app/desktop/dance_recipes.h"
#include "core/base/result.h"
#include "core/io/project_file.h"
#include "ui/graph_panel.h"
#include "ui/heatmap_panel.h"
#include "ui/panel_settings.h"
#include "ui/segment_colours.h"
#include "ui/timeline_panel.h"

namespace ks::desktop {

class LibraryController;

/// Frames before a cut from which its ghost shows.
inline constexpr int64_t kGhostLead = 30;

/// Where the program shows a clip: the 3D stage with its transport and camera.
class ClipViewport {
 public:
  virtual ~ClipViewport() = default;
  /// Shows `clip`: from its first frame with the camera framing it, or, for an edited dance,
  /// keeping the playhead and the camera.
  virtual void show(const Clip& clip, bool from_start) = 0;
  /// The frame the playhead is on.
  virtual int64_t frame() const = 0;
};

/// What the timeline shows this frame, with the cut its edits apply to.
struct TimelineFrame {
  /// The panel's view (spans into the controller).
  ui::TimelineView view;
  /// The cut nearest the playhead while the dance plays, else -1.
  int cut = -1;
  /// True when the strip shows the composed dance.
  bool dance = false;
};

/// The dance, what plays in the viewport and what the graph and timeline panels show of it.
class DanceController {
 public:
  /// Clips come from `library`; what plays is shown in `viewport`. Both outlive the controller.
  DanceController(LibraryController& library, ClipViewport& viewport);
  /// Waits for a composer being made ready (it reads the library).
  ~DanceController();
  DanceController(const DanceController&) = delete;
  DanceController& operator=(const DanceController&) = delete;

  /// Loads `inputs` into the library (LibraryController::add) and shows the first new clip.
  void add_clips(const std::vector<std::string>& inputs);
  /// Shows library clip `index` (the timeline shows it as a single segment).
  void select(int index);
  /// Shows a transition of the similarity map: two seconds of clip A up to its frame, blended
  /// into two seconds of clip B after its frame, with the candidate's alignment.
  Status preview_transition(const ui::HeatmapAction& action);
  /// The clip the viewport plays: the baked dance, a preview or the library clip picked last.
  const Clip* shown_clip() const;

  /// Once an analysis is ready, a worker thread matches the clips, builds the graphs from the
  /// sliders and composes a first dance; when it is done the composer is taken over (the
  /// pending dance of an opened project restored) and the graphs follow sliders moved
  /// meanwhile. Call it every frame. True in the frame a composer with a library is taken over.
  bool adopt_analysis();
  /// True while a composer is being made ready (the library must not change).
  bool preparing() const { return preparing_.valid(); }
  /// Waits for a composer being made ready and drops it.
  void finish_preparing();
  /// Waits until a composer being made ready is done (the next adopt_analysis takes it over).
  void wait_for_preparation() const {
    if (preparing_.valid()) preparing_.wait();
  }
  /// Forgets the composer, the dance and what plays (the library is being replaced).
  void reset();
  /// The dance of an opened project, restored with its history once its analysis is ready.
  /// `made_with`, when given, is the analysis (.ksa) the dance was made with: while its files
  /// changed since (stale), the dance is not restored (its clip indices may name other clips)
  /// and dance_message() says why.
  void set_pending(std::optional<ProjectComposition> dance, std::string made_with = {}) {
    pending_ = std::move(dance);
    pending_made_with_ = std::move(made_with);
  }
  /// See set_pending; empty once restored.
  const std::optional<ProjectComposition>& pending() const { return pending_; }

  /// Rebuilds the graphs from the settings; a failure is shown in the graph panel.
  void rebuild_graphs();
  /// Composes a new dance with the settings and plays it from its start.
  void generate_dance();
  /// A threshold, weight or the method moved: rebuilds the graphs (milliseconds, so the panel's
  /// counts are current) and, unless the dance is kept, composes the dance again from the
  /// playhead on in the background; a newer move supersedes a run still going.
  void sliders_moved();
  /// Composes the dance in the background: from the playhead on (`from_playhead`, as a slider
  /// move or "regenerate" asks) or a new one (Generate), with the settings as they are now.
  /// A run still going is cancelled; its result is never taken.
  void start_recompose(bool from_playhead, bool slider = false);
  /// Takes over a finished background composition (one undo step; a slider drag's runs make
  /// one step together). Call it every frame. True in the frame a run ended.
  bool poll_recompose();
  /// Waits up to `seconds` for a background composition and takes it over. For tests and the
  /// screenshot mode. True when none runs any more.
  bool wait_for_recompose(double seconds);
  /// Wall time of the last background composition taken over (composing and baking), ms.
  double last_recompose_ms() const { return last_recompose_ms_; }
  /// True while a dance is composed in the background.
  bool recomposing() const { return recompose_.state() == RunState::running; }
  /// The "keep dance" toggle: while set, slider moves leave the dance as it is.
  bool& keep_dance() { return keep_dance_; }
  /// Whether a slider is being dragged now (an item of the window is active): the runs of one
  /// drag make one undo step.
  void set_dragging(bool dragging) { dragging_ = dragging; }
  /// Composes, with the compose rule and the settings, a new dance of `seconds` whose cuts fall
  /// on `music`'s cut times (as synth --music does), and plays it from its start.
  void generate_to_music(const MusicCuts& music, double seconds);
  /// After an edit (or undo, redo), shows the new dance in the viewport and the timeline.
  void sync_dance();
  /// Applies the undo, redo, regenerate and pick asked for at `cut` while the dance plays.
  void apply(const ui::TimelineRequest& request, int cut);

  /// What the graph panel shows this frame.
  ui::GraphView graph_view();
  /// Does what the graph panel asked (a new dance) and shows the result.
  void after_graph_panel(const ui::GraphRequest& asked);
  /// What the timeline shows this frame.
  TimelineFrame timeline();
  /// Does what the timeline asked of what `shown` showed.
  void after_timeline(const ui::TimelineRequest& asked, const TimelineFrame& shown);
  /// While the playhead is within kGhostLead frames before a cut and the ghost is on: the
  /// dance frame just after the cut's blend, whose pose the ghost shows (and the cut's frame
  /// in `cut_frame`); -1 for no ghost.
  int ghost_frame(int* cut_frame = nullptr) const;

  /// Blends cut `cut` of the dance over `window` frames from now on (the others keep theirs);
  /// the dance is baked again. A window out of [1, 60] is refused.
  Status set_cut_blend(int cut, int window);
  /// The policy options and blend windows of the project (its intervals, minimum segment,
  /// novelty memory, the composer's weights; the graph panel's rule and seed replace its kind and
  /// seed): every dance from now on is composed with them and baked with `blend`. A blend the
  /// dance cannot be baked with is refused (dance_message() says why) and the last one kept.
  void set_dance_options(const PolicyOptions& policy, const BlendOptions& blend);
  /// Follows `spec` (a plan file's, or the Plan panel's): resolved against the library now, or
  /// once the analysis is ready; the rule, seed, cuts and blend the plan sets replace the
  /// panel's, and a new dance is composed with it. A plan that does not resolve is kept for the
  /// panel but not followed; the error names the field, and dance_message() shows it.
  Status use_plan(const PlanSpec& spec);
  /// Stops following a plan (the dance stays as it is).
  void clear_plan();
  /// The plan in use (followed, or waiting for the analysis), or nullopt.
  const std::optional<PlanSpec>& plan() const { return plan_spec_; }
  /// True when the plan in use is resolved and followed by the composer.
  bool plan_followed() const { return plan_settings_.has_value(); }
  /// The options every dance is composed with: the project's, with the panel's rule and seed.
  PolicyOptions policy_options() const;
  /// The blend windows dances are baked with.
  const BlendOptions& blend() const { return blend_; }
  /// The graph panel's settings.
  ui::GraphSettings& settings() { return settings_; }
  /// The composer (never null; without a library before the first analysis).
  const DanceComposer& composer() const { return *composer_; }
  /// The graph panel's settings.
  const ui::GraphSettings& settings() const { return settings_; }
  /// Library index of the clip the viewport plays, or -1 (a dance or a preview plays).
  int current() const { return current_; }
  /// True while the viewport plays the composed dance.
  bool showing_dance() const { return showing_dance_; }
  /// Names of the analysed clips, in analysis order.
  std::span<const std::string> clip_names() const { return clip_names_; }
  /// Why the dance could not be made or played, or empty.
  const std::string& dance_message() const { return dance_message_; }
  /// The settings each dance of the session was made with.
  const DanceRecipes& recipes() const { return recipes_; }

 private:
  void sync_example();
  Status apply_plan();
  void take_over(PreparedComposer ready);
  void restore_pending_dance(const std::string& stale);
  const std::vector<ui::TransitionAlternative>& alternatives(int cut);
  void show_single(std::vector<std::string> names, std::vector<ui::TimelineSegment> segments,
                   std::vector<int64_t> starts, const Clip& clip);

  LibraryController& library_;
  ClipViewport& viewport_;
  std::unique_ptr<DanceComposer> composer_ = std::make_unique<DanceComposer>();
  const CachedAnalysis* adopted_ = nullptr;  // the analysis the composer was given
  ui::GraphSettings settings_;
  PolicyOptions base_policy_;  // the project's; kind and seed come from settings_
  BlendOptions blend_;
  std::optional<PlanSpec> plan_spec_;
  std::optional<PlanSettings> plan_settings_;  // set while plan_spec_ is followed
  std::array<std::string, ui::kPolicyCount> policy_problems_;
  DanceRecipes recipes_;
  ui::GraphSettings preparing_with_;  // the settings a composer being made ready was given
  std::optional<ProjectComposition> pending_;
  std::string pending_made_with_;
  std::string graph_message_;
  // The Posture slider's histogram, recounted when the library or the scale changes.
  ui::PostureHistogram posture_histogram_;
  std::string dance_message_;
  int current_ = -1;                  // library clip shown, or -1
  std::optional<Clip> preview_clip_;  // the transition preview shown in the viewport
  bool showing_dance_ = false;
  int shown_dance_version_ = -1;          // -1: the next dance shown starts from its beginning
  std::vector<std::string> clip_names_;   // analysis order
  std::vector<std::string> short_names_;  // what the timeline's blocks show of them
  ui::ClipColours colours_;
  std::vector<ui::TimelineSegment> dance_segments_;
  std::vector<double> cut_scores_;
  std::vector<ui::TransitionAlternative> alternatives_;
  int alternatives_cut_ = -2, alternatives_dance_ = -1, alternatives_graph_ = -1;
  bool show_ghost_ = true;
  // The single clip (or preview) the timeline shows while no dance plays.
  std::vector<std::string> single_name_;
  std::vector<ui::TimelineSegment> single_segment_;
  std::vector<int64_t> single_starts_;
  // A slider change and the dance it recomposed: undo goes back to `before`, redo to `after`.
  struct SliderStep {
    Composition made;
    GraphParams before, after;
  };
  void restore_sliders(const Composition& dance, bool undo);
  GraphParams built_params_;  // what the graphs were last built with
  bool keep_dance_ = false;
  bool dragging_ = false;
  bool slider_step_open_ = false;           // the drag's step exists: its next run replaces it
  std::optional<GraphParams> drag_before_;  // the sliders before the drag began
  std::vector<SliderStep> slider_steps_;
  ui::GraphSettings recompose_settings_;  // the settings of the current run
  bool recompose_slider_ = false;
  bool recompose_taken_ = true;
  double last_recompose_ms_ = 0.0;  // the current run's outcome was taken over
  std::optional<double> recompose_seconds_;
  // The background composition; declared after the composer, so it ends before it goes.
  BackgroundRun<RecomposedDance> recompose_;
  // The background preparation of a new analysis; declared last, so that it is waited for
  // before anything it reads goes away.
  std::future<PreparedComposer> preparing_;
};

}  // namespace ks::desktop
