#include "app/desktop/dance_recipes.h"

#include <cstdio>

#include "core/synthesis/policy.h"

namespace ks::desktop {
namespace {

std::string cuts_text(size_t cuts) {
  return std::to_string(cuts) + (cuts == 1 ? " cut" : " cuts");
}

// "Posture 0.900" for a slider value.
std::string slider_text(const char* name, double value) {
  char text[48];
  std::snprintf(text, sizeof text, "%s %.3f", name, value);
  return text;
}

// The settings of `made` that differ from `now`, in the panel's order.
std::vector<std::string> differences(const ui::GraphSettings& made, const ui::GraphSettings& now) {
  std::vector<std::string> out;
  const GraphParams& a = made.params;
  const GraphParams& b = now.params;
  if (a.t_mg != b.t_mg) out.push_back(slider_text("Posture", a.t_mg));
  if (a.posture_norm != b.posture_norm) {
    out.push_back(std::string("posture scale ") + posture_normalisation_name(a.posture_norm));
  }
  if (a.t_lma != b.t_lma) out.push_back(slider_text("Style", a.t_lma));
  const char* const names[] = {"Body", "Effort", "Shape", "Space"};
  for (size_t k = 0; k < a.weights.w.size(); ++k) {
    if (a.weights.w[k] != b.weights.w[k]) out.push_back(slider_text(names[k], a.weights.w[k]));
  }
  if (a.method != b.method) out.push_back(std::string("graph ") + graph_method_name(a.method));
  if (made.policy != now.policy) out.push_back(std::string("rule ") + policy_name(made.policy));
  if (made.seed != now.seed) out.push_back("seed " + std::to_string(made.seed));
  return out;
}

}  // namespace

void DanceRecipes::remember(const Composition& dance, const ui::GraphSettings& settings) {
  if (dance.empty()) return;
  made_.emplace_back(dance, settings);
  if (made_.size() > limit_) made_.erase(made_.begin());
}

const ui::GraphSettings* DanceRecipes::find(const Composition& dance) const {
  for (auto it = made_.rbegin(); it != made_.rend(); ++it) {
    if (it->first == dance) return &it->second;
  }
  return nullptr;
}

std::string made_with_text(const Composition& dance, const ui::GraphSettings* made_with,
                           const ui::GraphSettings& now) {
  if (dance.empty()) return "";
  std::vector<std::string> parts;
  const size_t cuts = dance.transitions.size();
  if (static_cast<int>(cuts) != now.transitions) parts.push_back(cuts_text(cuts));
  if (made_with != nullptr) {
    for (std::string& d : differences(*made_with, now)) parts.push_back(std::move(d));
  }
  if (parts.empty()) return "";
  std::string text = made_with != nullptr ? "The dance on the timeline was made with "
                                          : "The dance on the timeline has ";
  for (size_t k = 0; k < parts.size(); ++k) {
    if (k > 0) text += k + 1 == parts.size() ? " and " : ", ";
    text += parts[k];
  }
  return text + ". Generate uses the settings above.";
}

}  // namespace ks::desktop
