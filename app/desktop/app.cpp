#include "app/desktop/app.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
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
#include "app/desktop/gl_window.h"
#include "app/desktop/screenshot.h"
#include "app/desktop/stage.h"
#include "render/camera.h"
#include "ui/analysis_panel.h"
#include "ui/library_panel.h"
#include "ui/panel_layout.h"
#include "ui/playback_panel.h"
#include "ui/transport.h"
#include "ui/viewport_input.h"

namespace ks::desktop {
namespace {

constexpr float kFontSize = 15.0f;
constexpr const char* kFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
const float kBackground[3] = {0.13f, 0.14f, 0.16f};

// Where ImGui keeps the user's panel arrangement between runs.
std::string ini_path() {
  namespace fs = std::filesystem;
  fs::path folder;
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg != nullptr && *xdg != '\0') {
    folder = xdg;
  } else if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
    folder = fs::path(home) / ".config";
  } else {
    return "kinesphere-imgui.ini";
  }
  folder /= "kinesphere";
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
    add_to_library(options_.inputs.empty() ? std::vector<std::string>{kDefaultLibrary}
                                           : options_.inputs);
  }

  // Runs the frame loop; returns the exit code.
  int run() {
    // A screenshot shows the finished analysis, so it waits for it before counting frames.
    if (options_.screenshot) {
      while (!job_.wait(0.1) && !glfwWindowShouldClose(window_)) glfwPollEvents();
      report_analysis();
    }
    double last_time = glfwGetTime();
    int rendered = 0;
    while (!glfwWindowShouldClose(window_)) {
      glfwPollEvents();
      if (!dropped_.empty()) {
        add_to_library(dropped_);
        dropped_.clear();
      }
      const double now = glfwGetTime();
      // A screenshot shows the same moment however fast the machine is.
      const double seconds = options_.screenshot ? 1.0 / 60.0 : std::min(now - last_time, 0.1);
      last_time = now;

      draw_frame(seconds);
      if (options_.screenshot && ++rendered >= options_.frames) {
        stop_analysis();
        return take_screenshot();
      }
      glfwSwapBuffers(window_);
      if (options_.close_after_frames && ++rendered >= options_.frames) {
        glfwSetWindowShouldClose(window_, GLFW_TRUE);
      }
    }
    stop_analysis();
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

  void select(int index) {
    current_ = index;
    const Clip& clip = library_.clips()[static_cast<size_t>(index)].clip;
    stage_.prepare(clip);
    transport_.load(clip.frame_count, clip.fps);
    glm::vec3 box_min, box_max;
    stage_.body_envelope(0, box_min, box_max);
    const ui::Rect& view = layout_.viewport;
    camera_.frame(box_min, box_max, view.height > 0.0f ? view.width / view.height : 16.0f / 9.0f);
    followed_root_ = stage_.root_position(0);
    glfwSetWindowTitle(window_, ("Kinesphere - " + clip.name).c_str());
  }

  // Keeps the dancer in view: the camera travels with the root across the floor, so that the
  // user's own orbit, pan and zoom are kept.
  void follow_dancer() {
    const glm::vec3 root = stage_.root_position(transport_.frame());
    const glm::vec3 moved(root.x - followed_root_.x, 0.0f, root.z - followed_root_.z);
    camera_.set_target(camera_.target() + moved);
    followed_root_ = root;
  }

  void draw_frame(double seconds) {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    const ImGuiIO& io = ImGui::GetIO();
    const bool resized = io.DisplaySize.x != display_size_.x || io.DisplaySize.y != display_size_.y;
    // The first frame leaves the arrangement from ImGui's ini alone; later resizes lay out anew.
    const bool relayout = resized && display_size_.x > 0.0f;
    display_size_ = io.DisplaySize;
    layout_ = ui::default_layout(io.DisplaySize.x, io.DisplaySize.y, ui_scale_);

    ui::apply_playback_shortcuts(transport_);
    viewport_input_.update(camera_, layout_.viewport);
    const std::vector<LoadedClip>& clips = library_.clips();
    const int picked =
        ui::draw_library_panel({clips, library_.failed(), current_}, layout_.library, relayout);
    const std::string name = current_ >= 0 ? clips[static_cast<size_t>(current_)].clip.name : "";
    ui::draw_playback_panel(transport_, name, layout_.playback, relayout);
    if (picked >= 0) select(picked);
    if (job_.poll()) report_analysis();
    const ui::AnalysisAction action =
        analysis_panel_.draw(analysis_view(job_), layout_.analysis, relayout, glfwGetTime());
    if (action == ui::AnalysisAction::run) start_analysis(false);
    if (action == ui::AnalysisAction::cancel) job_.cancel();

    transport_.advance(seconds);
    if (current_ >= 0) follow_dancer();

    int width = 0, height = 0;
    glfwGetFramebufferSize(window_, &width, &height);
    glViewport(0, 0, width, height);
    glClearColor(kBackground[0], kBackground[1], kBackground[2], 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (current_ >= 0 && io.DisplaySize.x > 0.0f && io.DisplaySize.y > 0.0f) {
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
    const Clip& clip = library_.clips()[static_cast<size_t>(current_)].clip;
    const render::CameraMatrices camera = camera_.matrices(static_cast<float>(w) / h);
    stage_.draw(clip, transport_.frame(), transport_.phase(), camera);
    int width = 0, height = 0;
    glfwGetFramebufferSize(window_, &width, &height);
    glViewport(0, 0, width, height);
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
  ImVec2 display_size_{0.0f, 0.0f};
  float ui_scale_ = 1.0f;
  glm::vec3 followed_root_{0.0f};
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
