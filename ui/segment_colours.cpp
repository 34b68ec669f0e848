#include "ui/segment_colours.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

namespace ks::ui {
namespace {

// The skeleton's bone colour has a hue of about 26°; segments stay out of this band.
constexpr float kBoneHueLow = 8.0f, kBoneHueHigh = 50.0f;

SegmentColour from_hsv(float h, float s, float v) {
  const float c = v * s;
  const float hp = h / 60.0f;
  const float x = c * (1.0f - std::abs(std::fmod(hp, 2.0f) - 1.0f));
  float r = 0.0f, g = 0.0f, b = 0.0f;
  if (hp < 1.0f) {
    r = c, g = x;
  } else if (hp < 2.0f) {
    r = x, g = c;
  } else if (hp < 3.0f) {
    g = c, b = x;
  } else if (hp < 4.0f) {
    g = x, b = c;
  } else if (hp < 5.0f) {
    r = x, b = c;
  } else {
    r = c, b = x;
  }
  const float m = v - c;
  return {r + m, g + m, b + m};
}

}  // namespace

std::string clip_label(std::string_view name) {
  std::string label;
  size_t begin = 0;
  while (begin <= name.size()) {
    size_t end = name.find_first_of("_- .", begin);
    if (end == std::string_view::npos) end = name.size();
    const std::string_view word = name.substr(begin, end - begin);
    if (std::any_of(word.begin(), word.end(),
                    [](char ch) { return std::isalpha(static_cast<unsigned char>(ch)) != 0; })) {
      label = std::string(word);
    }
    begin = end + 1;
  }
  return label.empty() ? std::string(name) : label;
}

float label_hue(int32_t label_index) {
  // Golden-angle steps spread any number of labels around the wheel; the bone band is
  // squeezed out by mapping the wheel onto the hues outside it.
  const float t = std::fmod(200.0f + 137.50776f * static_cast<float>(label_index), 360.0f);
  const float free = 360.0f - (kBoneHueHigh - kBoneHueLow);
  const float h = kBoneHueHigh + t / 360.0f * free;
  return std::fmod(h, 360.0f);
}

ClipColours clip_colours(std::span<const std::string> names) {
  ClipColours out;
  std::map<std::string, int32_t> index_of;
  std::vector<int32_t> clips_in_label;
  for (const std::string& name : names) {
    std::string label = clip_label(name);
    auto [it, added] = index_of.emplace(label, static_cast<int32_t>(index_of.size()));
    if (added) clips_in_label.push_back(0);
    const int32_t index = it->second;
    const int32_t nth = clips_in_label[static_cast<size_t>(index)]++;
    // Clips of one label alternate between four brightness/saturation steps.
    const float value = 0.88f - 0.12f * static_cast<float>(nth % 4);
    const float saturation = 0.62f + 0.08f * static_cast<float>((nth / 4) % 3);
    out.labels.push_back(std::move(label));
    out.label_index.push_back(index);
    out.colours.push_back(from_hsv(label_hue(index), saturation, value));
  }
  return out;
}

}  // namespace ks::ui
