#include "app/desktop/project_controller.h"

#include <cstdio>
#include <filesystem>

#include "app/desktop/dance_controller.h"
#include "app/desktop/desktop_options.h"
#include "app/desktop/evaluation_controller.h"
#include "app/desktop/heatmap_controller.h"
#include "app/desktop/joint_fix_controller.h"
#include "app/desktop/library_controller.h"
#include "app/desktop/recent_projects.h"

namespace ks::desktop {
namespace {

std::string absolute_normal(const std::string& path) {
  return std::filesystem::absolute(path).lexically_normal().string();
}

// What the menu bar says of a project naming paths outside its folder (Project::outside_paths):
// the first, and how many more; every line goes to stderr. Empty when there are none.
std::string outside_paths_note(const std::vector<std::string>& lines) {
  if (lines.empty()) return "";
  for (const std::string& line : lines)
    std::fprintf(stderr, "kinesphere: warning: %s\n", line.c_str());
  std::string note = "This project names " + std::to_string(lines.size()) +
                     (lines.size() == 1 ? " path" : " paths") + " outside its folder: " + lines[0];
  if (lines.size() > 1)
    note += " (and " + std::to_string(lines.size() - 1) + " more, listed on stderr)";
  return note;
}

}  // namespace

ProjectController::ProjectController(LibraryController& library, DanceController& dance,
                                     EvaluationController& evaluation, HeatmapController& heatmap,
                                     JointFixController& joints, std::string recent_file,
                                     bool leave_user_files)
    : library_(library),
      dance_(dance),
      evaluation_(evaluation),
      heatmap_(heatmap),
      joints_(joints),
      recent_file_(std::move(recent_file)),
      leave_user_files_(leave_user_files) {}

void ProjectController::load_recent() {
  recent_ = load_recent_projects(recent_file_);
}

void ProjectController::set_status(const std::string& message, bool failed, Cause cause) {
  show_status(message, failed, cause);
  std::fprintf(stderr, "kinesphere: %s\n", message.c_str());
}

void ProjectController::show_status(const std::string& message, bool failed, Cause cause) {
  status_ = message;
  status_failed_ = failed;
  status_cause_ = cause;
}

void ProjectController::set_music(std::optional<ProjectMusic> music) {
  if (music == music_) return;
  music_ = std::move(music);
  tracker_.mark_changed();
}

SessionState ProjectController::session_state() const {
  SessionState s;
  s.library = library_.inputs();
  s.analysis = library_.job().cache_file();
  s.mirror = library_.mirror();
  s.graph = dance_.settings();
  s.blend = dance_.blend();
  s.evaluation = evaluation_.settings();
  s.plan = dance_.plan();
  s.joint_map = joints_.every_clip();
  s.joint_fixes = joints_.fixes();
  s.view = view_;
  s.exporting = exporting_;
  s.music = music_;
  const CompositionEditor* editor = dance_.composer().editor();
  if (editor != nullptr && !editor->composition().empty()) {
    s.dance = ProjectComposition{dance_name_, editor->composition(), editor->undo_history(),
                                 editor->redo_history()};
  } else if (dance_.pending()) {
    s.dance = *dance_.pending();  // opened, its analysis still running
  }
  return s;
}

void ProjectController::remember_recent(const std::string& path) {
  recent_ = add_recent_project(std::move(recent_), path);
  if (leave_user_files_ || recent_file_.empty()) return;  // the user's list is left alone
  if (Status saved = save_recent_projects(recent_file_, recent_); !saved) {
    std::fprintf(stderr, "kinesphere: %s\n", saved.error().message.c_str());
  }
}

void ProjectController::write_project(const std::string& path) {
  const Project project = project_from_session(session_state(), project_);
  if (Status saved = save_project(project, path); !saved) {
    set_status(saved.error().message, true, Cause::save);
    return;
  }
  project_ = project;
  path_ = absolute_normal(path);
  tracker_.mark_saved();
  std::error_code ec;
  std::filesystem::remove(autosave_path(path_), ec);  // older than the save now
  remember_recent(path_);
  set_status("Saved " + path_, false, Cause::save);
}

// Forgets the library, the analysis adopted from it and the dance, before another is loaded.
void ProjectController::reset_session() {
  dance_.finish_preparing();  // its worker reads the library being replaced
  heatmap_.cancel();
  library_.reset();
  dance_.reset();
}

void ProjectController::new_project() {
  reset_session();
  library_.job().forget();  // no clips: the last analysis is of no library now
  project_ = Project{};
  path_.clear();
  dance_name_ = kDefaultDanceName;
  dance_.settings() = ui::GraphSettings{};
  dance_.set_dance_options(PolicyOptions{}, BlendOptions{});
  dance_.clear_plan();
  music_.reset();
  ++music_generation_;
  evaluation_.set_settings(ui::EvaluationSettings{});
  library_.set_mirror(false);
  joints_.restore({}, {});
  view_ = ProjectView{};
  opened_view_.reset();
  exporting_ = ProjectExport{};
  opened_export_ = ProjectExport{};  // a new project starts with the default choices
  settle_ = Settle::saved;
  status_.clear();
}

void ProjectController::open_project(const std::string& path, bool offer_autosave) {
  if (offer_autosave && !leave_user_files_ && autosave_is_newer(path)) {
    autosave_offer_ = path;
    return;
  }
  Result<Project> loaded = load_project(path);
  if (!loaded) {
    set_status(loaded.error().message, true);
    return;
  }
  apply_project(*loaded, path, false);
  if (const std::string note = outside_paths_note(loaded->outside_paths); !note.empty())
    show_status(note, false);
}

// Makes `project` the session (its library is analysed, or its saved analysis loaded; the dance
// comes back with its history once the analysis is ready). Saving goes to `path`; a restored
// autosave counts as unsaved.
void ProjectController::apply_project(const Project& project, const std::string& path,
                                      bool from_autosave) {
  reset_session();
  SessionState s = session_from_project(project);
  dance_.settings() = s.graph;
  dance_.set_dance_options(project.policy, project.blend);  // its intervals, weights and blend
  dance_.clear_plan();
  if (s.plan) (void)dance_.use_plan(*s.plan);  // followed once the analysis is ready
  music_ = s.music;
  ++music_generation_;
  s.evaluation.folded_at_start = evaluation_.settings().folded_at_start;
  evaluation_.set_settings(s.evaluation);
  project_ = project;
  path_ = absolute_normal(path);
  dance_name_ = s.dance ? s.dance->name : kDefaultDanceName;
  dance_.set_pending(std::move(s.dance), s.analysis);
  library_.set_mirror(s.mirror);                // before the clips join, which starts the analysis
  joints_.restore(s.joint_map, s.joint_fixes);  // so does the analysis read the files
  view_ = s.view;
  opened_view_ = s.view;
  view_ready_ = false;
  exporting_ = s.exporting;
  opened_export_ = s.exporting;
  std::fprintf(stderr, "kinesphere: opened project %s (%zu library inputs%s)\n", path_.c_str(),
               s.library.size(), from_autosave ? ", from its autosave" : "");
  dance_.add_clips(s.library);
  joints_.retry_fixed(library_.library());  // the files fixed by hand join the library again
  remember_recent(path_);
  settle_ = from_autosave ? Settle::changed : Settle::saved;
  status_.clear();
}

void ProjectController::answer_autosave_offer(bool restore) {
  const std::string open = autosave_offer_;
  autosave_offer_.clear();
  if (!restore) {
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

void ProjectController::autosave(double now) {
  if (leave_user_files_ || !tracker_.autosave_due(now, autosave_seconds_)) return;
  tracker_.mark_autosaved(now);
  const std::string path = autosave_path(path_);
  if (path.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
  if (Status s = save_project(project_from_session(session_state(), project_), path); !s) {
    tracker_.mark_autosave_failed(now);
    set_status("Autosave failed: " + s.error().message, true, Cause::autosave);
    return;
  }
  std::fprintf(stderr, "kinesphere: autosaved to %s\n", path.c_str());
  // Its cause is gone: the failure leaves the menu bar.
  if (status_failed_ && status_cause_ == Cause::autosave) show_status("", false);
}

std::optional<std::string> ProjectController::end_frame(double now) {
  // Unsaved changes: what the title shows and what the autosave writes.
  tracker_.observe(&dance_.composer(), dance_.composer().dance_version(), dance_.settings(),
                   library_.mirror(), evaluation_.settings());
  if (settle_ != Settle::none && !dance_.preparing() && dance_.pending() == std::nullopt) {
    if (settle_ == Settle::saved) tracker_.mark_saved();
    if (settle_ == Settle::changed) tracker_.mark_changed();
    settle_ = Settle::none;
    view_ready_ = true;
  }
  autosave(now);
  std::string title = window_title(path_, tracker_.dirty());
  if (title == title_) return std::nullopt;
  title_ = title;
  return title;
}

std::optional<ProjectView> ProjectController::take_opened_view() {
  if (!view_ready_ || !opened_view_) return std::nullopt;
  std::optional<ProjectView> view = std::move(opened_view_);
  opened_view_.reset();
  return view;
}

std::optional<ProjectExport> ProjectController::take_opened_export() {
  std::optional<ProjectExport> choices = std::move(opened_export_);
  opened_export_.reset();
  return choices;
}

}  // namespace ks::desktop
