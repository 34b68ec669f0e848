#include "app/desktop/telemetry.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>

#include "app/desktop/dance_controller.h"

namespace ks::desktop {

double thread_cpu_ms() {
#if defined(CLOCK_THREAD_CPUTIME_ID)
  timespec t{};
  if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t) == 0) return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
#endif
  return std::chrono::duration<double, std::milli>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

void set_sweep_sliders(int step, GraphParams& params) {
  params.t_lma = 0.70 + 0.01 * (step % 21);
  if (step % 4 == 3) params.t_mg = 0.85 + 0.01 * (step / 4 % 11);
}

void Telemetry::record_frame(double ms, bool dance_playing) {
  if (!dance_playing) return;
  if (dance_frames_ == 0) {
    first_dance_frame_ms_ = ms;
  } else {
    frame_ms_sum_ += ms;
    if (ms > frame_ms_max_) {
      frame_ms_max_ = ms;
      slowest_frame_ = dance_frames_;
    }
  }
  ++dance_frames_;
}

void Telemetry::record_sweep(double ms) {
  sweep_ms_.push_back(ms);
}

void Telemetry::sweep_sliders(DanceController& dance) {
  if (!dance.composer().has_graphs()) return;
  set_sweep_sliders(sweeps(), dance.settings().params);
  const int version = dance.composer().dance_version();
  if (last_dance_version_ >= 0 && version != last_dance_version_) ++sweep_dances_;
  last_dance_version_ = version;
  const auto start = std::chrono::steady_clock::now();
  dance.sliders_moved();
  record_sweep(
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
}

void Telemetry::record_sweep_end(double compose_ms) {
  last_compose_ms_ = compose_ms;
}

void Telemetry::record_sweep_frame(double ms) {
  sweep_frame_ms_.push_back(ms);
}

namespace {

// "{"p50": …, "p90": …, "max": …}" of `ms` (nearest-rank percentiles).
std::string percentiles_json(std::vector<double> ms) {
  if (ms.empty()) return "null";
  std::sort(ms.begin(), ms.end());
  char text[128];
  std::snprintf(text, sizeof text, "{\"p50\": %.3f, \"p90\": %.3f, \"max\": %.3f}",
                ms[(ms.size() - 1) / 2], ms[(ms.size() * 9 + 9) / 10 - 1], ms.back());
  return text;
}

}  // namespace

std::string Telemetry::sweep_json() const {
  if (sweep_frame_ms_.empty()) return "";
  return "{\"sweep_frames\": " + std::to_string(sweep_frame_ms_.size()) +
         ", \"ui_thread_ms\": " + percentiles_json(sweep_frame_ms_) +
         ", \"rebuild_ms\": " + percentiles_json(sweep_ms_) +
         ", \"recomposed_dances\": " + std::to_string(sweep_dances_) +
         ", \"last_recompose_ms\": " + std::to_string(last_compose_ms_) + "}\n";
}

std::string Telemetry::report() const {
  std::string text;
  char line[256];
  if (!sweep_ms_.empty()) {
    std::vector<double> ms = sweep_ms_;
    std::sort(ms.begin(), ms.end());
    std::snprintf(line, sizeof line,
                  "kinesphere: slider rebuilds in the frame: median %.2f ms, 90%% %.2f ms, max "
                  "%.2f ms over %zu frames\n",
                  ms[ms.size() / 2], ms[ms.size() * 9 / 10], ms.back(), ms.size());
    text += line;
  }
  if (dance_frames_ < 2) return text;
  std::snprintf(line, sizeof line,
                "kinesphere: UI thread CPU time per frame with the dance: first %.2f ms, then "
                "mean %.2f ms, max %.2f ms (frame %d) over %d frames\n",
                first_dance_frame_ms_, frame_ms_sum_ / (dance_frames_ - 1), frame_ms_max_,
                slowest_frame_, dance_frames_ - 1);
  text += line;
  return text;
}

}  // namespace ks::desktop
