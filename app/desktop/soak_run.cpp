#include "app/desktop/soak_run.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/base/atomic_file.h"
#include "core/base/quantile.h"

namespace ks::desktop {
namespace {

// "+3.2 %" of `end` against `start`.
std::string growth(double start, double end) {
  char text[32];
  std::snprintf(text, sizeof text, "%+.1f %%", start > 0.0 ? 100.0 * (end - start) / start : 0.0);
  return text;
}

}  // namespace

int64_t resident_kb() {
  std::ifstream statm("/proc/self/statm");
  int64_t size = 0, resident = 0;
  if (!(statm >> size >> resident)) return -1;
  return resident * (::sysconf(_SC_PAGESIZE) / 1024);
}

int open_descriptors() {
  std::error_code error;
  std::filesystem::directory_iterator it("/proc/self/fd", error);
  if (error) return -1;
  int count = 0;
  for (; it != std::filesystem::directory_iterator(); it.increment(error)) {
    if (error) return -1;
    ++count;
  }
  return count - 1;  // the iterator's own descriptor on /proc/self/fd
}

bool SoakRun::Periodic::due(double now) {
  const auto reached = static_cast<int64_t>(std::floor(now / period));
  if (reached <= done) return false;
  done = reached;
  return true;
}

SoakRun::SoakRun(double seconds, SoakSchedule schedule)
    : seconds_(seconds),
      compose_{schedule.compose},
      save_{schedule.save},
      reopen_{schedule.reopen},
      export_{schedule.export_glb},
      sample_{schedule.sample} {}

SoakSteps SoakRun::due(double now) {
  SoakSteps steps;
  steps.compose = compose_.due(now);
  steps.save = save_.due(now);
  steps.reopen = reopen_.due(now);
  steps.export_glb = export_.due(now);
  steps.sample = sample_.due(now);
  return steps;
}

void SoakRun::record_frame(double ms, int gl_errors) {
  frame_ms_.push_back(ms);
  gl_errors_ += gl_errors;
}

void SoakRun::record_step(const char* step, const Status& outcome, double now) {
  ++done_[step];
  if (outcome) return;
  char at[32];
  std::snprintf(at, sizeof at, " at %.1f s: ", now);
  failures_.push_back(std::string(step) + at + outcome.error().message);
}

void SoakRun::record_sample(double now) {
  samples_.push_back({now, resident_kb(), open_descriptors()});
}

std::string SoakRun::report() const {
  std::ostringstream out;
  out << "soak: " << frame_ms_.size() << " frames over " << seconds_ << " s";
  if (!frame_ms_.empty()) {
    out << ", frame time p50 " << quantile(frame_ms_, 0.5) << " ms, p99 "
        << quantile(frame_ms_, 0.99) << " ms";
  }
  out << "\nsoak: " << gl_errors_ << " GL errors; steps done:";
  for (const auto& [step, count] : done_) out << " " << step << " " << count;
  out << "; " << failures_.size() << " failed\n";
  for (const std::string& failure : failures_) out << "soak: failed: " << failure << "\n";
  // After the first minute, when the library is loaded and every step has run once or more.
  auto after_first_minute = std::find_if(samples_.begin(), samples_.end(),
                                         [](const SoakSample& s) { return s.seconds >= 60.0; });
  if (after_first_minute == samples_.end()) return out.str();
  int64_t peak_kb = 0;
  int peak_fds = 0;
  for (auto s = after_first_minute; s != samples_.end(); ++s) {
    peak_kb = std::max(peak_kb, s->resident_kb);
    peak_fds = std::max(peak_fds, s->descriptors);
  }
  const SoakSample& start = *after_first_minute;
  const SoakSample& end = samples_.back();
  const bool memory_ok = peak_kb <= start.resident_kb * 1.05;
  const bool fds_ok = peak_fds <= start.descriptors;
  out << "soak: resident memory " << start.resident_kb / 1024 << " MB at " << start.seconds
      << " s, " << end.resident_kb / 1024 << " MB at the end, peak " << peak_kb / 1024 << " MB ("
      << growth(start.resident_kb, peak_kb)
      << ", target <= +5 %: " << (memory_ok ? "met" : "NOT met") << ")\n";
  out << "soak: descriptors " << start.descriptors << " at " << start.seconds << " s, "
      << end.descriptors << " at the end, peak " << peak_fds
      << " (target: no growth: " << (fds_ok ? "met" : "NOT met") << ")\n";
  return out.str();
}

Status SoakRun::write_samples(const std::string& path) const {
  std::ostringstream csv;
  csv << "seconds,resident_kb,descriptors\n";
  for (const SoakSample& s : samples_) {
    csv << s.seconds << "," << s.resident_kb << "," << s.descriptors << "\n";
  }
  return write_file_atomically(path, csv.str());
}

}  // namespace ks::desktop
