// The panels of the desktop program, each wired to the controller it shows: the controller
// says what the panel shows, the panel (ui/) draws it and says what the user asked, and the
// controller does it.
#include <cstdint>
#include <optional>
#include <string>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "app/desktop/desktop_app.h"
#include "app/desktop/freed_memory.h"
#include "core/io/clip_export.h"
#include "core/synthesis/style_guide.h"
#include "ui/autosave_offer.h"
#include "ui/evaluation_panel.h"
#include "ui/graph_panel.h"
#include "ui/heatmap_panel.h"
#include "ui/joint_map_editor.h"
#include "ui/library_panel.h"
#include "ui/main_menu.h"
#include "ui/timeline_panel.h"
#include "ui/unsaved_prompt.h"

namespace ks::desktop {
namespace {

// An ImGui texture id of a GL texture.
void* texture_id(const render::RgbaTexture& texture) {
  return reinterpret_cast<void*>(static_cast<intptr_t>(texture.id()));
}

}  // namespace

// A new composer starts the similarity map of its first two clips.
void DesktopApp::adopt_analysis() {
  if (!dance_.adopt_analysis()) return;
  release_freed_memory();  // the library this one replaced
  heatmap_.pick_first_clips(static_cast<int>(dance_.clip_names().size()));
  start_heatmap();
}

void DesktopApp::start_heatmap() {
  heatmap_.start(dance_.composer(), library_.library(), guide_weights(dance_.settings().params));
}

void DesktopApp::draw_heatmap() {
  ui::HeatmapView view = heatmap_.view(dance_.composer(), dance_.clip_names(),
                                       guide_weights(dance_.settings().params));
  if (const PairHeatmap* h = view.heatmap) {
    if (heatmap_.needs_pictures(*h)) {
      heatmap_pose_.upload(h->cols(), h->rows(), ui::heatmap_pixels(h->posture));
      if (h->has_style)
        heatmap_style_.upload(h->cols(), h->rows(), ui::heatmap_pixels(h->similarity));
      heatmap_.pictures_drawn(*h);
    }
    view.pose_texture = texture_id(heatmap_pose_);
    if (h->has_style) view.style_texture = texture_id(heatmap_style_);
  }
  // Over the right half of the 3D view by default; a normal, movable ImGui window.
  const ui::Rect& v = layout_.viewport;
  const ui::Rect rect{v.x + 0.5f * v.width, v.y, 0.5f * v.width, 0.6f * v.height};
  const ui::HeatmapAction action =
      ui::draw_heatmap_panel(heatmap_.settings(), view, rect, relayout_);
  if (action.clips_changed) start_heatmap();
  if (action.preview) {
    if (Status shown = dance_.preview_transition(action); !shown) {
      heatmap_.set_message(shown.error().message);
    }
  }
}

// Folded over the left half of the 3D view by default (the similarity map takes the right).
void DesktopApp::draw_evaluation() {
  const ui::EvaluationView view = evaluation_.view(
      dance_.composer().analysis(), static_cast<int>(library_.library().clips().size()));
  const ui::Rect& v = layout_.viewport;
  const ui::Rect rect{v.x, v.y, 0.5f * v.width, 0.6f * v.height};
  const ui::EvaluationAction action =
      ui::draw_evaluation_panel(evaluation_.settings(), view, rect, relayout_);
  if (action.labels_changed) evaluation_.relabel(library_.library());
  if (action.cancel) evaluation_.cancel();
  if (action.run) {
    evaluation_.start(library_.job().result(), library_.library(), dance_.settings().params);
  }
}

void DesktopApp::draw_library() {
  evaluation_.refresh(library_.library());
  joints_.refresh(library_.library().failed());
  const ClipLibrary& library = library_.library();
  const ui::LibraryAction asked =
      ui::draw_library_panel_actions({library.clips(), library.failed(), dance_.current(),
                                      evaluation_.clip_labels(), joints_.fixable()},
                                     layout_.library, relayout_);
  if (asked.picked >= 0) dance_.select(asked.picked);
  if (asked.add_clips) file_dialog_.open(project_.ask_for_file(FilePurpose::add_clips));
  if (asked.add_demo) dance_.add_clips({kDefaultLibrary});
  if (asked.fix_failed >= 0) {
    const std::string& path = library.failed()[static_cast<size_t>(asked.fix_failed)].path;
    if (Status opened = joints_.open(path); !opened) {
      project_.show_status(opened.error().message, true);
    }
  }
}

// Reloads a fixed file with its picked joints; it joins the library, which is analysed again.
void DesktopApp::draw_joint_fix() {
  ui::JointMapFix* fix = joints_.editing();
  if (fix == nullptr) return;
  const ui::JointMapEditorAction action = ui::draw_joint_map_editor(*fix, joints_.window_open());
  if (action.apply) {
    const JointFixOutcome outcome =
        joints_.apply(action.path, action.overrides, library_.library());
    if (outcome.added >= 0) dance_.select(outcome.added);
    if (!outcome.problem.empty()) project_.show_status(outcome.problem, true);
    if (outcome.added >= 0) library_.start_analysis(true);
  }
  joints_.close_if_done();
}

// The File menu and its dialogs; once per frame, after the panels.
void DesktopApp::draw_project_menu() {
  const bool can_export = dance_.composer().dance() != nullptr;
  ui::MainMenuView menu = project_.menu_view(can_export);
  menu.following = follow_;
  menu.mirrored = camera_.mirrored();
  menu.compare = {dance_.composer().has_graphs(), compare_mode_ == CompareMode::side_by_side,
                  compare_mode_ == CompareMode::ab_study};
  const ui::MainMenuRequest asked = ui::draw_main_menu(menu);
  apply_view_menu(asked);
  apply_compare_menu(asked.compare);
  if (std::optional<FilePurpose> purpose = project_.handle_menu(asked, can_export)) {
    file_dialog_.open(project_.ask_for_file(*purpose));
  }
  draw_file_dialogs();
  if (project_.unsaved_prompt() != DropStep::none) {
    const ui::UnsavedAnswer answer = ui::draw_unsaved_prompt(project_.unsaved_prompt_text());
    if (std::optional<FilePurpose> purpose = project_.answer_unsaved_prompt(answer)) {
      file_dialog_.open(project_.ask_for_file(*purpose));
    }
  }
  if (project_.quitting()) glfwSetWindowShouldClose(window_, GLFW_TRUE);
  if (!project_.autosave_offer().empty()) {
    const ui::AutosaveAnswer answer = ui::draw_autosave_offer(project_.autosave_offer());
    if (answer != ui::AutosaveAnswer::none) {
      project_.answer_autosave_offer(answer == ui::AutosaveAnswer::restore);
    }
  }
  const ui::ExportSettings& kept = export_dialog_.settings();
  project_.set_view(view_shown(), {kept.source_units, kept.mesh, kept.fps});
  if (std::optional<std::string> title = project_.end_frame(glfwGetTime())) {
    glfwSetWindowTitle(window_, title->c_str());
  }
  if (std::optional<ProjectView> opened = project_.take_opened_view()) restore_view(*opened);
  if (std::optional<ProjectExport> e = project_.take_opened_export())
    export_dialog_.keep_choices(e->mesh, e->fps, e->source_units);
}

// The file dialog and the export dialog it may lead to.
void DesktopApp::draw_file_dialogs() {
  if (std::optional<std::string> path = file_dialog_.draw()) {
    const FileChoice choice = project_.chose_file(*path);
    if (choice.export_dance) {
      const Clip& dance = *dance_.composer().dance();
      export_dialog_.open(*path, choice.gltf, dance.frame_count, static_cast<int>(dance.fps),
                          source_units_per_metre(dance));
    }
  }
  if (std::optional<ui::ExportSettings> e = export_dialog_.draw()) {
    const Status saved = project_.export_dance(*e);
    export_dialog_.finish(saved.ok(), saved ? "" : saved.error().message);
  }
}

void DesktopApp::draw_panels() {
  draw_library();
  library_.poll();
  adopt_analysis();
  const ui::AnalysisAction action =
      analysis_panel_.draw(library_.analysis_view(), layout_.analysis, relayout_, glfwGetTime());
  if (action == ui::AnalysisAction::run) library_.start_analysis(false);
  if (action == ui::AnalysisAction::cancel) library_.job().cancel();
  if (action == ui::AnalysisAction::toggle_mirror) {
    library_.set_mirror(!library_.mirror());
    library_.start_analysis(true);
  }
  dance_.after_graph_panel(
      ui::draw_graph_panel(dance_.settings(), dance_.graph_view(), layout_.graph, relayout_));
  dance_.set_dragging(ImGui::IsAnyItemActive());  // a slider held: its runs make one undo step
  draw_compare();  // while comparing, two lanes take the timeline's place
  draw_music();
  if (!comparing()) {
    TimelineFrame timeline = dance_.timeline();
    timeline.view.music = music_strip();
    dance_.after_timeline(
        ui::draw_timeline_panel(transport_, timeline.view, layout_.timeline, relayout_), timeline);
  }
  draw_heatmap();
  draw_evaluation();
  draw_plan();
  draw_joint_fix();
  draw_project_menu();
}

}  // namespace ks::desktop
