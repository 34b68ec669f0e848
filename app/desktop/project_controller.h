#pragma once
// Projects and files in the desktop program, without any drawing: the File menu's requests
// (new, open, save, save as, recent, add clips, export), what the file dialog is opened for and
// what its choice does, the project last opened or saved, the dance restored from it, unsaved
// changes and the window title, the prompt to save them before a step that would drop them,
// the autosave every 30 seconds (and the offer to restore a newer one), the recent list, and
// the message shown in the menu bar (a failure goes once its cause is gone). What a project
// holds of the session is in project_session.

#include <optional>
#include <string>
#include <vector>

#include "app/desktop/project_session.h"
#include "core/base/result.h"
#include "core/io/project_file.h"
#include "ui/file_dialog.h"
#include "ui/main_menu.h"
#include "ui/panel_settings.h"
#include "ui/unsaved_prompt.h"

namespace ks::desktop {

class DanceController;
class EvaluationController;
class HeatmapController;
class JointFixController;
class LibraryController;

/// What the file dialog is opened for.
enum class FilePurpose { open_project, save_project, add_clips, export_gltf, export_bvh };

/// What a file picked in the dialog asks of the program beyond what the controller does.
struct FileChoice {
  /// True when the file is where the dance goes: the export dialog opens for it.
  bool export_dance = false;
  /// With export_dance: glTF (else BVH).
  bool gltf = false;
};

/// A step that drops the session, and so waits for the unsaved-changes prompt when it is dirty.
enum class DropStep { none, new_project, open_project, quit };

/// The project of the session and the File menu.
class ProjectController {
 public:
  /// Opens and saves the session of `library`, `dance`, `evaluation` and `joints` (and stops
  /// `heatmap` when the library is replaced). The recent list is kept in `recent_file` (empty: not
  /// saved). With `leave_user_files` (the screenshot mode) nothing is autosaved, no autosave is
  /// offered, nothing is asked before dropping the session and the recent list is not written.
  ProjectController(LibraryController& library, DanceController& dance,
                    EvaluationController& evaluation, HeatmapController& heatmap,
                    JointFixController& joints, std::string recent_file, bool leave_user_files);

  /// Reads the recent list.
  void load_recent();
  /// The music of the session as the Music panel has it now (nothing: no track); a change
  /// counts as unsaved.
  void set_music(std::optional<ProjectMusic> music);
  /// The music of the session (an opened project's, or as set_music left it).
  const std::optional<ProjectMusic>& music() const { return music_; }
  /// Increases whenever a project (or a new one) replaces the session's music.
  int music_generation() const { return music_generation_; }
  /// Starts a new, unsaved, empty project: no clips (the library panel offers to add some), the
  /// default settings. Drops the session at once: see ask_to_drop.
  void new_project();
  /// Opens a project; when its autosave is newer (and `offer_autosave`), the user is asked
  /// first which one to open (see autosave_offer).
  void open_project(const std::string& path, bool offer_autosave = true);
  /// Saves the session as the project at `path` and makes it the project's file.
  void write_project(const std::string& path);
  /// Writes the autosave when one is due at time `now` (seconds; infinity: whenever the session
  /// changed since the last autosave or save). A failure shows in the menu bar until an
  /// autosave or a save succeeds; the autosave is tried again after the interval.
  void autosave(double now);
  /// Seconds between autosaves of a changed session (kAutosaveSeconds unless set).
  void set_autosave_seconds(double seconds) { autosave_seconds_ = seconds; }

  /// Does `step` (opening `path` for open_project) now when nothing is unsaved; else writes the
  /// autosave first and asks the user (unsaved_prompt) before it. Returns true when done now.
  bool ask_to_drop(DropStep step, const std::string& path = "");
  /// The step waiting for the user's answer to the unsaved-changes prompt, or none.
  DropStep unsaved_prompt() const { return prompt_step_; }
  /// What the prompt says the step is, e.g. "starting a new project".
  std::string unsaved_prompt_text() const;
  /// The user's answer: save (then go on; an unsaved project asks where first, returned as
  /// the dialog to open), discard (go on) or cancel (stay).
  std::optional<FilePurpose> answer_unsaved_prompt(ui::UnsavedAnswer answer);
  /// True once a quit went ahead: the program closes its window.
  bool quitting() const { return quitting_; }
  /// The window's close button was pressed: true when it may close now (else the prompt is up).
  bool may_close();

  /// The project whose newer autosave the user is asked about, or empty.
  const std::string& autosave_offer() const { return autosave_offer_; }
  /// The user's answer to the offer: restore the autosave (it counts as unsaved) or open the
  /// saved project.
  void answer_autosave_offer(bool restore);

  /// What the menu bar shows; `can_export` when there is a dance to export.
  ui::MainMenuView menu_view(bool can_export) const;
  /// Does what the menu asked that needs no file (new, recent, save to the known file, add
  /// clips waits for the dialog) and returns what the file dialog must be opened for, if any.
  std::optional<FilePurpose> handle_menu(const ui::MainMenuRequest& asked, bool can_export);
  /// The file dialog for `purpose`, which is remembered for chose_file.
  ui::FileDialogConfig ask_for_file(FilePurpose purpose);
  /// Does what the file picked in the dialog is for: open, save, or join the library; says when
  /// the export dialog must open.
  FileChoice chose_file(const std::string& path);
  /// Writes the dance through the same core functions as kinesphere-cli (atomic) and shows how
  /// it went; fails when there is no dance.
  Status export_dance(const ui::ExportSettings& settings);

  /// Once per frame, after the panels: notes what changed, settles an opened session once it
  /// is ready, autosaves when due at time `now`, and returns the window title when it changed.
  std::optional<std::string> end_frame(double now);

  /// What a message in the menu bar is about: a failure goes when its cause succeeds again.
  enum class Cause { other, save, autosave, export_dance };
  /// Shows `message` in the menu bar and prints it on stderr.
  void set_status(const std::string& message, bool failed, Cause cause = Cause::other);
  /// Shows `message` in the menu bar only.
  void show_status(const std::string& message, bool failed, Cause cause = Cause::other);

  /// The project's file (absolute), or empty while unsaved.
  const std::string& path() const { return path_; }
  /// True when the session changed since it was saved or opened.
  bool dirty() const { return tracker_.dirty(); }
  /// Recent projects, newest first.
  const std::vector<std::string>& recent() const { return recent_; }
  /// What a project of the session holds now.
  SessionState session_state() const;
  /// The view as the program shows it this frame, and the export dialog's choices (saved with
  /// the project; neither is a change by itself).
  void set_view(const ProjectView& view, const ProjectExport& exporting) {
    view_ = view;
    exporting_ = exporting;
  }
  /// Once an opened project's session is ready (its dance shown), the view it was saved with,
  /// once; none otherwise.
  std::optional<ProjectView> take_opened_view();
  /// The export choices an opened project was saved with, once; none otherwise.
  std::optional<ProjectExport> take_opened_export();
  /// The message in the menu bar, or empty.
  const std::string& status() const { return status_; }
  /// True when the message in the menu bar reports a failure.
  bool status_failed() const { return status_failed_; }

 private:
  enum class Settle { none, saved, changed };  // how an opened session counts once it is ready

  void reset_session();
  void do_step(DropStep step, const std::string& path);
  bool save_for_step();
  void apply_project(const Project& project, const std::string& path, bool from_autosave);
  void remember_recent(const std::string& path);
  std::string folder() const;
  std::string stem() const;

  LibraryController& library_;
  DanceController& dance_;
  EvaluationController& evaluation_;
  HeatmapController& heatmap_;
  JointFixController& joints_;
  std::string recent_file_;
  bool leave_user_files_;
  Project project_;   // as last opened or saved (kept fields: joint map, labels, ...)
  std::string path_;  // absolute; empty while unsaved
  std::string dance_name_ = kDefaultDanceName;
  std::optional<ProjectMusic> music_;
  int music_generation_ = 0;
  Settle settle_ = Settle::none;
  ChangeTracker tracker_;
  std::vector<std::string> recent_;
  FilePurpose purpose_ = FilePurpose::open_project;
  std::string autosave_offer_;
  std::string status_;  // the last save or export message, in the menu bar
  bool status_failed_ = false;
  Cause status_cause_ = Cause::other;
  double autosave_seconds_ = kAutosaveSeconds;
  DropStep prompt_step_ = DropStep::none;    // waiting for the unsaved-changes prompt
  std::string prompt_path_;                  // the project prompt_step_ opens
  DropStep after_save_as_ = DropStep::none;  // goes on once Save As has saved
  bool quitting_ = false;
  std::string title_;
  ProjectView view_;                            // as shown now
  std::optional<ProjectView> opened_view_;      // the opened project's, until its session settles
  bool view_ready_ = false;                     // settled: take_opened_view hands it over
  ProjectExport exporting_;                     // the export dialog's choices now
  std::optional<ProjectExport> opened_export_;  // the opened project's, until taken
};

}  // namespace ks::desktop
