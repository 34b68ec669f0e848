#include "app/desktop/joint_fix_controller.h"

#include <algorithm>

#include "app/desktop/clip_library.h"

namespace ks::desktop {

void JointFixController::refresh(std::span<const ui::FailedFile> failed) {
  for (size_t i = fixable_.size(); i < failed.size(); ++i) {
    fixable_.push_back(ui::joint_map_fixable(failed[i].path) ? 1 : 0);
  }
}

Status JointFixController::open(const std::string& path) {
  const auto known = fixes_.find(path);
  Result<ui::JointMapFix> fix =
      ui::make_joint_map_fix(path, known != fixes_.end() ? known->second : every_clip_);
  if (!fix) return fix.error();
  fix_ = std::move(fix).value();
  open_ = true;
  return Ok{};
}

void JointFixController::close_if_done() {
  if (!open_) fix_.reset();
}

JointFixOutcome JointFixController::apply(const std::string& path,
                                          const JointMapOverrides& overrides,
                                          ClipLibrary& library) {
  fixes_[path] = overrides;
  LoadOptions load;
  load.overrides = overrides;
  const std::vector<ui::FailedFile>& failed = library.failed();
  const auto it = std::find_if(failed.begin(), failed.end(),
                               [&](const ui::FailedFile& f) { return f.path == path; });
  if (it == failed.end()) return {};
  const size_t k = static_cast<size_t>(it - failed.begin());
  JointFixOutcome outcome;
  outcome.added = library.retry(k, load);
  fixable_.clear();  // indices moved; refresh() reads them again
  if (outcome.added < 0) {
    outcome.problem = library.failed()[k].message;
  } else if (analysis_overrides(library.clips()).joints.empty()) {
    outcome.problem = path +
                      " plays with its joints; the analysis needs one joint map for the whole "
                      "library, and these joints are not in every clip, so it leaves this file out";
  }
  return outcome;
}

JointMapOverrides JointFixController::analysis_overrides(std::span<const LoadedClip> clips) const {
  JointMapOverrides merged = every_clip_;
  for (const auto& [path, fix] : fixes_) {
    for (const auto& [role, name] : fix.joints) {
      const auto [at, inserted] = merged.joints.emplace(role, name);
      if (!inserted && at->second != name) return {};
    }
  }
  for (const LoadedClip& clip : clips) {
    for (const auto& [role, name] : merged.joints) {
      if (clip.clip.skeleton.find(name) < 0) return {};
    }
  }
  return merged;
}

void JointFixController::restore(JointMapOverrides every_clip,
                                 std::map<std::string, JointMapOverrides> fixes) {
  every_clip_ = std::move(every_clip);
  fixes_ = std::move(fixes);
  fix_.reset();
  open_ = false;
  fixable_.clear();
}

std::vector<int> JointFixController::retry_fixed(ClipLibrary& library) {
  std::vector<int> added;
  for (size_t k = 0; k < library.failed().size();) {
    const auto known = fixes_.find(library.failed()[k].path);
    if (known == fixes_.end() && every_clip_.joints.empty()) {
      ++k;
      continue;
    }
    LoadOptions load;
    load.overrides = known != fixes_.end() ? known->second : every_clip_;
    const int clip = library.retry(k, load);
    if (clip < 0) {
      ++k;  // still failing: it stays in the list, with the new message
    } else {
      added.push_back(clip);  // it left the list: the next file is at k now
    }
  }
  if (!added.empty()) fixable_.clear();  // indices moved; refresh() reads them again
  return added;
}

}  // namespace ks::desktop
