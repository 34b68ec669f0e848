#include "app/desktop/project_session.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "app/desktop/file_paths.h"

namespace ks::desktop {

namespace fs = std::filesystem;

Project project_from_session(const SessionState& state, const Project& base) {
  Project p = base;
  p.library.clear();
  for (const std::string& input : state.library) p.library.push_back(absolute_path(input));
  // The project's own analysis file is kept while it is of the same library (the program's
  // saved analysis lives in a cache folder that may be cleared); a changed library has only the
  // program's.
  if (p.library != base.library || p.mirror != state.mirror || p.analysis.empty())
    p.analysis = absolute_path(state.analysis);
  p.mirror = state.mirror;
  p.graph = state.graph.params;
  p.policy.kind = state.graph.policy;
  p.policy.seed = state.graph.seed;
  p.policy.guide = nullptr;  // a project keeps options, never the guide
  p.blend = state.blend;
  p.label_rule = state.evaluation.label_rule;
  p.evaluation.distances =
      state.evaluation.distances_path.empty() ? "" : absolute_path(state.evaluation.distances_path);
  p.evaluation.runs = state.evaluation.runs;
  p.evaluation.transitions = state.evaluation.transitions;
  p.dance_cuts = state.graph.transitions;
  p.plan = state.plan;
  p.joint_map = state.joint_map;
  p.joint_fixes.clear();
  for (const auto& [file, picks] : state.joint_fixes) p.joint_fixes[absolute_path(file)] = picks;
  p.view = state.view;
  p.exporting = state.exporting;
  p.music = state.music;
  if (state.dance) {
    if (ProjectComposition* entry = p.find(state.dance->name)) {
      *entry = *state.dance;
    } else {
      p.compositions.push_back(*state.dance);
    }
  }
  return p;
}

SessionState session_from_project(const Project& project, const std::string& dance_name) {
  SessionState s;
  s.library = project.library;
  s.analysis = project.analysis;
  s.mirror = project.mirror;
  s.graph.params = project.graph;
  s.graph.policy = project.policy.kind;
  s.graph.seed = project.policy.seed;
  s.blend = project.blend;
  s.plan = project.plan;
  s.music = project.music;
  s.evaluation.label_rule = project.label_rule;
  s.evaluation.distances_path = project.evaluation.distances;
  s.evaluation.runs = project.evaluation.runs;
  s.evaluation.transitions = project.evaluation.transitions;
  s.joint_map = project.joint_map;
  s.joint_fixes = project.joint_fixes;
  s.view = project.view;
  s.exporting = project.exporting;
  const ProjectComposition* entry = project.find(dance_name);
  if (entry == nullptr && !project.compositions.empty()) entry = &project.compositions.front();
  if (entry != nullptr) {
    s.dance = *entry;
    if (project.dance_cuts == 0 && !entry->composition.transitions.empty()) {
      s.graph.transitions =
          std::clamp(static_cast<int>(entry->composition.transitions.size()), 1, 200);
    }
  }
  if (project.dance_cuts > 0) s.graph.transitions = project.dance_cuts;
  return s;
}

std::string autosave_path(const std::string& project_path) {
  if (project_path.empty()) {
    fs::path folder;
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg != '\0') {
      folder = xdg;
    } else if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
      folder = fs::path(home) / ".cache";
    } else {
      return "";
    }
    return (folder / "kinesphere" / "autosave.json").string();
  }
  fs::path p(project_path);
  std::string name = p.filename().string();
  if (p.extension() == ".json") name = p.stem().string();
  return (p.parent_path() / (name + ".autosave.json")).string();
}

bool autosave_is_newer(const std::string& project_path) {
  if (project_path.empty()) return false;
  std::error_code ec;
  const fs::file_time_type autosaved = fs::last_write_time(autosave_path(project_path), ec);
  if (ec) return false;
  const fs::file_time_type saved = fs::last_write_time(project_path, ec);
  return ec || autosaved > saved;
}

void ChangeTracker::observe(const void* composer, int dance_version, const ui::GraphSettings& graph,
                            bool mirror, const ui::EvaluationSettings& evaluation) {
  ui::EvaluationSettings kept = evaluation;
  kept.folded_at_start = false;  // the window's, not the project's
  const bool changed = seen_ && (composer != composer_ || dance_version != dance_version_ ||
                                 graph != graph_ || mirror != mirror_ || kept != evaluation_);
  evaluation_ = kept;
  composer_ = composer;
  dance_version_ = dance_version;
  graph_ = graph;
  mirror_ = mirror;
  seen_ = true;
  if (changed) mark_changed();
}

void ChangeTracker::mark_saved() {
  dirty_ = false;
  autosave_pending_ = false;
}

void ChangeTracker::mark_changed() {
  dirty_ = true;
  autosave_pending_ = true;
}

bool ChangeTracker::autosave_due(double now, double interval) const {
  return autosave_pending_ && now - last_autosave_ >= interval;
}

void ChangeTracker::mark_autosaved(double now) {
  autosave_pending_ = false;
  last_autosave_ = now;
}

void ChangeTracker::mark_autosave_failed(double now) {
  autosave_pending_ = true;
  last_autosave_ = now;
}

std::string window_title(const std::string& project_path, bool dirty) {
  std::string name = "untitled";
  if (!project_path.empty()) {
    const fs::path p(project_path);
    name = p.extension() == ".json" ? p.stem().string() : p.filename().string();
  }
  return "Kinesphere - " + name + (dirty ? " *" : "");
}

}  // namespace ks::desktop
