#include "app/desktop/app.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include "app/desktop/desktop_app.h"
#include "app/desktop/gl_window.h"
#include "app/desktop/imgui_setup.h"
#include "app/desktop/screenshot.h"
#include "ui/item_probe.h"
#include "ui/main_menu.h"
#include "ui/timeline_panel.h"

namespace ks::desktop {
namespace {

const float kBackground[3] = {0.13f, 0.14f, 0.16f};

}  // namespace

DesktopApp::DesktopApp(GLFWwindow* window, Stage stage, const DesktopOptions& options)
    : window_(window),
      stage_(std::move(stage)),
      options_(options),
      state_report_(options.state_out.value_or("")) {}

DesktopApp::~DesktopApp() {
  stop_imgui();
}

void DesktopApp::start() {
  glfwSetWindowUserPointer(window_, this);
  glfwSetDropCallback(window_, [](GLFWwindow* window, int count, const char** paths) {
    auto* app = static_cast<DesktopApp*>(glfwGetWindowUserPointer(window));
    for (int i = 0; i < count; ++i) app->library_.wait_to_add(paths[i]);
  });
  if (!options_.screenshot) ini_file_ = imgui_ini_path();  // a screenshot: the default layout
  ui_scale_ = start_imgui(window_, ini_file_);
  // The first clip is framed before the first frame is drawn: it needs the viewport already.
  int width = 1, height = 1;
  glfwGetWindowSize(window_, &width, &height);
  layout_ = ui::default_layout(static_cast<float>(width), static_cast<float>(height), ui_scale_);
  project_.load_recent();
  project_.set_autosave_seconds(options_.autosave_seconds);
  ui::enable_item_probe(state_report_.enabled());
  if (options_.project) {
    project_.open_project(*options_.project);
  } else {
    dance_.add_clips(options_.inputs.empty() ? std::vector<std::string>{kDefaultLibrary}
                                             : options_.inputs);
  }
  if (options_.plan) follow_plan_file(*options_.plan);
  ask_to_compare();
  if (options_.music) {
    music_panel_.file = *options_.music;
    open_music();
  }
}

int DesktopApp::run() {
  // A screenshot shows the finished analysis, so it waits for it before counting frames.
  if (options_.screenshot) {
    while (!library_.job().wait(0.1) && !glfwWindowShouldClose(window_)) glfwPollEvents();
    library_.report_analysis();
    // ...and for the graphs and the first dance made from it.
    adopt_analysis();
    dance_.wait_for_preparation();
  }
  double last_time = glfwGetTime();
  int rendered = 0;
  while (true) {
    // The close button of a session with unsaved changes asks first (a scripted close of
    // --frames does not).
    if (glfwWindowShouldClose(window_)) {
      if (options_.close_after_frames || soak_done_ || project_.may_close()) break;
      glfwSetWindowShouldClose(window_, GLFW_FALSE);
    }
    glfwPollEvents();
    // Clips join only while no dance is being prepared from the library (which reads it).
    if (library_.has_waiting() && !dance_.preparing()) dance_.add_clips(library_.take_waiting());
    const double now = glfwGetTime();
    // A screenshot shows the same moment however fast the machine is.
    const double seconds = options_.screenshot ? 1.0 / 60.0 : std::min(now - last_time, 0.1);
    last_time = now;

    const double frame_start = thread_cpu_ms();
    if (options_.sweep_sliders) telemetry_.sweep_sliders(dance_);
    draw_frame(seconds);
    const double frame_ms = thread_cpu_ms() - frame_start;
    telemetry_.record_frame(frame_ms, dance_.showing_dance());
    if (options_.sweep_sliders && telemetry_.sweeps() > 0) telemetry_.record_sweep_frame(frame_ms);
    if (options_.soak_seconds > 0.0) soak_frame(now);
    write_state();
    if (options_.screenshot && ++rendered >= options_.frames) {
      library_.stop_analysis();
      // The dance of the last settings, composed in the background, is taken over before the
      // state is dumped.
      if (dance_.wait_for_recompose(120.0) && options_.sweep_sliders) {
        telemetry_.record_sweep_end(dance_.last_recompose_ms());
      }
      std::fputs(telemetry_.report().c_str(), stderr);
      std::fputs(telemetry_.sweep_json().c_str(), stdout);
      dump_state();
      return save_window_screenshot(window_, *options_.screenshot);
    }
    glfwSwapBuffers(window_);
    if (options_.close_after_frames && ++rendered >= options_.frames) {
      glfwSetWindowShouldClose(window_, GLFW_TRUE);
    }
  }
  project_.autosave(std::numeric_limits<double>::infinity());  // unsaved edits outlive the window
  library_.stop_analysis();
  std::fputs(telemetry_.report().c_str(), stderr);
  std::fputs(telemetry_.sweep_json().c_str(), stdout);
  dump_state();
  return 0;
}

// What --state-out reports, once per frame (written only when it changed).
void DesktopApp::write_state() {
  if (!state_report_.enabled()) return;
  ObservedState s;
  s.title = window_title(project_.path(), project_.dirty());
  s.status = project_.status();
  s.status_failed = project_.status_failed();
  if (project_.unsaved_prompt() != DropStep::none) s.prompt = project_.unsaved_prompt_text();
  s.project = project_.path();
  s.clips = static_cast<int>(library_.library().clips().size());
  const ui::GraphView graph = dance_.graph_view();
  s.graphs = graph.ready;
  s.can_generate = graph.ready && graph.cannot_generate.empty();
  s.graph_message =
      graph.message != nullptr && !graph.message->empty() ? *graph.message : graph.cannot_generate;
  s.made_with = graph.made_with;
  s.dance_version = dance_.composer().dance_version();
  s.recomposing = dance_.recomposing();
  s.style_threshold = dance_.settings().params.t_lma;
  s.playing = transport_.playing();
  s.policy = policy_name(dance_.settings().policy);
  s.plan_followed = dance_.plan_followed();
  s.plan_targets = static_cast<int>(plan_panel_.spec.schedule.size());
  s.plan_message = plan_message_;
  if (const Clip* dance = dance_.composer().dance()) {
    s.dance_cuts = static_cast<int>(dance_.composer().composition().transitions.size());
    s.dance_frames = dance->frame_count;
  }
  for (const char* panel : {"Library", "Analysis", "Graph", "Timeline", "Similarity map"})
    ui::note_window(panel);
  s.dancers = comparing() && compare_.ready() ? 2 : 1;
  s.compare = compare_mode_ == CompareMode::side_by_side ? "side_by_side"
              : compare_mode_ == CompareMode::ab_study   ? "ab_study"
                                                         : "";
  s.ab_answers = static_cast<int>(ab_.answers().size());
  if (const AudioTrack* track = music_.track()) {
    s.music_track = track->path;
    s.music_bpm = music_.timing().beats.grid.bpm;
    s.music_beats = static_cast<int>(music_.timing().section_beats.size());
    s.music_seconds = std::round(music_.dance_seconds() * 100.0) / 100.0;  // a write a frame
    s.music_clock = music_.clock()->on_device() ? "device" : "silent";
  }
  s.items = ui::take_noted_items();
  if (Status written = state_report_.write(s); !written) {
    std::fprintf(stderr, "kinesphere: %s\n", written.error().message.c_str());
  }
}

void DesktopApp::show(const Clip& clip, bool from_start) {
  if (comparing()) return;  // the compared dancers hold the stage; leaving shows the clip again
  stage_.prepare(clip);
  if (from_start) {
    transport_.load(clip.frame_count, clip.fps);
    frame_dancer(0, 30);  // the figure over its first second, wherever the clip starts
  } else {
    transport_.reload(clip.frame_count, clip.fps);
  }
  followed_root_ = stage_.root_position(transport_.frame());
}

void DesktopApp::draw_frame(double seconds) {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  const ImGuiIO& io = ImGui::GetIO();
  const bool resized = io.DisplaySize.x != display_size_.x || io.DisplaySize.y != display_size_.y;
  // The first frame leaves the arrangement from ImGui's ini alone; later resizes lay out anew.
  // View > Reset layout and a saved layout that does not fit the window lay out anew too.
  relayout_ = (resized && display_size_.x > 0.0f) || relayout_next_;
  relayout_next_ = false;
  display_size_ = io.DisplaySize;
  layout_ =
      ui::default_layout(io.DisplaySize.x, io.DisplaySize.y, ui_scale_, ui::main_menu_height());

  const ui::TimelineRequest keys = ui::apply_timeline_keys(transport_);
  if (dance_.showing_dance() && !comparing()) dance_.apply(keys, -1);
  viewport_input_.update(camera_, layout_.viewport);
  draw_panels();
  check_saved_layout();

  // With music, the dance's time comes from the music's clock.
  if (music_.open()) {
    music_.follow(transport_, seconds);
  } else {
    transport_.advance(seconds);
  }
  if ((dance_.shown_clip() != nullptr || compare_.ready()) && follow_) follow_dancer();

  int width = 0, height = 0;
  glfwGetFramebufferSize(window_, &width, &height);
  glViewport(0, 0, width, height);
  glClearColor(kBackground[0], kBackground[1], kBackground[2], 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (io.DisplaySize.x > 0.0f && io.DisplaySize.y > 0.0f) {
    if (comparing() && compare_.ready()) {
      draw_compared_dancers(width / io.DisplaySize.x, height / io.DisplaySize.y, height);
      glViewport(0, 0, width, height);
    } else if (dance_.shown_clip() != nullptr) {
      draw_viewport(width / io.DisplaySize.x, height / io.DisplaySize.y, width, height);
    }
  }
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

// Keeps the dancer in view: the camera travels with the root across the floor, so that the
// user's own orbit, pan and zoom are kept.
void DesktopApp::follow_dancer() {
  const glm::vec3 root = stage_.root_position(transport_.frame());
  const glm::vec3 moved(root.x - followed_root_.x, 0.0f, root.z - followed_root_.z);
  camera_.set_target(camera_.target() + moved);
  followed_root_ = root;
}

// Draws the 3D view into the viewport rectangle; scale_x/y convert window to framebuffer
// pixels, whose rows count from the bottom.
void DesktopApp::draw_viewport(float scale_x, float scale_y, int framebuffer_width,
                               int framebuffer_height) {
  const ui::Rect& view = layout_.viewport;
  const int x = static_cast<int>(view.x * scale_x);
  const int w = static_cast<int>(view.width * scale_x);
  const int h = static_cast<int>(view.height * scale_y);
  const int y = framebuffer_height - static_cast<int>((view.y + view.height) * scale_y);
  if (w <= 0 || h <= 0) return;
  glViewport(x, y, w, h);
  const render::CameraMatrices camera = camera_.matrices(static_cast<float>(w) / h);
  const Clip& clip = *dance_.shown_clip();
  stage_.draw(clip, transport_.frame(), transport_.phase(), camera);
  int cut_frame = 0;
  if (const int ghost = dance_.ghost_frame(&cut_frame); ghost >= 0) {
    stage_.draw_ghost(clip, ghost, cut_frame, camera);
  }
  glViewport(0, 0, framebuffer_width, framebuffer_height);
}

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
