#include "app/desktop/session_dump.h"

#include <nlohmann/json.hpp>

#include "core/base/atomic_file.h"
#include "core/io/plan_file.h"

namespace ks::desktop {
namespace {

// The dancer's plan as the plan file writes it, or null.
nlohmann::ordered_json plan_json(const std::optional<PlanSpec>& plan) {
  if (!plan) return nullptr;
  Result<std::string> text = encode_plan(*plan);
  if (!text) return nullptr;  // a plan in use was validated when it was taken
  return nlohmann::ordered_json::parse(*text);
}

// A dancer's segments by clip name.
nlohmann::ordered_json segments_json(const Composition& c, std::span<const std::string> names) {
  nlohmann::ordered_json segments = nlohmann::ordered_json::array();
  for (const CompositionSegment& seg : c.segments) {
    const bool named = seg.clip >= 0 && static_cast<size_t>(seg.clip) < names.size();
    segments.push_back({{"clip", named ? names[static_cast<size_t>(seg.clip)] : std::string()},
                        {"first", seg.first},
                        {"last", seg.last}});
  }
  return segments;
}

nlohmann::ordered_json compared_dancers(const CompareSession& compare,
                                        std::span<const std::string> names) {
  nlohmann::ordered_json dancers = nlohmann::ordered_json::array();
  for (const CompareDancer& d : compare.dancers()) {
    dancers.push_back({{"method", graph_method_name(d.spec.method)},
                       {"policy", policy_name(d.policy)},
                       {"seed", d.spec.seed},
                       {"plan", plan_json(d.spec.plan)},
                       {"plan_followed", d.spec.plan.has_value()},
                       {"blend", d.blend},
                       {"frames", d.composition.frame_count()},
                       {"segments", segments_json(d.composition, names)}});
  }
  return dancers;
}

}  // namespace

std::string session_json(const DanceController& dance, const CompareSession* compare) {
  const ui::GraphSettings& s = dance.settings();
  const DanceComposer& composer = dance.composer();
  const Composition& c = composer.composition();
  const auto names = dance.clip_names();
  nlohmann::ordered_json segments = segments_json(c, names);
  nlohmann::ordered_json dancer = {{"method", graph_method_name(s.params.method)},
                                   {"policy", policy_name(s.policy)},
                                   {"seed", s.seed},
                                   {"plan", plan_json(dance.plan())},
                                   {"plan_followed", dance.plan_followed()},
                                   {"blend", dance.blend().window},
                                   {"frames", c.frame_count()},
                                   {"segments", std::move(segments)}};
  const StyleWeights& w = s.params.weights;
  const nlohmann::ordered_json sliders = {{"t_mg", s.params.t_mg}, {"t_lma", s.params.t_lma},
                                          {"body", w.w[0]},        {"effort", w.w[1]},
                                          {"shape", w.w[2]},       {"space", w.w[3]},
                                          {"cuts", s.transitions}};
  const bool two = compare != nullptr && compare->ready();
  const nlohmann::ordered_json j = {{"dancers", two ? compared_dancers(*compare, names)
                                                    : nlohmann::ordered_json::array({dancer})},
                                    {"sliders", sliders}};
  return j.dump(1) + "\n";
}

Status write_session(const DanceController& dance, const std::string& path,
                     const CompareSession* compare) {
  return write_file_atomically(path, session_json(dance, compare));
}

}  // namespace ks::desktop
