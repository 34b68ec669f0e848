#include "app/desktop/library_controller.h"

#include <cstdio>
#include <filesystem>

#include "app/desktop/analysis_view.h"
#include "app/desktop/joint_fix_controller.h"

namespace ks::desktop {

LibraryController::LibraryController(const JointFixController& joints, std::string cache_folder)
    : joints_(joints), cache_folder_(std::move(cache_folder)) {}

int LibraryController::add(const std::vector<std::string>& inputs) {
  bool changed = false;
  for (const std::string& input : inputs) {
    std::error_code ec;
    if (!std::filesystem::exists(input, ec)) continue;
    inputs_.push_back(input);
    changed = true;
  }
  const size_t failed_before = library_.failed().size();
  const int first = library_.add(inputs);
  for (size_t i = failed_before; i < library_.failed().size(); ++i) {
    std::fprintf(stderr, "kinesphere: %s\n", library_.failed()[i].message.c_str());
  }
  if (changed) start_analysis(true);
  return first;
}

std::vector<std::string> LibraryController::take_waiting() {
  std::vector<std::string> taken = std::move(waiting_);
  waiting_.clear();
  return taken;
}

void LibraryController::reset() {
  library_ = ClipLibrary{};
  inputs_.clear();
}

void LibraryController::start_analysis(bool use_cache) {
  AnalysisRequest request;
  request.inputs = inputs_;
  request.cache_folder = cache_folder_;
  request.use_cache = use_cache;
  request.options.load.overrides = joints_.analysis_overrides(library_.clips());
  request.options.mirror = mirror_;
  job_.start(std::move(request));
}

ui::AnalysisView LibraryController::analysis_view() const {
  ui::AnalysisView view = desktop::analysis_view(job_);
  view.mirror = mirror_;
  return view;
}

void LibraryController::stop_analysis() {
  job_.poll();
  if (job_.state() != AnalysisState::running) return;
  job_.cancel();
  while (!job_.wait(1.0)) {
  }
  report_analysis();
}

void LibraryController::report_analysis() {
  if (reported_run_ == job_.run_number() || job_.state() == AnalysisState::running) return;
  reported_run_ = job_.run_number();
  std::fputs(analysis_report(job_).c_str(), stderr);
}

void LibraryController::poll() {
  if (job_.poll()) report_analysis();
}

}  // namespace ks::desktop
