#pragma once
// The program once its window and GL context exist: the frame loop, the 3D viewport and the
// wiring of the controllers (which hold the state and make the decisions) to the panels. The
// loop and the viewport are in app.cpp, the panels' wiring in app_panels.cpp.

#include <array>
#include <optional>
#include <string>

#include <imgui.h>

#include "app/desktop/ab_study_controller.h"
#include "app/desktop/analysis_cache_location.h"
#include "app/desktop/compare_session.h"
#include "app/desktop/dance_controller.h"
#include "app/desktop/desktop_options.h"
#include "app/desktop/evaluation_controller.h"
#include "app/desktop/heatmap_controller.h"
#include "app/desktop/joint_fix_controller.h"
#include "app/desktop/library_controller.h"
#include "app/desktop/music_player.h"
#include "app/desktop/project_controller.h"
#include "app/desktop/recent_projects.h"
#include "app/desktop/soak_run.h"
#include "app/desktop/stage.h"
#include "app/desktop/state_report.h"
#include "app/desktop/telemetry.h"
#include "render/camera.h"
#include "render/rgba_texture.h"
#include "ui/analysis_panel.h"
#include "ui/compare_menu.h"
#include "ui/export_dialog.h"
#include "ui/file_dialog.h"
#include "ui/music_panel.h"
#include "ui/panel_layout.h"
#include "ui/plan_panel.h"
#include "ui/transport.h"
#include "ui/viewport_input.h"

struct GLFWwindow;

namespace ks::desktop {

/// The desktop program's window and everything it shows; the viewport the dance controller
/// plays clips in.
class DesktopApp final : public ClipViewport {
 public:
  /// Wires the controllers; `options` must outlive the program.
  DesktopApp(GLFWwindow* window, Stage stage, const DesktopOptions& options);
  /// Shuts ImGui down.
  ~DesktopApp() override;
  DesktopApp(const DesktopApp&) = delete;
  DesktopApp& operator=(const DesktopApp&) = delete;

  /// Sets up ImGui and the window callbacks and loads the first library or project; the object
  /// must not move afterwards.
  void start();
  /// Runs the frame loop until the window closes (or the screenshot is saved); returns the exit
  /// code.
  int run();

  /// Puts `clip` in the viewport: from its first frame with the camera framing it, or keeping
  /// the playhead and the camera.
  void show(const Clip& clip, bool from_start) override;
  /// The frame the playhead is on.
  int64_t frame() const override { return transport_.frame(); }

 private:
  // app.cpp: the frame and the viewport.
  void draw_frame(double seconds);
  void follow_dancer();
  void draw_viewport(float scale_x, float scale_y, int framebuffer_width, int framebuffer_height);
  // app_panels.cpp: each panel with the controller it shows.
  void adopt_analysis();
  void start_heatmap();
  void draw_panels();
  void draw_library();
  void draw_heatmap();
  void draw_evaluation();
  void draw_joint_fix();
  void draw_project_menu();
  void draw_file_dialogs();
  void write_state();
  // plan_panel_wiring.cpp: the plan file of --plan, the Plan panel, --dump-state.
  void follow_plan_file(const std::string& path);
  void draw_plan();
  void dump_state();
  // compare_wiring.cpp: two dancers side by side and the blind A/B study.
  enum class CompareMode { off, side_by_side, ab_study };
  bool comparing() const { return compare_mode_ != CompareMode::off; }
  void ask_to_compare();
  void start_comparing(CompareMode mode);
  void leave_comparing();
  void compose_compared();
  void draw_compare();
  void draw_ab_study();
  void apply_compare_menu(const ui::CompareMenuRequest& asked);
  void draw_compared_dancers(float scale_x, float scale_y, int framebuffer_height);
  // music_panel_wiring.cpp: the Music panel, --music, the music under the timeline.
  void open_music();
  void draw_music();
  void show_music_notice();
  void sync_project_music();
  void compose_to_music();
  const ui::MusicStripView* music_strip();
  // app_soak.cpp: --soak, the program driving itself.
  void soak_frame(double now);
  // view_menu.cpp: the View menu, framing the dancer, a saved layout that no longer fits, and
  // the view a project keeps.
  void apply_view_menu(const ui::MainMenuRequest& asked);
  void frame_dancer(int first_frame, int frames);
  void check_saved_layout();
  ProjectView view_shown() const;
  void restore_view(const ProjectView& view);

  GLFWwindow* window_;
  Stage stage_;
  const DesktopOptions& options_;
  std::string ini_file_;
  float ui_scale_ = 1.0f;
  ui::Transport transport_;
  render::OrbitCamera camera_;
  ui::ViewportInput viewport_input_;
  ui::PanelLayout layout_;
  bool relayout_ = false;        // the window was resized this frame: panels go to their places
  bool relayout_next_ = false;   // View > Reset layout, or a saved layout that does not fit
  bool layout_checked_ = false;  // the saved layout was compared with the window
  ImVec2 display_size_{0.0f, 0.0f};
  glm::vec3 followed_root_{0.0f};
  bool follow_ = true;  // View > Follow the dancer
  ui::AnalysisPanel analysis_panel_;
  ui::FileDialog file_dialog_;
  ui::ExportDialog export_dialog_;
  render::RgbaTexture heatmap_pose_, heatmap_style_;  // the similarity maps as pictures
  Telemetry telemetry_;
  // The controllers, in the order they depend on each other (the dance waits for its worker,
  // which reads the library, before the library goes).
  JointFixController joints_;
  LibraryController library_{joints_, analysis_cache_folder()};
  DanceController dance_{library_, *this};
  HeatmapController heatmap_;
  EvaluationController evaluation_;
  ProjectController project_{library_,
                             dance_,
                             evaluation_,
                             heatmap_,
                             joints_,
                             recent_projects_file(),
                             options_.screenshot.has_value()};
  StateReport state_report_;  // --state-out
  ui::PlanPanelState plan_panel_;
  std::string plan_message_;            // why the plan was not followed, opened or saved
  std::optional<PlanSpec> plan_shown_;  // the plan in use the panel was last given
  MusicPlayer music_;
  ui::MusicPanelState music_panel_;
  std::string music_message_;       // why the track could not be read or composed to
  int music_generation_ = 0;        // the project music the panel was last given
  ui::MusicStripView music_strip_;  // what the timeline shows of the music this frame
  std::optional<SoakRun> soak_;     // --soak, once the first graphs are ready
  double soak_start_ = 0.0;         // glfwGetTime() when the soak began
  double soak_last_frame_ = 0.0;    // glfwGetTime() of the frame before
  bool soak_done_ = false;          // the soak ran its time: the window closes

  // Comparing (compare_wiring.cpp).
  CompareMode compare_mode_ = CompareMode::off;
  CompareMode compare_asked_ = CompareMode::off;  // --compare, --ab-study: once graphs are built
  CompareSession compare_;
  std::array<CompareSideSpec, 2> compare_sides_ = mg_and_lma_sides();  // side by side's
  AbStudyController ab_;
  std::optional<Stage> right_stage_;  // the right dancer's (the left one is on stage_)
  std::string compare_message_;       // why the dancers or the answer failed
  double ab_shown_at_ = 0.0;          // glfwGetTime() when the pair began to play
  int compare_tried_ = -1;            // the graph version the dancers were last composed on
};

}  // namespace ks::desktop
