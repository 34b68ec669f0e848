#include "core/eval/plan_adherence.h"

#include <algorithm>
#include <limits>
#include <vector>

namespace ks {
namespace {

// Label index of `clip`, or −1 when it has none.
int32_t label_of(std::span<const int32_t> clip_label, int32_t clip) {
  return clip >= 0 && static_cast<size_t>(clip) < clip_label.size() ? clip_label[clip] : -1;
}

// A target's stretch of dance frames, [begin, end), and the label it carries (−1: none).
struct Stretch {
  int64_t begin = 0;
  int64_t end = 0;
  int32_t label = -1;
};

std::vector<Stretch> stretches(std::span<const StyleTarget> schedule, int32_t start_label,
                               std::span<const int32_t> clip_label) {
  constexpr int64_t kForever = std::numeric_limits<int64_t>::max();
  if (schedule.empty()) return {{0, kForever, start_label}};
  std::vector<Stretch> out;
  int64_t begin = 0;
  for (const StyleTarget& t : schedule) {
    const int32_t label = t.own ? start_label : label_of(clip_label, t.clip);
    out.push_back({begin, begin + t.frames, label});
    begin += t.frames;
  }
  out.back().end = kForever;  // the last target holds on
  return out;
}

}  // namespace

PlanAdherence score_plan_adherence(const Composition& composition,
                                   std::span<const StyleTarget> schedule,
                                   std::span<const int32_t> clip_label) {
  PlanAdherence a;
  if (composition.segments.empty()) return a;
  const int32_t start_label = label_of(clip_label, composition.segments.front().clip);
  const std::vector<Stretch> targets = stretches(schedule, start_label, clip_label);
  for (const CompositionSegment& seg : composition.segments) {
    const int64_t begin = a.frames, end = a.frames + seg.length();
    const int32_t label = label_of(clip_label, seg.clip);
    for (const Stretch& t : targets) {
      const int64_t overlap = std::min(end, t.end) - std::max(begin, t.begin);
      if (overlap <= 0 || t.label < 0) continue;
      a.scored += overlap;
      if (label == t.label) a.on_label += overlap;
    }
    a.frames = end;
  }
  return a;
}

std::optional<double> mean_plan_adherence(std::span<const PlanAdherence> runs) {
  double sum = 0.0;
  int scored = 0;
  for (const PlanAdherence& r : runs) {
    if (r.scored == 0) continue;
    sum += r.share();
    ++scored;
  }
  if (scored == 0) return std::nullopt;
  return sum / scored;
}

std::optional<double> targets_on_time(std::span<const PolicyStats> runs) {
  int64_t targets = 0, on_time = 0;
  for (const PolicyStats& s : runs) {
    for (const TargetReach& t : s.targets) {
      ++targets;
      on_time += t.on_time() ? 1 : 0;
    }
  }
  if (targets == 0) return std::nullopt;
  return static_cast<double>(on_time) / static_cast<double>(targets);
}

}  // namespace ks
