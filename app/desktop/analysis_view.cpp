#include "app/desktop/analysis_view.h"

#include <cstdio>

namespace ks::desktop {
namespace {

ui::AnalysisStatus status_of(const AnalysisJob& job) {
  switch (job.state()) {
    case AnalysisState::idle:
      return ui::AnalysisStatus::not_started;
    case AnalysisState::running:
      switch (job.step()) {
        case AnalysisStep::checking_cache:
          return ui::AnalysisStatus::checking_cache;
        case AnalysisStep::analysing:
          return ui::AnalysisStatus::analysing;
        case AnalysisStep::saving:
          return ui::AnalysisStatus::saving;
      }
      break;
    case AnalysisState::finished:
      return ui::AnalysisStatus::finished;
    case AnalysisState::failed:
      return ui::AnalysisStatus::failed;
    case AnalysisState::cancelled:
      return ui::AnalysisStatus::cancelled;
  }
  return ui::AnalysisStatus::analysing;
}

}  // namespace

ui::AnalysisView analysis_view(const AnalysisJob& job) {
  ui::AnalysisView view;
  view.status = status_of(job);
  if (job.state() == AnalysisState::running) view.progress = &job.progress();
  view.run_number = job.run_number();
  view.elapsed = job.elapsed_seconds();
  view.result = job.result().get();
  view.from_cache = job.from_cache();
  view.timings = job.timings() ? &*job.timings() : nullptr;
  view.message = job.message();
  view.cache_note = job.cache_note();
  return view;
}

std::string analysis_report(const AnalysisJob& job) {
  if (job.state() == AnalysisState::idle || job.state() == AnalysisState::running) return {};
  std::string report;
  if (!job.cache_note().empty()) report += "kinesphere: " + job.cache_note() + "\n";
  char line[160];
  switch (job.state()) {
    case AnalysisState::finished: {
      const CachedAnalysis& result = *job.result();
      std::snprintf(line, sizeof line, "kinesphere: %s %zu clip%s (%zu candidate transitions)",
                    job.from_cache() ? "loaded the saved analysis of" : "analysed",
                    result.clips.size(), result.clips.size() == 1 ? "" : "s",
                    result.candidates.size());
      report += line;
      if (!job.cache_file().empty()) {
        report += (job.from_cache() ? " from " : " and saved it to ") + job.cache_file();
      }
      report += "\n";
      break;
    }
    case AnalysisState::failed:
      report += "kinesphere: analysis failed: " + job.message() + "\n";
      break;
    case AnalysisState::cancelled:
      std::snprintf(line, sizeof line, "kinesphere: analysis cancelled after %.2f s\n",
                    job.elapsed_seconds());
      report += line;
      break;
    default:
      break;
  }
  return report;
}

}  // namespace ks::desktop
