#include "app/desktop/app.h"

#include <algorithm>
#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <future>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <vector>

#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "app/desktop/analysis_cache_location.h"
#include "app/desktop/analysis_job.h"
#include "app/desktop/analysis_view.h"
#include "app/desktop/clip_library.h"
#include "app/desktop/dance_composer.h"
#include "app/desktop/evaluation_job.h"
#include "app/desktop/gl_window.h"
#include "app/desktop/heatmap_job.h"
#include "app/desktop/project_session.h"
#include "app/desktop/recent_projects.h"
#include "app/desktop/screenshot.h"
#include "app/desktop/stage.h"
#include "core/io/clip_export.h"
#include "core/graph/heatmap_kept.h"
#include "core/io/project_file.h"
#include "core/synthesis/style_guide.h"
#include "core/synthesis/transition_blend.h"
#include "render/camera.h"
#include "render/rgba_texture.h"
#include "ui/analysis_panel.h"
#include "ui/evaluation_panel.h"
#include "ui/export_dialog.h"
#include "ui/file_dialog.h"
#include "ui/graph_panel.h"
#include "ui/heatmap_panel.h"
#include "ui/joint_map_editor.h"
#include "ui/joint_map_fixit.h"
#include "ui/library_panel.h"
#include "ui/main_menu.h"
#include "ui/panel_layout.h"
#include "ui/segment_colours.h"
#include "ui/timeline_geometry.h"
#include "ui/timeline_panel.h"
#include "ui/transport.h"
#include "ui/viewport_input.h"

namespace ks::desktop {
namespace {

constexpr float kFontSize = 15.0f;
constexpr int64_t kGhostLead = 30;  // frames before a cut from which its ghost shows
constexpr const char* kFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
const float kBackground[3] = {0.13f, 0.14f, 0.16f};

// CPU time of the calling thread in milliseconds (wall time where there is no such clock): what
// the UI thread spends on a frame, whatever else the machine is doing.
double thread_cpu_ms() {
#if defined(CLOCK_THREAD_CPUTIME_ID)
  timespec t{};
  if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t) == 0) return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
#endif
  return std::chrono::duration<double, std::milli>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// Where ImGui keeps the user's panel arrangement between runs.
std::string ini_path() {
  namespace fs = std::filesystem;
  const fs::path folder = config_folder();
  if (folder.empty()) return "kinesphere-imgui.ini";
  std::error_code ec;
  fs::create_directories(folder, ec);
  return (folder / "imgui.ini").string();
}

// The program once its window and GL context exist.
class DesktopApp {
 public:
  DesktopApp(GLFWwindow* window, Stage stage, const DesktopOptions& options)
      : window_(window), stage_(std::move(stage)), options_(options) {}

  // Sets up ImGui and the window callbacks; the object must not move afterwards.
  void start() {
    glfwSetWindowUserPointer(window_, this);
    glfwSetDropCallback(window_, [](GLFWwindow* window, int count, const char** paths) {
      auto* app = static_cast<DesktopApp*>(glfwGetWindowUserPointer(window));
      for (int i = 0; i < count; ++i) app->dropped_.emplace_back(paths[i]);
    });
    start_imgui();
    recent_ = load_recent_projects(recent_projects_file());
    if (options_.project) {
      open_project(*options_.project);
    } else {
      add_to_library(options_.inputs.empty() ? std::vector<std::string>{kDefaultLibrary}
                                             : options_.inputs);
    }
  }

  // Runs the frame loop; returns the exit code.
  int run() {
    // A screenshot shows the finished analysis, so it waits for it before counting frames.
    if (options_.screenshot) {
      while (!job_.wait(0.1) && !glfwWindowShouldClose(window_)) glfwPollEvents();
      report_analysis();
      // ...and for the graphs and the first dance made from it.
      adopt_analysis();
      if (preparing_.valid()) preparing_.wait();
    }
    double last_time = glfwGetTime();
    int rendered = 0;
    while (!glfwWindowShouldClose(window_)) {
      glfwPollEvents();
      // Clips join only while no dance is being prepared from the library (which reads it).
      if (!dropped_.empty() && !preparing_.valid()) {
        add_to_library(dropped_);
        dropped_.clear();
      }
      const double now = glfwGetTime();
      // A screenshot shows the same moment however fast the machine is.
      const double seconds = options_.screenshot ? 1.0 / 60.0 : std::min(now - last_time, 0.1);
      last_time = now;

      const double frame_start = thread_cpu_ms();
      if (options_.sweep_sliders) sweep_sliders();
      draw_frame(seconds);
      record_frame_time(thread_cpu_ms() - frame_start);
      if (options_.screenshot && ++rendered >= options_.frames) {
        stop_analysis();
        report_frame_times();
        return take_screenshot();
      }
      glfwSwapBuffers(window_);
      if (options_.close_after_frames && ++rendered >= options_.frames) {
        glfwSetWindowShouldClose(window_, GLFW_TRUE);
      }
    }
    autosave(std::numeric_limits<double>::infinity());  // unsaved edits outlive the window
    stop_analysis();
    report_frame_times();
    return 0;
  }

  ~DesktopApp() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }

 private:
  void start_imgui() {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    if (options_.screenshot) {
      io.IniFilename = nullptr;  // a screenshot always shows the default layout
    } else {
      ini_file_ = ini_path();
      io.IniFilename = ini_file_.c_str();
    }
    io.ConfigWindowsMoveFromTitleBarOnly = true;  // dragging inside a panel never moves it
    ImGui::StyleColorsDark();

    // Hi-DPI: the content scale says how big text should be; the framebuffer may already be
    // larger than the window (macOS, Wayland), in which case ImGui scales the drawing itself.
    float content_scale = 1.0f, unused = 1.0f;
    glfwGetWindowContentScale(window_, &content_scale, &unused);
    int window_width = 1, window_height = 1, framebuffer_width = 1, framebuffer_height = 1;
    glfwGetWindowSize(window_, &window_width, &window_height);
    glfwGetFramebufferSize(window_, &framebuffer_width, &framebuffer_height);
    const float pixel_ratio =
        window_width > 0 ? static_cast<float>(framebuffer_width) / window_width : 1.0f;
    ui_scale_ = std::max(content_scale / std::max(pixel_ratio, 1.0f), 1.0f);
    // The first clip is framed before the first frame is drawn: it needs the viewport already.
    layout_ = ui::default_layout(static_cast<float>(window_width),
                                 static_cast<float>(window_height), ui_scale_);
    ImGui::GetStyle().ScaleAllSizes(ui_scale_);
    ImGui::GetStyle().WindowRounding = 0.0f;
    std::error_code ec;
    if (std::filesystem::exists(kFontPath, ec)) {
      io.Fonts->AddFontFromFileTTF(kFontPath, kFontSize * content_scale);
    } else {
      ImFontConfig config;
      config.SizePixels = 13.0f * content_scale;
      io.Fonts->AddFontDefault(&config);
    }
    io.FontGlobalScale = 1.0f / std::max(pixel_ratio, 1.0f);

    ImGui_ImplGlfw_InitForOpenGL(window_, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
  }

  void add_to_library(const std::vector<std::string>& inputs) {
    // Only inputs that exist join the analysis: one mistyped name must not stop the library's
    // analysis from being saved (its key hashes every input). The library reports the rest.
    bool changed = false;
    for (const std::string& input : inputs) {
      std::error_code ec;
      if (!std::filesystem::exists(input, ec)) continue;
      library_inputs_.push_back(input);
      changed = true;
    }
    const size_t failed_before = library_.failed().size();
    const int first = library_.add(inputs);
    for (size_t i = failed_before; i < library_.failed().size(); ++i) {
      std::fprintf(stderr, "kinesphere: %s\n", library_.failed()[i].message.c_str());
    }
    // New clips are shown at once, so the user sees what was just added.
    if (first >= 0) select(first);
    // A changed library needs its own analysis: a saved one if there is one, else a new run.
    if (changed) start_analysis(true);
  }

  void start_analysis(bool use_cache) {
    AnalysisRequest request;
    request.inputs = library_inputs_;
    request.cache_folder = analysis_cache_folder();
    request.use_cache = use_cache;
    request.options.load.overrides = analysis_overrides();
    job_.start(std::move(request));
  }

  // Closing the window stops a running analysis; the job's threads end before the program does.
  void stop_analysis() {
    job_.poll();
    if (job_.state() != AnalysisState::running) return;
    job_.cancel();
    while (!job_.wait(1.0)) {
    }
    report_analysis();
  }

  // One line on stderr when an analysis ends, so that runs without a screen can be followed.
  void report_analysis() {
    if (reported_run_ == job_.run_number() || job_.state() == AnalysisState::running) return;
    reported_run_ = job_.run_number();
    std::fputs(analysis_report(job_).c_str(), stderr);
  }

  // Shows one library clip (the timeline shows it as a single segment).
  void select(int index) {
    current_ = index;
    preview_clip_.reset();
    showing_dance_ = false;
    const Clip& clip = library_.clips()[static_cast<size_t>(index)].clip;
    single_name_ = {clip.name};
    single_segment_ = {{0, 0, std::max(clip.frame_count - 1, 0)}};
    single_starts_ = {0, clip.frame_count};
    show(clip, true);
  }

  // Puts `clip` in the viewport: from its first frame with the camera framing it, or, for an
  // edited dance, keeping the playhead and the camera.
  void show(const Clip& clip, bool from_start) {
    stage_.prepare(clip);
    if (from_start) {
      transport_.load(clip.frame_count, clip.fps);
      glm::vec3 box_min, box_max;
      stage_.body_envelope(0, box_min, box_max);
      const ui::Rect& view = layout_.viewport;
      camera_.frame(box_min, box_max, view.height > 0.0f ? view.width / view.height : 16.0f / 9.0f);
    } else {
      transport_.reload(clip.frame_count, clip.fps);
    }
    followed_root_ = stage_.root_position(transport_.frame());
  }

  // The clip the viewport plays: the baked dance, or the library clip picked last.
  const Clip* shown_clip() const {
    if (showing_dance_) return composer_->dance();
    if (current_ < 0) return preview_clip_ ? &*preview_clip_ : nullptr;
    return &library_.clips()[static_cast<size_t>(current_)].clip;
  }

  PolicyOptions policy_options() const {
    PolicyOptions options;
    options.kind = graph_settings_.policy;
    options.seed = graph_settings_.seed;
    return options;
  }

  // Once an analysis is ready, a worker thread matches the clips, builds the graphs from the
  // sliders and composes a first dance with the default rule (for a big library the graph
  // library alone takes a good part of a second), so the window never waits for it.
  void adopt_analysis() {
    const std::shared_ptr<const CachedAnalysis>& result = job_.result();
    if (result && result.get() != adopted_ && !preparing_.valid()) {
      adopted_ = result.get();
      const GraphParams params = graph_settings_.params;
      const PolicyOptions policy = policy_options();
      const int transitions = graph_settings_.transitions;
      // The library is not changed while this runs (dropped files wait, see run()).
      preparing_ = std::async(std::launch::async, [this, result, params, policy, transitions] {
        return prepare_composer(result, library_.clips(), library_.paths(), params, policy,
                                transitions);
      });
    }
    if (!preparing_.valid() ||
        preparing_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
      return;
    }
    PreparedComposer ready = preparing_.get();
    composer_ = std::move(ready.composer);
    alternatives_cut_ = -2;
    graph_message_.clear();
    dance_message_.clear();
    if (!composer_->has_library()) {
      graph_message_ = ready.error;
      std::fprintf(stderr, "kinesphere: %s\n", graph_message_.c_str());
      return;
    }
    restore_pending_dance();  // an opened project's dance, with its history
    clip_names_.clear();
    for (const LibraryClip& clip : composer_->analysis()->clips) clip_names_.push_back(clip.name);
    colours_ = ui::clip_colours(clip_names_);
    heatmap_settings_.clip_a = 0;
    heatmap_settings_.clip_b = std::min<int>(1, static_cast<int>(clip_names_.size()) - 1);
    start_heatmap();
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
    const GraphParams& now = graph_settings_.params;
    const GraphParams& then = ready.built_with;
    if (now != then) {
      rebuild_graphs();
    }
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
        static_cast<double>(composer_->composition().frame_count()) / 30.0,
        composer_->dance() ? "" : "; it cannot be played: ", composer_->bake_error().c_str());
  }

  // Starts the map of the clips picked in the heatmap panel (cancelling the one running).
  void start_heatmap() {
    heatmap_message_.clear();
    heatmap_kept_graph_ = -1;
    if (!composer_->has_library()) return;
    Result<HeatmapRequest> request = make_heatmap_request(
        *composer_->analysis(), composer_->table(), library_.clips(), library_.paths(),
        heatmap_settings_.clip_a, heatmap_settings_.clip_b, guide_weights(graph_settings_.params));
    if (!request) {
      heatmap_message_ = request.error().message;
      return;
    }
    heatmap_job_.start(std::move(request).value());
  }

  // Redraws the map's textures when the map or its weights changed since the last upload.
  void upload_heatmap(const PairHeatmap& h) {
    if (&h == heatmap_uploaded_ && h.weights == heatmap_uploaded_weights_) {
      return;
    }
    heatmap_pose_.upload(h.cols(), h.rows(), ui::heatmap_pixels(h.posture));
    if (h.has_style) heatmap_style_.upload(h.cols(), h.rows(), ui::heatmap_pixels(h.similarity));
    heatmap_uploaded_ = &h;
    heatmap_uploaded_weights_ = h.weights;
  }

  void draw_heatmap() {
    if (heatmap_job_.poll()) heatmap_kept_graph_ = -1;
    ui::HeatmapView view;
    view.clip_names = clip_names_;
    if (composer_->has_library()) {
      const PairHeatmap* h = heatmap_job_.heatmap();
      // Weight sliders: S follows at once, without a new run.
      const StyleWeights w = guide_weights(graph_settings_.params);
      if (h != nullptr && h->weights != w) {
        heatmap_job_.reweight(w);
      }
      if (!heatmap_message_.empty() || heatmap_job_.state() == HeatmapJobState::failed) {
        view.status = ui::HeatmapStatus::failed;
        view.message = heatmap_message_.empty() ? heatmap_job_.message() : heatmap_message_;
      } else if (heatmap_job_.state() == HeatmapJobState::running) {
        view.status = ui::HeatmapStatus::computing;
        view.progress = heatmap_job_.progress();
      } else if (h != nullptr && h->clip_a == heatmap_settings_.clip_a &&
                 h->clip_b == heatmap_settings_.clip_b) {
        view.status = ui::HeatmapStatus::ready;
        view.heatmap = h;
        upload_heatmap(*h);
        view.pose_texture = reinterpret_cast<void*>(static_cast<intptr_t>(heatmap_pose_.id()));
        if (h->has_style) {
          view.style_texture = reinterpret_cast<void*>(static_cast<intptr_t>(heatmap_style_.id()));
        }
        if (composer_->has_graphs()) {
          if (heatmap_kept_graph_ != composer_->graph_version()) {
            heatmap_kept_ = heatmap_candidates_kept(*h, composer_->walked());
            heatmap_kept_graph_ = composer_->graph_version();
          }
          view.kept = heatmap_kept_;
          view.graph_name = composer_->walked().params.method == GraphMethod::mg
                                ? "Motion Graph"
                                : "LMA Motion Graph";
        }
      }
    }
    // Over the right half of the 3D view by default; a normal, movable ImGui window.
    const ui::Rect& v = layout_.viewport;
    const ui::Rect rect{v.x + 0.5f * v.width, v.y, 0.5f * v.width, 0.6f * v.height};
    const ui::HeatmapAction action =
        ui::draw_heatmap_panel(heatmap_settings_, view, rect, relayout_);
    if (action.clips_changed) start_heatmap();
    if (action.preview) preview_transition(action);
  }

  // Shows the clicked transition in the viewport: two seconds of clip A up to frame i, blended
  // into two seconds of clip B from frame j + 1, with the candidate's alignment.
  void preview_transition(const ui::HeatmapAction& a) {
    const std::span<const Clip> clips = composer_->clips();
    const int32_t i = a.candidate.frame_a, j = a.candidate.frame_b;
    const int32_t last_b = clips[static_cast<size_t>(a.clip_b)].frame_count - 1;
    Composition preview;
    preview.segments = {{a.clip_a, std::max(0, i - 60), i},
                        {a.clip_b, j + 1, std::min(last_b, j + 60)}};
    preview.transitions = {
        transition_from_candidate(composer_->table(), a.candidate.row, a.candidate.posture)};
    Result<Clip> baked = bake_composition(preview, clips, {}, "transition preview");
    if (!baked) {
      heatmap_message_ = "Cannot preview this transition: " + baked.error().message;
      return;
    }
    preview_clip_ = std::move(baked).value();
    showing_dance_ = false;
    const int32_t cut = i - preview.segments[0].first + 1;
    current_ = -1;  // shown_clip() is the preview now
    single_name_ = {clip_names_[static_cast<size_t>(a.clip_a)],
                    clip_names_[static_cast<size_t>(a.clip_b)]};
    single_segment_ = {{0, preview.segments[0].first, i}, {1, j + 1, preview.segments[1].last}};
    single_starts_ = {0, cut, preview_clip_->frame_count};
    show(*preview_clip_, true);
  }

  void rebuild_graphs() {
    const Status built = composer_->rebuild(graph_settings_.params);
    graph_message_ = built ? "" : built.error().message;
  }

  void generate_dance() {
    const Status made = composer_->generate(policy_options(), graph_settings_.transitions);
    dance_message_ = made ? ""
                          : "Could not compose a dance: " + made.error().message +
                                " (try lower Posture or Style thresholds in the Graph panel)";
    if (made) showing_dance_ = true;
    shown_dance_version_ = -1;  // a new dance starts from its beginning, framed anew
  }

  // After an edit (or undo, redo), the viewport and the timeline show the new dance; the bake
  // happened once, in the composer.
  void sync_dance() {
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
      show(*baked, from_start);
    } else if (!composer_->bake_error().empty()) {
      dance_message_ = "The dance cannot be played: " + composer_->bake_error();
    }
  }

  // The alternatives at the cut nearest the playhead, ranked again only when the cut, the
  // dance or the graphs changed.
  const std::vector<ui::TransitionAlternative>& alternatives(int cut) {
    if (cut != alternatives_cut_ || composer_->dance_version() != alternatives_dance_ ||
        composer_->graph_version() != alternatives_graph_) {
      alternatives_cut_ = cut;
      alternatives_dance_ = composer_->dance_version();
      alternatives_graph_ = composer_->graph_version();
      alternatives_ = composer_->alternatives(cut);
    }
    return alternatives_;
  }

  void apply(const ui::TimelineRequest& request, int cut) {
    Status done = Ok{};
    if (request.undo) composer_->undo();
    if (request.redo) composer_->redo();
    if (request.regenerate) {
      done = composer_->regenerate_from(transport_.frame(), policy_options(),
                                        graph_settings_.transitions);
    }
    if (request.pick >= 0 && static_cast<size_t>(request.pick) < alternatives_.size()) {
      done = composer_->take_alternative(cut, alternatives_[static_cast<size_t>(request.pick)],
                                         policy_options());
    }
    if (!done) dance_message_ = done.error().message;
    if (done && (request.regenerate || request.pick >= 0)) dance_message_.clear();
  }

  void draw_composing_panels() {
    ui::GraphView graph;
    graph.ready = composer_->has_graphs();
    if (composer_->has_graphs()) {
      graph.mg = &composer_->mg().stats;
      graph.lma = &composer_->lma().stats;
      graph.rebuild_ms = &composer_->rebuild_ms();
      graph.mixed_skeleton_cuts = composer_->mixed_skeleton_rows();
    }
    if (composer_->analysis() != nullptr) {
      graph.posture_floor = composer_->analysis()->recipe.min_posture;
    }
    graph.message = &graph_message_;
    if (composer_->has_library()) graph.rebuild = [this] { rebuild_graphs(); };
    const ui::GraphRequest asked =
        ui::draw_graph_panel(graph_settings_, graph, layout_.graph, relayout_);
    if (asked.generate && composer_->has_graphs()) generate_dance();
    sync_dance();

    ui::TimelineView view;
    int cut = -1;
    const bool dance = showing_dance_ && composer_->dance() != nullptr;
    if (dance) {
      view.segment_starts = composer_->segment_starts();
      view.segments = dance_segments_;
      view.clip_names = clip_names_;
      view.colours = &colours_;
      cut = ui::nearest_cut(view.segment_starts, transport_.frame());
      view.selected_cut = cut;
      view.cut_scores = cut_scores_;
      view.alternatives = alternatives(cut);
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
    const ui::TimelineRequest asked_timeline =
        ui::draw_timeline_panel(transport_, view, layout_.timeline, relayout_);
    if (dance) apply(asked_timeline, cut);
    if (!dance && asked_timeline.show_dance && composer_->dance() != nullptr) {
      showing_dance_ = true;
      shown_dance_version_ = -1;
    }
    sync_dance();
  }

  std::vector<double> sweep_ms_;  // --sweep-sliders: wall time of each rebuild

  void record_frame_time(double ms) {
    // Frames while a dance plays are what the budget is about; the first one also prepares the
    // baked dance for drawing (once), so it is counted apart.
    if (!showing_dance_) return;
    if (dance_frames_ == 0) {
      first_dance_frame_ms_ = ms;
    } else {
      frame_ms_sum_ += ms;
      if (ms > frame_ms_max_) {
        frame_ms_max_ = ms;
        slowest_frame_ = dance_frames_;
      }
    }
    ++dance_frames_;
  }

  // --sweep-sliders: each frame moves Style by one step (and Posture every fourth frame), as
  // dragging them does, through the same rebuild as the panel, and times it.
  void sweep_sliders() {
    if (!composer_->has_graphs()) return;
    const int step = static_cast<int>(sweep_ms_.size());
    graph_settings_.params.t_lma = 0.70 + 0.01 * (step % 21);
    if (step % 4 == 3) graph_settings_.params.t_mg = 0.85 + 0.01 * (step / 4 % 11);
    const auto start = std::chrono::steady_clock::now();
    rebuild_graphs();
    sweep_ms_.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count());
  }

  void report_frame_times() {
    if (!sweep_ms_.empty()) {
      std::vector<double> ms = sweep_ms_;
      std::sort(ms.begin(), ms.end());
      std::fprintf(stderr,
                   "kinesphere: slider rebuilds in the frame: median %.2f ms, 90%% %.2f ms, max "
                   "%.2f ms over %zu frames\n",
                   ms[ms.size() / 2], ms[ms.size() * 9 / 10], ms.back(), ms.size());
    }
    if (dance_frames_ < 2) return;
    std::fprintf(
        stderr,
        "kinesphere: UI thread CPU time per frame with the dance: first %.2f ms, then mean "
        "%.2f ms, max %.2f ms (frame %d) over %d frames\n",
        first_dance_frame_ms_, frame_ms_sum_ / (dance_frames_ - 1), frame_ms_max_, slowest_frame_,
        dance_frames_ - 1);
  }

  // While the playhead approaches a cut (the last second before it): the dance frame of the
  // cut, and the one just after its blend, whose pose the ghost shows; -1 for no ghost.
  int ghost_frame(int* cut_frame = nullptr) const {
    if (!show_ghost_ || !showing_dance_ || composer_->dance() == nullptr) return -1;
    const std::vector<int64_t>& starts = composer_->segment_starts();
    if (starts.size() < 3) return -1;
    const int64_t now = transport_.frame();
    const auto next = std::upper_bound(starts.begin() + 1, starts.end() - 1, now);
    if (next == starts.end() - 1 || *next - now > kGhostLead) return -1;
    if (cut_frame != nullptr) *cut_frame = static_cast<int>(*next);
    return static_cast<int>(
        std::min<int64_t>(*next + BlendOptions{}.window, composer_->dance()->frame_count - 1));
  }

  // Keeps the dancer in view: the camera travels with the root across the floor, so that the
  // user's own orbit, pan and zoom are kept.
  void follow_dancer() {
    const glm::vec3 root = stage_.root_position(transport_.frame());
    const glm::vec3 moved(root.x - followed_root_.x, 0.0f, root.z - followed_root_.z);
    camera_.set_target(camera_.target() + moved);
    followed_root_ = root;
  }

  // The library panel's facts that need work: the clips' labels under the evaluation's rule
  // (again whenever the rule or the clips change) and which failed files the joint editor can
  // fix (each file read once, with core's BVH reader).
  void refresh_library_facts() {
    if (labelled_for_clips_ != library_.clips().size()) relabel();
    for (size_t i = failed_fixable_.size(); i < library_.failed().size(); ++i) {
      failed_fixable_.push_back(ui::joint_map_fixable(library_.failed()[i].path) ? 1 : 0);
    }
  }

  // The label of every loaded clip under the rule as typed, for the library's label column and
  // the panel's count; a rule that does not parse (a bad regex, an unreadable CSV) says why.
  void relabel() {
    labelled_for_clips_ = library_.clips().size();
    clip_labels_.clear();
    evaluation_rule_message_.clear();
    labelled_clips_ = -1;
    label_count_ = 0;
    const std::string& rule = evaluation_settings_.label_rule;
    if (rule.empty() || rule == "regex:") return;  // nothing typed yet
    Result<std::vector<std::string>> names = clip_label_names(rule, library_.paths());
    if (!names) {
      evaluation_rule_message_ = names.error().message;
      return;
    }
    clip_labels_ = std::move(names).value();
    std::set<std::string> distinct;
    labelled_clips_ = 0;
    for (const std::string& name : clip_labels_) {
      if (name.empty()) continue;
      ++labelled_clips_;
      distinct.insert(name);
    }
    label_count_ = static_cast<int>(distinct.size());
  }

  // The evaluation window: folded over the left half of the 3D view by default (the similarity
  // map takes the right half); a normal, movable ImGui window.
  void draw_evaluation() {
    evaluation_job_.poll();
    ui::EvaluationView view;
    if (composer_->has_library()) {
      switch (evaluation_job_.state()) {
        case EvaluationJobState::idle:
          view.status = ui::EvaluationStatus::idle;
          break;
        case EvaluationJobState::running:
          view.status = ui::EvaluationStatus::running;
          break;
        case EvaluationJobState::finished:
          view.status = ui::EvaluationStatus::finished;
          break;
        case EvaluationJobState::failed:
          view.status = ui::EvaluationStatus::failed;
          break;
        case EvaluationJobState::cancelled:
          view.status = ui::EvaluationStatus::cancelled;
          break;
      }
      view.progress = evaluation_job_.progress();
      view.figures = evaluation_job_.result();
      view.message = evaluation_job_.message();
      if (!evaluation_message_.empty()) {
        view.status = ui::EvaluationStatus::failed;
        view.message = evaluation_message_;
      }
    }
    view.rule_message = evaluation_rule_message_;
    view.labelled_clips = labelled_clips_;
    view.label_count = label_count_;
    view.clip_count = static_cast<int>(library_.clips().size());
    view.policy = policy_name(PolicyKind::highest);
    const ui::Rect& v = layout_.viewport;
    const ui::Rect rect{v.x, v.y, 0.5f * v.width, 0.6f * v.height};
    const ui::EvaluationAction action =
        ui::draw_evaluation_panel(evaluation_settings_, view, rect, relayout_);
    if (action.labels_changed) relabel();
    if (action.cancel) evaluation_job_.cancel();
    if (action.run) start_evaluation();
  }

  // Evaluates the analysed library with the graph panel's thresholds and weights (seed 1 and the
  // highest-P walk, as `kinesphere-cli eval` does by default, so the figures can be compared).
  void start_evaluation() {
    evaluation_message_.clear();
    Result<EvaluationRequest> request =
        make_evaluation_request(job_.result(), library_.clips(), library_.paths());
    if (!request) {
      evaluation_message_ = request.error().message;
      return;
    }
    request->label_rule = evaluation_settings_.label_rule;
    request->distances_path = evaluation_settings_.distances_path;
    request->params = graph_settings_.params;
    request->runs = evaluation_settings_.runs;
    request->transitions = evaluation_settings_.transitions;
    evaluation_job_.start(std::move(request).value());
  }

  // Opens the joint editor on a failed file (its skeleton read again, with the joints picked
  // for it before, if any).
  void open_joint_fix(int failed_index) {
    const std::string path = library_.failed()[static_cast<size_t>(failed_index)].path;
    const auto known = joint_fixes_.find(path);
    Result<ui::JointMapFix> fix = ui::make_joint_map_fix(
        path, known != joint_fixes_.end() ? known->second : JointMapOverrides{});
    if (!fix) {
      status_ = fix.error().message;
      status_failed_ = true;
      return;
    }
    joint_fix_ = std::move(fix).value();
    joint_fix_open_ = true;
  }

  void draw_joint_fix() {
    if (!joint_fix_) return;
    const ui::JointMapEditorAction action = ui::draw_joint_map_editor(*joint_fix_, joint_fix_open_);
    if (action.apply) apply_joint_fix(action.path, action.overrides);
    if (!joint_fix_open_) joint_fix_.reset();
  }

  // Reloads a fixed file with its picked joints; it joins the library, and the library is
  // analysed again (with the picks, when the whole library can take them, see
  // analysis_overrides).
  void apply_joint_fix(const std::string& path, const JointMapOverrides& overrides) {
    joint_fixes_[path] = overrides;
    LoadOptions load;
    load.overrides = overrides;
    const std::vector<ui::FailedFile>& failed = library_.failed();
    const auto it = std::find_if(failed.begin(), failed.end(),
                                 [&](const ui::FailedFile& f) { return f.path == path; });
    if (it == failed.end()) return;
    const size_t k = static_cast<size_t>(it - failed.begin());
    const int added = library_.retry(k, load);
    failed_fixable_.clear();  // indices moved; refresh_library_facts() reads them again
    if (added < 0) {
      status_ = library_.failed()[k].message;
      status_failed_ = true;
      return;
    }
    select(added);
    if (analysis_overrides().joints.empty()) {
      status_ = path +
                " plays with its joints; the analysis needs one joint map for the whole "
                "library, and these joints are not in every clip, so it leaves this file out";
      status_failed_ = true;
    }
    start_analysis(true);
  }

  // The picked joints of every fixed file, as one map for the analysis (which reads every file
  // with the same overrides): only when the fixes agree and every loaded clip has the joints
  // they name, since a clip without one of them would fail to map. Otherwise none.
  JointMapOverrides analysis_overrides() const {
    JointMapOverrides merged;
    for (const auto& [path, fix] : joint_fixes_) {
      for (const auto& [role, name] : fix.joints) {
        const auto [at, inserted] = merged.joints.emplace(role, name);
        if (!inserted && at->second != name) return {};
      }
    }
    for (const LoadedClip& clip : library_.clips()) {
      for (const auto& [role, name] : merged.joints) {
        if (clip.clip.skeleton.find(name) < 0) return {};
      }
    }
    return merged;
  }

  void draw_frame(double seconds) {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    const ImGuiIO& io = ImGui::GetIO();
    const bool resized = io.DisplaySize.x != display_size_.x || io.DisplaySize.y != display_size_.y;
    // The first frame leaves the arrangement from ImGui's ini alone; later resizes lay out anew.
    relayout_ = resized && display_size_.x > 0.0f;
    display_size_ = io.DisplaySize;
    layout_ =
        ui::default_layout(io.DisplaySize.x, io.DisplaySize.y, ui_scale_, ui::main_menu_height());

    const ui::TimelineRequest keys = ui::apply_timeline_keys(transport_);
    if (showing_dance_) apply(keys, -1);
    viewport_input_.update(camera_, layout_.viewport);
    const std::vector<LoadedClip>& clips = library_.clips();
    refresh_library_facts();
    const ui::LibraryAction library_action = ui::draw_library_panel_actions(
        {clips, library_.failed(), current_, clip_labels_, failed_fixable_}, layout_.library,
        relayout_);
    if (library_action.picked >= 0) select(library_action.picked);
    if (library_action.fix_failed >= 0) open_joint_fix(library_action.fix_failed);
    if (job_.poll()) report_analysis();
    adopt_analysis();
    const ui::AnalysisAction action =
        analysis_panel_.draw(analysis_view(job_), layout_.analysis, relayout_, glfwGetTime());
    if (action == ui::AnalysisAction::run) start_analysis(false);
    if (action == ui::AnalysisAction::cancel) job_.cancel();
    draw_composing_panels();
    draw_heatmap();
    draw_evaluation();
    draw_joint_fix();
    draw_project_menu();

    transport_.advance(seconds);
    if (shown_clip() != nullptr) follow_dancer();

    int width = 0, height = 0;
    glfwGetFramebufferSize(window_, &width, &height);
    glViewport(0, 0, width, height);
    glClearColor(kBackground[0], kBackground[1], kBackground[2], 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (shown_clip() != nullptr && io.DisplaySize.x > 0.0f && io.DisplaySize.y > 0.0f) {
      draw_viewport(width / io.DisplaySize.x, height / io.DisplaySize.y, height);
    }
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  }

  // Draws the 3D view into the viewport rectangle; scale_x/y convert window to framebuffer
  // pixels, whose rows count from the bottom.
  void draw_viewport(float scale_x, float scale_y, int framebuffer_height) {
    const ui::Rect& view = layout_.viewport;
    const int x = static_cast<int>(view.x * scale_x);
    const int w = static_cast<int>(view.width * scale_x);
    const int h = static_cast<int>(view.height * scale_y);
    const int y = framebuffer_height - static_cast<int>((view.y + view.height) * scale_y);
    if (w <= 0 || h <= 0) return;
    glViewport(x, y, w, h);
    const render::CameraMatrices camera = camera_.matrices(static_cast<float>(w) / h);
    stage_.draw(*shown_clip(), transport_.frame(), transport_.phase(), camera);
    int cut_frame = 0;
    if (const int ghost = ghost_frame(&cut_frame); ghost >= 0) {
      stage_.draw_ghost(*shown_clip(), ghost, cut_frame, camera);
    }
    int width = 0, height = 0;
    glfwGetFramebufferSize(window_, &width, &height);
    glViewport(0, 0, width, height);
  }

  // --- Projects: the File menu, saving, opening, exporting, autosave -------------------------
  // (what a project holds and the bookkeeping are in project_session; this wires them up).

  enum class FilePurpose { open_project, save_project, add_clips, export_gltf, export_bvh };

  void set_status(const std::string& message, bool failed) {
    status_ = message;
    status_failed_ = failed;
    std::fprintf(stderr, "kinesphere: %s\n", message.c_str());
  }

  SessionState session_state() const {
    SessionState s;
    s.library = library_inputs_;
    s.analysis = job_.cache_file();
    s.graph = graph_settings_;
    s.blend = project_.blend;
    const CompositionEditor* editor = composer_->editor();
    if (editor != nullptr && !editor->composition().empty()) {
      s.dance = SessionDance{dance_name_, editor->composition(), editor->undo_history(),
                             editor->redo_history()};
    } else if (pending_dance_) {
      s.dance = *pending_dance_;  // opened, its analysis still running
    }
    return s;
  }

  void remember_recent(const std::string& path) {
    recent_ = add_recent_project(std::move(recent_), path);
    if (options_.screenshot) return;  // a screenshot run leaves the user's list alone
    if (Status saved = save_recent_projects(recent_projects_file(), recent_); !saved) {
      std::fprintf(stderr, "kinesphere: %s\n", saved.error().message.c_str());
    }
  }

  void write_project(const std::string& path) {
    const Project project = project_from_session(session_state(), project_);
    if (Status saved = save_project(project, path); !saved) {
      set_status(saved.error().message, true);
      return;
    }
    project_ = project;
    project_path_ = std::filesystem::absolute(path).lexically_normal().string();
    tracker_.mark_saved();
    std::error_code ec;
    std::filesystem::remove(autosave_path(project_path_), ec);  // older than the save now
    remember_recent(project_path_);
    set_status("Saved " + project_path_, false);
  }

  // Forgets the library, the analysis adopted from it and the dance, before another is loaded.
  void reset_library() {
    if (preparing_.valid()) preparing_.get();  // its worker reads the library being replaced
    heatmap_job_.cancel();
    library_ = ClipLibrary{};
    library_inputs_.clear();
    composer_ = std::make_unique<DanceComposer>();
    adopted_ = nullptr;
    showing_dance_ = false;
    shown_dance_version_ = -1;
    current_ = -1;
    preview_clip_.reset();
    clip_names_.clear();
    dance_segments_.clear();
    cut_scores_.clear();
    alternatives_.clear();
    alternatives_cut_ = -2;
    graph_message_.clear();
    dance_message_.clear();
    pending_dance_.reset();
  }

  void new_project() {
    reset_library();
    project_ = Project{};
    project_path_.clear();
    dance_name_ = kDefaultDanceName;
    graph_settings_ = ui::GraphSettings{};
    add_to_library({kDefaultLibrary});
    settle_ = Settle::saved;
  }

  // Opens a project; when its autosave is newer, the user is asked first which one to open.
  void open_project(const std::string& path, bool offer_autosave = true) {
    if (offer_autosave && !options_.screenshot && autosave_is_newer(path)) {
      autosave_offer_ = path;
      return;
    }
    Result<Project> loaded = load_project(path);
    if (!loaded) {
      set_status(loaded.error().message, true);
      return;
    }
    apply_project(*loaded, path, false);
  }

  // Makes `project` the session (its library is analysed, or its saved analysis loaded; the
  // dance comes back with its history once the analysis is ready, see restore_pending_dance).
  // Saving goes to `path`; a restored autosave counts as unsaved.
  void apply_project(const Project& project, const std::string& path, bool from_autosave) {
    reset_library();
    SessionState s = session_from_project(project);
    graph_settings_ = s.graph;
    project_ = project;
    project_path_ = std::filesystem::absolute(path).lexically_normal().string();
    dance_name_ = s.dance ? s.dance->name : kDefaultDanceName;
    pending_dance_ = std::move(s.dance);
    std::fprintf(stderr, "kinesphere: opened project %s (%zu library inputs%s)\n",
                 project_path_.c_str(), s.library.size(),
                 from_autosave ? ", from its autosave" : "");
    add_to_library(s.library);
    remember_recent(project_path_);
    settle_ = from_autosave ? Settle::changed : Settle::saved;
    status_.clear();
  }

  // Called once the composer of an opened project's analysis is ready.
  void restore_pending_dance() {
    if (!pending_dance_) return;
    SessionDance d = std::move(*pending_dance_);
    pending_dance_.reset();
    if (d.current.empty()) return;
    const size_t undo = d.undo.size(), redo = d.redo.size();
    if (Status s = composer_->restore(std::move(d.current), std::move(d.undo), std::move(d.redo));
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

  std::string project_folder() const {
    if (project_path_.empty()) return "";
    return std::filesystem::path(project_path_).parent_path().string();
  }

  std::string project_stem() const {
    return project_path_.empty() ? "untitled"
                                 : std::filesystem::path(project_path_).stem().string();
  }

  void ask_for_file(FilePurpose purpose) {
    file_purpose_ = purpose;
    ui::FileDialogConfig c;
    c.folder = project_folder();
    const auto save_as = [&](const char* title, const char* extension, const char* confirm) {
      c.title = title;
      c.mode = ui::FileDialogMode::save;
      c.extensions = {extension};
      c.default_extension = extension;
      c.name = project_stem() + extension;
      c.confirm = confirm;
    };
    switch (purpose) {
      case FilePurpose::open_project:
        c.title = "Open project";
        c.extensions = {".json"};
        break;
      case FilePurpose::save_project:
        save_as("Save project as", ".json", "Save");
        break;
      case FilePurpose::add_clips:
        c.title = "Add clips";
        c.mode = ui::FileDialogMode::add_inputs;
        c.extensions = {".bvh"};
        c.confirm = "Add";
        break;
      case FilePurpose::export_gltf:
        save_as("Export glTF", ".glb", "Next");
        break;
      case FilePurpose::export_bvh:
        save_as("Export BVH", ".bvh", "Next");
        break;
    }
    file_dialog_.open(std::move(c));
  }

  void chose_file(const std::string& path) {
    switch (file_purpose_) {
      case FilePurpose::open_project:
        open_project(path);
        break;
      case FilePurpose::save_project:
        write_project(path);
        break;
      case FilePurpose::add_clips:
        dropped_.push_back(path);  // joins as a dropped file does
        tracker_.mark_changed();
        break;
      case FilePurpose::export_gltf:
      case FilePurpose::export_bvh:
        if (const Clip* dance = composer_->dance()) {
          export_dialog_.open(path, file_purpose_ == FilePurpose::export_gltf, dance->frame_count,
                              static_cast<int>(dance->fps));
        }
        break;
    }
  }

  // Writes the dance through the same core functions as kinesphere-cli (atomic).
  void export_dance(const ui::ExportSettings& e) {
    const Clip* dance = composer_->dance();
    if (dance == nullptr) {
      export_dialog_.finish(false, "There is no dance to export.");
      return;
    }
    ClipExportOptions options;
    options.frames.first = e.first;
    options.frames.last = e.last;
    options.frames.fps = e.fps == static_cast<int>(dance->fps) ? 0.0 : e.fps;
    options.mesh = e.gltf && e.mesh;
    const Status saved = save_clip_file(*dance, e.path, options);
    export_dialog_.finish(saved.ok(), saved ? "" : saved.error().message);
    if (saved) {
      set_status("Exported frames " + std::to_string(e.first) + "-" + std::to_string(e.last) +
                     " at " + std::to_string(e.fps) + " fps to " + e.path,
                 false);
    } else {
      set_status(saved.error().message, true);
    }
  }

  void draw_autosave_offer() {
    if (autosave_offer_.empty()) return;
    constexpr const char* kTitle = "Restore autosave?";
    if (!ImGui::IsPopupOpen(kTitle)) ImGui::OpenPopup(kTitle);
    if (!ImGui::BeginPopupModal(kTitle, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    ImGui::Text("%s has an autosave newer than the project file.", autosave_offer_.c_str());
    ImGui::TextUnformatted("It holds changes made after the last save.");
    std::string open;
    bool from_autosave = false;
    if (ImGui::Button("Restore the autosave")) {
      open = autosave_offer_;
      from_autosave = true;
    }
    ImGui::SameLine();
    if (ImGui::Button("Open the saved project")) open = autosave_offer_;
    if (!open.empty()) {
      autosave_offer_.clear();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
    if (open.empty()) return;
    if (!from_autosave) {
      open_project(open, false);
      return;
    }
    Result<Project> autosaved = load_project(autosave_path(open));
    if (!autosaved) {
      set_status(autosaved.error().message + " (opening the saved project)", true);
      open_project(open, false);
      return;
    }
    apply_project(*autosaved, open, true);
  }

  void autosave(double now) {
    if (options_.screenshot || !tracker_.autosave_due(now)) return;
    tracker_.mark_autosaved(now);
    const std::string path = autosave_path(project_path_);
    if (path.empty()) return;
    std::error_code ec;
    std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
    if (Status s = save_project(project_from_session(session_state(), project_), path); !s) {
      set_status("Autosave failed: " + s.error().message, true);
    } else {
      std::fprintf(stderr, "kinesphere: autosaved to %s\n", path.c_str());
    }
  }

  // The File menu and its dialogs; once per frame, after the panels.
  void draw_project_menu() {
    ui::MainMenuView view;
    view.recent = recent_;
    view.can_export = composer_->dance() != nullptr;
    view.status = &status_;
    view.status_failed = status_failed_;
    const ui::MainMenuRequest asked = ui::draw_main_menu(view);
    if (asked.new_project) new_project();
    if (asked.open) ask_for_file(FilePurpose::open_project);
    if (!asked.open_recent.empty()) open_project(asked.open_recent);
    if (asked.save && !project_path_.empty()) write_project(project_path_);
    if (asked.save_as || (asked.save && project_path_.empty())) {
      ask_for_file(FilePurpose::save_project);
    }
    if (asked.add_clips) ask_for_file(FilePurpose::add_clips);
    if (asked.export_gltf && view.can_export) ask_for_file(FilePurpose::export_gltf);
    if (asked.export_bvh && view.can_export) ask_for_file(FilePurpose::export_bvh);
    if (asked.quit) glfwSetWindowShouldClose(window_, GLFW_TRUE);
    if (std::optional<std::string> path = file_dialog_.draw()) chose_file(*path);
    if (std::optional<ui::ExportSettings> e = export_dialog_.draw()) export_dance(*e);
    draw_autosave_offer();

    // Unsaved changes: what the title shows and what the autosave writes.
    tracker_.observe(composer_.get(), composer_->dance_version(), graph_settings_);
    if (settle_ != Settle::none && !preparing_.valid() && pending_dance_ == std::nullopt) {
      if (settle_ == Settle::saved) tracker_.mark_saved();
      if (settle_ == Settle::changed) tracker_.mark_changed();
      settle_ = Settle::none;
    }
    autosave(glfwGetTime());
    const std::string title = window_title(project_path_, tracker_.dirty());
    if (title != title_) {
      glfwSetWindowTitle(window_, title.c_str());
      title_ = title;
    }
  }

  int take_screenshot() {
    // Any GL error means something was not drawn as intended: fail rather than save it.
    bool gl_failed = false;
    for (GLenum error = glGetError(); error != GL_NO_ERROR; error = glGetError()) {
      std::fprintf(stderr, "kinesphere: OpenGL error 0x%04x while drawing\n", error);
      gl_failed = true;
    }
    if (gl_failed) return 1;
    int width = 0, height = 0;
    glfwGetFramebufferSize(window_, &width, &height);
    const Status saved = save_screenshot(*options_.screenshot, width, height);
    if (!saved) {
      std::fprintf(stderr, "kinesphere: %s\n", saved.error().message.c_str());
      return 1;
    }
    return 0;
  }

  GLFWwindow* window_;
  Stage stage_;
  const DesktopOptions& options_;
  std::vector<std::string> dropped_;
  std::string ini_file_;
  ClipLibrary library_;
  std::vector<std::string> library_inputs_;  // every input given so far, in order
  AnalysisJob job_;
  ui::AnalysisPanel analysis_panel_;
  int reported_run_ = 0;
  int current_ = -1;
  ui::Transport transport_;
  render::OrbitCamera camera_;
  ui::ViewportInput viewport_input_;
  ui::PanelLayout layout_;
  bool relayout_ = false;  // the window was resized this frame: panels go to their places
  ImVec2 display_size_{0.0f, 0.0f};
  float ui_scale_ = 1.0f;
  glm::vec3 followed_root_{0.0f};

  // Composing: graphs, dance and what the timeline shows of it. Never null.
  std::unique_ptr<DanceComposer> composer_ = std::make_unique<DanceComposer>();
  const CachedAnalysis* adopted_ = nullptr;  // the analysis the composer was given
  ui::GraphSettings graph_settings_;
  std::string graph_message_;
  std::string dance_message_;
  bool showing_dance_ = false;
  int shown_dance_version_ = -1;         // -1: the next dance shown starts from its beginning
  std::vector<std::string> clip_names_;  // analysis order
  ui::ClipColours colours_;
  std::vector<ui::TimelineSegment> dance_segments_;
  std::vector<double> cut_scores_;
  std::vector<ui::TransitionAlternative> alternatives_;
  bool show_ghost_ = true;
  int alternatives_cut_ = -2, alternatives_dance_ = -1, alternatives_graph_ = -1;
  // The single clip the timeline shows while no dance plays.
  std::vector<std::string> single_name_;
  std::vector<ui::TimelineSegment> single_segment_;
  std::vector<int64_t> single_starts_;
  // UI thread time per frame while a dance plays.
  int dance_frames_ = 0;
  double first_dance_frame_ms_ = 0.0, frame_ms_sum_ = 0.0, frame_ms_max_ = 0.0;
  int slowest_frame_ = 0;
  // The similarity map of two clips (computed off the UI thread; the panel only asks).
  HeatmapJob heatmap_job_;
  ui::HeatmapSettings heatmap_settings_;
  std::string heatmap_message_;        // why the last request could not be made
  std::vector<uint8_t> heatmap_kept_;  // per candidate of the map: kept in the walked graph
  render::RgbaTexture heatmap_pose_, heatmap_style_;  // the maps as pictures
  const PairHeatmap* heatmap_uploaded_ = nullptr;     // what they show, and with which weights
  StyleWeights heatmap_uploaded_weights_;
  int heatmap_kept_graph_ = -1;       // graph_version() the marks were made for (-1: redo)
  std::optional<Clip> preview_clip_;  // the transition preview shown in the viewport
  // The evaluation (run off the UI thread; the panel only asks) and the clips' labels.
  EvaluationJob evaluation_job_;
  ui::EvaluationSettings evaluation_settings_;
  std::string evaluation_message_;        // why the last request could not be made
  std::string evaluation_rule_message_;   // what is wrong with the label rule as typed
  std::vector<std::string> clip_labels_;  // library order; empty without a rule
  size_t labelled_for_clips_ = 0;         // the clip count clip_labels_ was made for
  int labelled_clips_ = -1, label_count_ = 0;
  // The joint editor of a failed file, and the joints picked for each fixed file.
  std::vector<uint8_t> failed_fixable_;  // per library_.failed(): the editor can fix it
  std::optional<ui::JointMapFix> joint_fix_;
  bool joint_fix_open_ = false;
  std::map<std::string, JointMapOverrides> joint_fixes_;
  // The project: its file, what the program does not edit of it, the menu and its dialogs.
  enum class Settle { none, saved, changed };  // how an opened session counts once it is ready
  Project project_;           // as last opened or saved (kept fields: joint map, labels, ...)
  std::string project_path_;  // absolute; empty while unsaved
  std::string dance_name_ = kDefaultDanceName;
  std::optional<SessionDance> pending_dance_;  // restored once the analysis is ready
  Settle settle_ = Settle::none;
  ChangeTracker tracker_;
  std::vector<std::string> recent_;
  ui::FileDialog file_dialog_;
  FilePurpose file_purpose_ = FilePurpose::open_project;
  ui::ExportDialog export_dialog_;
  std::string autosave_offer_;  // the project whose newer autosave the user is asked about
  std::string status_;          // the last save or export message, in the menu bar
  bool status_failed_ = false;
  std::string title_;
  // The background preparation of a new analysis; declared last, so that it is waited for
  // before anything it reads goes away.
  std::future<PreparedComposer> preparing_;
};

}  // namespace

int run_desktop(const DesktopOptions& options) {
  Result<GLFWwindow*> window =
      open_gl_window("Kinesphere", options.window_width, options.window_height);
  if (!window) {
    std::fprintf(stderr, "kinesphere: %s\n", window.error().message.c_str());
    return 1;
  }
  int code = 1;
  {
    Result<Stage> stage = Stage::create();
    if (!stage) {
      std::fprintf(stderr, "kinesphere: %s\n", stage.error().message.c_str());
    } else {
      DesktopApp app(*window, std::move(stage).value(), options);
      app.start();
      code = app.run();
    }
  }  // GL objects go before their context does
  close_gl_window(*window);
  return code;
}

}  // namespace ks::desktop
