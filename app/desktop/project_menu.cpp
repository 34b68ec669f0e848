// The File menu side of ProjectController: what the menu asks, the steps that drop the session
// and the prompt before them, the file dialog's purposes and choices, and exporting the dance.
#include <filesystem>
#include <limits>
#include <string>

#include "app/desktop/dance_controller.h"
#include "app/desktop/library_controller.h"
#include "app/desktop/project_controller.h"
#include "core/io/clip_export.h"

namespace ks::desktop {

std::string ProjectController::folder() const {
  if (path_.empty()) return "";
  return std::filesystem::path(path_).parent_path().string();
}

std::string ProjectController::stem() const {
  return path_.empty() ? "untitled" : std::filesystem::path(path_).stem().string();
}

ui::MainMenuView ProjectController::menu_view(bool can_export) const {
  ui::MainMenuView view;
  view.recent = recent_;
  view.can_export = can_export;
  view.status = &status_;
  view.status_failed = status_failed_;
  return view;
}

std::optional<FilePurpose> ProjectController::handle_menu(const ui::MainMenuRequest& asked,
                                                          bool can_export) {
  std::optional<FilePurpose> ask;
  if (asked.new_project) ask_to_drop(DropStep::new_project);
  if (asked.open) ask = FilePurpose::open_project;
  if (!asked.open_recent.empty()) ask_to_drop(DropStep::open_project, asked.open_recent);
  if (asked.quit) ask_to_drop(DropStep::quit);
  if (asked.save && !path_.empty()) write_project(path_);
  if (asked.save_as || (asked.save && path_.empty())) ask = FilePurpose::save_project;
  if (asked.add_clips) ask = FilePurpose::add_clips;
  if (asked.export_gltf && can_export) ask = FilePurpose::export_gltf;
  if (asked.export_bvh && can_export) ask = FilePurpose::export_bvh;
  return ask;
}

bool ProjectController::ask_to_drop(DropStep step, const std::string& path) {
  if (leave_user_files_ || !dirty()) {
    do_step(step, path);
    return true;
  }
  // Whatever the answer, the changes are in the autosave before anything is dropped.
  autosave(std::numeric_limits<double>::infinity());
  prompt_step_ = step;
  prompt_path_ = path;
  return false;
}

void ProjectController::do_step(DropStep step, const std::string& path) {
  prompt_step_ = DropStep::none;
  switch (step) {
    case DropStep::none:
      break;
    case DropStep::new_project:
      new_project();
      break;
    case DropStep::open_project:
      open_project(path);
      break;
    case DropStep::quit:
      quitting_ = true;
      break;
  }
}

std::string ProjectController::unsaved_prompt_text() const {
  switch (prompt_step_) {
    case DropStep::new_project:
      return "starting a new project";
    case DropStep::open_project:
      return "opening " + std::filesystem::path(prompt_path_).filename().string();
    case DropStep::quit:
      return "quitting";
    case DropStep::none:
      break;
  }
  return "";
}

std::optional<FilePurpose> ProjectController::answer_unsaved_prompt(ui::UnsavedAnswer answer) {
  const DropStep step = prompt_step_;
  if (answer == ui::UnsavedAnswer::none || step == DropStep::none) return std::nullopt;
  prompt_step_ = DropStep::none;
  if (answer == ui::UnsavedAnswer::cancel) return std::nullopt;
  if (answer == ui::UnsavedAnswer::save) {
    if (path_.empty()) {  // never saved: where to, first
      after_save_as_ = step;
      return FilePurpose::save_project;
    }
    write_project(path_);
    if (dirty()) return std::nullopt;  // the save failed (the menu bar says why): stay
  }
  do_step(step, prompt_path_);
  return std::nullopt;
}

bool ProjectController::may_close() {
  if (quitting_) return true;
  if (prompt_step_ == DropStep::none) ask_to_drop(DropStep::quit);
  return quitting_;
}

ui::FileDialogConfig ProjectController::ask_for_file(FilePurpose purpose) {
  purpose_ = purpose;
  if (purpose != FilePurpose::save_project) after_save_as_ = DropStep::none;
  ui::FileDialogConfig c;
  c.folder = folder();
  const auto save_as = [&](const char* title, const char* extension, const char* confirm) {
    c.title = title;
    c.mode = ui::FileDialogMode::save;
    c.extensions = {extension};
    c.default_extension = extension;
    c.name = stem() + extension;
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
  return c;
}

FileChoice ProjectController::chose_file(const std::string& path) {
  FileChoice choice;
  switch (purpose_) {
    case FilePurpose::open_project:
      ask_to_drop(DropStep::open_project, path);
      break;
    case FilePurpose::save_project:
      write_project(path);
      // Save As asked by the prompt: the step goes on once the project is saved.
      if (after_save_as_ != DropStep::none && !dirty()) do_step(after_save_as_, prompt_path_);
      after_save_as_ = DropStep::none;
      break;
    case FilePurpose::add_clips:
      library_.wait_to_add(path);  // joins as a dropped file does
      tracker_.mark_changed();
      break;
    case FilePurpose::export_gltf:
    case FilePurpose::export_bvh:
      choice.export_dance = dance_.composer().dance() != nullptr;
      choice.gltf = purpose_ == FilePurpose::export_gltf;
      break;
  }
  return choice;
}

Status ProjectController::export_dance(const ui::ExportSettings& e) {
  const Clip* dance = dance_.composer().dance();
  if (dance == nullptr) return Error{"There is no dance to export."};
  ClipExportOptions options;
  options.frames.first = e.first;
  options.frames.last = e.last;
  options.frames.fps = e.fps == static_cast<int>(dance->fps) ? 0.0 : e.fps;
  options.mesh = e.gltf && e.mesh;
  options.units_per_metre = e.source_units ? 0.0 : 1.0;  // 0: the source clips' unit
  const Status saved = save_clip_file(*dance, e.path, options);
  if (saved) {
    set_status("Exported frames " + std::to_string(e.first) + "-" + std::to_string(e.last) +
                   " at " + std::to_string(e.fps) + " fps to " + e.path,
               false, Cause::export_dance);
  } else {
    set_status(saved.error().message, true, Cause::export_dance);
  }
  return saved;
}

}  // namespace ks::desktop
