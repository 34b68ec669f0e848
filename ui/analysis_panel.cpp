#include "ui/analysis_panel.h"

#include <cfloat>
#include <cinttypes>
#include <cstdio>
#include <string>

#include <imgui.h>

#include "ui/panel_placement.h"
#include "ui/widgets.h"

namespace ks::ui {
namespace {

const ImVec4 kNoteColour(0.95f, 0.78f, 0.35f, 1.0f);
constexpr double kFramesPerSecond = 30.0;  // every analysed clip plays at 30 fps

struct StageText {
  const char* name;
  const char* tooltip;
};

const std::array<StageText, 3> kStages{{
    {"Load", "Reading every clip and working out where each part of the body is in every frame."},
    {"Posture",
     "Comparing the body's poses across all clips to find moments that look alike: places "
     "where the dance can cut from one clip to another without a jump."},
    {"Style",
     "Measuring how each movement is performed (its effort, shape and use of space, after "
     "Laban), so that a cut can also keep the character of the movement."},
}};

// 1234567 as "1,234,567" (counts are never negative).
std::string grouped(int64_t value) {
  const std::string digits = std::to_string(value);
  std::string text;
  for (size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0 && digits[i - 1] != '-') text += ',';
    text += digits[i];
  }
  return text;
}

std::string duration_text(double seconds) {
  char text[32];
  if (seconds < 60.0) {
    std::snprintf(text, sizeof text, seconds < 10.0 ? "%.2f s" : "%.1f s", seconds);
  } else {
    const int whole = static_cast<int>(seconds + 0.5);
    std::snprintf(text, sizeof text, "%d min %02d s", whole / 60, whole % 60);
  }
  return text;
}

const char* status_text(const AnalysisView& view) {
  switch (view.status) {
    case AnalysisStatus::not_started:
      return "Not analysed yet.";
    case AnalysisStatus::checking_cache:
      return "Looking for a saved analysis...";
    case AnalysisStatus::analysing:
      return "Analysing the library...";
    case AnalysisStatus::saving:
      return "Saving the analysis for next time...";
    case AnalysisStatus::finished:
      return view.from_cache ? "Ready (loaded the saved analysis)." : "Ready.";
    case AnalysisStatus::failed:
      return "The analysis failed.";
    case AnalysisStatus::cancelled:
      return "Stopped before the end.";
  }
  return "";
}

bool is_running(AnalysisStatus status) {
  return status == AnalysisStatus::checking_cache || status == AnalysisStatus::analysing ||
         status == AnalysisStatus::saving;
}

AnalysisAction buttons(const AnalysisView& view) {
  AnalysisAction action = AnalysisAction::none;
  const bool running = is_running(view.status);
  ImGui::BeginDisabled(running);
  if (ImGui::Button("Run")) action = AnalysisAction::run;
  ImGui::EndDisabled();
  hover_tip(
      "Study the library again from its files: find every moment where one movement can flow "
      "into another, and how each movement is performed. You can keep working meanwhile.");
  ImGui::SameLine();
  ImGui::BeginDisabled(!running);
  if (ImGui::Button("Cancel")) action = AnalysisAction::cancel;
  ImGui::EndDisabled();
  hover_tip(
      "Stop the study now. Your clips stay in the library, and you can run it again at any "
      "time.");
  ImGui::SameLine();
  ImGui::TextUnformatted(status_text(view));
  return action;
}

// The analysis options: whether mirrored copies join the library.
AnalysisAction options(const AnalysisView& view) {
  bool mirror = view.mirror;
  const bool toggled = ImGui::Checkbox("Mirrored copies", &mirror);
  hover_tip(
      "Add a mirrored copy of every clip, danced to the other side (left and right swapped). "
      "Choreographers perform phrases to both sides, and it doubles the material a dance is made "
      "from. The library is studied again, or its saved study with this choice loaded.");
  return toggled ? AnalysisAction::toggle_mirror : AnalysisAction::none;
}

// One progress bar per stage: while running from the live counters, once finished full, with
// the time each stage took.
void stage_bars(const AnalysisView& view, const std::array<StageTimer, 3>& timers, double now) {
  const std::array<const StageProgress*, 3> counters =
      view.progress
          ? std::array<const StageProgress*, 3>{&view.progress->load, &view.progress->posture,
                                                &view.progress->lma}
          : std::array<const StageProgress*, 3>{nullptr, nullptr, nullptr};
  const double finished_seconds[3] = {view.timings ? view.timings->load : 0.0,
                                      view.timings ? view.timings->posture : 0.0,
                                      view.timings ? view.timings->lma : 0.0};
  const float label_width = ImGui::CalcTextSize("Posture ").x + ImGui::GetStyle().ItemSpacing.x;
  for (size_t i = 0; i < kStages.size(); ++i) {
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted(kStages[i].name);
    hover_tip(kStages[i].tooltip);
    ImGui::SameLine(label_width);
    float fraction = 0.0f;
    std::string overlay;
    if (view.status == AnalysisStatus::finished) {
      fraction = 1.0f;
      overlay = view.timings ? "took " + duration_text(finished_seconds[i]) : "saved";
    } else if (counters[i] != nullptr && timers[i].started()) {
      fraction = static_cast<float>(counters[i]->fraction());
      char percent[16];
      std::snprintf(percent, sizeof percent, "%.0f%%, ", 100.0 * fraction);
      overlay = percent + duration_text(timers[i].elapsed(now));
      if (timers[i].finished()) {
        overlay = "took " + duration_text(timers[i].elapsed(now));
      } else if (const auto left = timers[i].remaining(now)) {
        overlay += ", about " + duration_text(*left) + " left";
      }
    } else {
      overlay = is_running(view.status) ? "waiting" : "";
    }
    ImGui::ProgressBar(fraction, ImVec2(-FLT_MIN, 0.0f), overlay.c_str());
    hover_tip(kStages[i].tooltip);
  }
}

void summary(const CachedAnalysis& result, const AnalysisTimings* timings) {
  int64_t frames = 0;
  int mirrored = 0;
  for (const LibraryClip& clip : result.clips) {
    frames += clip.frames;
    mirrored += clip.mirror;
  }
  const std::string copies =
      mirrored > 0 ? ", " + std::to_string(mirrored) + " of them mirrored copies" : "";
  ImGui::TextWrapped("%d clip%s%s, %s frame%s (%s)", static_cast<int>(result.clips.size()),
                     result.clips.size() == 1 ? "" : "s", copies.c_str(), grouped(frames).c_str(),
                     frames == 1 ? "" : "s",
                     duration_text(static_cast<double>(frames) / kFramesPerSecond).c_str());
  hover_tip("The clips the analysis used; a dance is made from these.");
  ImGui::Text("%s candidate transitions",
              grouped(static_cast<int64_t>(result.candidates.size())).c_str());
  hover_tip(
      "Moments where one movement can flow into another without a visible jump. The graph "
      "keeps the ones that pass its thresholds, and the dance is stitched together from them.");
  if (timings != nullptr) {
    ImGui::Text("Analysis took %s in all", duration_text(timings->total).c_str());
    hover_tip(
        "How long this analysis took. It is saved, so next time this library opens without "
        "waiting.");
    const std::string isa(isa_name(timings->posture_isa));
    ImGui::TextDisabled("Posture kernels: %s", isa.c_str());
    hover_tip(
        "Which of the processor's instruction sets the posture comparison used: the fastest "
        "this computer has (avx512, then avx2, then baseline), unless KS_ISA names another.");
  } else {
    ImGui::TextUnformatted("Loaded the saved analysis");
    hover_tip(
        "This library was analysed before and its clips and settings have not changed since, "
        "so the saved analysis was used. Press Run to analyse it again anyway.");
  }
}

void warning_list(const std::vector<std::string>& warnings) {
  ImGui::TextColored(kNoteColour, "%d note%s about files", static_cast<int>(warnings.size()),
                     warnings.size() == 1 ? "" : "s");
  hover_tip(
      "Files marked \"skipped\" are left out of the analysis (they could not be read, or are "
      "shorter than about a second); the dance is made from the other clips.");
  if (!ImGui::BeginChild("analysis notes", ImVec2(0.0f, 0.0f), true)) {
    ImGui::EndChild();
    return;
  }
  ImGui::PushTextWrapPos(0.0f);
  for (const std::string& warning : warnings) ImGui::TextUnformatted(warning.c_str());
  ImGui::PopTextWrapPos();
  ImGui::EndChild();
}

}  // namespace

void AnalysisPanel::watch(const AnalysisView& view, double now) {
  if (view.run_number != run_number_) {
    run_number_ = view.run_number;
    for (StageTimer& timer : timers_) timer.reset();
  }
  if (view.progress == nullptr) return;
  const std::array<const StageProgress*, 3> counters{&view.progress->load, &view.progress->posture,
                                                     &view.progress->lma};
  for (size_t i = 0; i < timers_.size(); ++i) {
    timers_[i].observe(counters[i]->done.load(std::memory_order_relaxed),
                       counters[i]->total.load(std::memory_order_acquire), now);
  }
}

AnalysisAction AnalysisPanel::draw(const AnalysisView& view, const Rect& rect, bool relayout,
                                   double now) {
  watch(view, now);
  place_next_panel(rect, relayout);
  AnalysisAction action = AnalysisAction::none;
  if (ImGui::Begin("Analysis")) {
    action = buttons(view);
    if (const AnalysisAction asked = options(view); asked != AnalysisAction::none) action = asked;
    if (is_running(view.status) || view.status == AnalysisStatus::finished) {
      stage_bars(view, timers_, now);
    }
    if (is_running(view.status)) {
      ImGui::Text("Running for %s", duration_text(view.elapsed).c_str());
    }
    if (view.status == AnalysisStatus::finished && view.result != nullptr) {
      ImGui::Separator();
      summary(*view.result, view.timings);
    }
    if (view.status == AnalysisStatus::failed) {
      wrapped_text(kErrorColour, view.message);
    }
    if (!view.cache_note.empty()) {
      wrapped_text(kNoteColour, view.cache_note);
    }
    if (view.result != nullptr && !view.result->warnings.empty()) {
      warning_list(view.result->warnings);
    }
  }
  ImGui::End();
  return action;
}

}  // namespace ks::ui
