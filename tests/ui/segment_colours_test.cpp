// Segment colours: one colour per clip, a hue per label, never the skeleton's orange.

#include "ui/segment_colours.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "render/skeleton_drawer.h"

namespace {

float hue_of(float r, float g, float b) {
  const float hi = std::max({r, g, b}), lo = std::min({r, g, b});
  if (hi == lo) return 0.0f;
  if (hi == r) return 60.0f * std::fmod((g - b) / (hi - lo) + 6.0f, 6.0f);
  if (hi == g) return 60.0f * ((b - r) / (hi - lo) + 2.0f);
  return 60.0f * ((r - g) / (hi - lo) + 4.0f);
}

float hue_distance(float a, float b) {
  const float d = std::abs(a - b);
  return std::min(d, 360.0f - d);
}

}  // namespace

TEST_CASE("labels are the last word of a clip name that is not a number") {
  CHECK(ks::ui::clip_label("dataset-1_bow_angry_001") == "angry");
  CHECK(ks::ui::clip_label("dataset-2_walk_happy") == "happy");
  CHECK(ks::ui::clip_label("Boxing_Toes") == "Toes");
  CHECK(ks::ui::clip_label("01_01") == "01_01");
  CHECK(ks::ui::clip_label("") == "");
  CHECK(ks::ui::clip_label("__") == "__");
}

TEST_CASE("every clip gets its own colour, clips of one label share a hue") {
  const std::vector<std::string> names{
      "d_walk_angry_001", "d_run_angry_001", "d_walk_happy_001", "01_01", "01_03",
      "d_bow_angry_002"};
  const ks::ui::ClipColours c = ks::ui::clip_colours(names);
  REQUIRE(c.colours.size() == names.size());
  CHECK(c.label_index == std::vector<int32_t>{0, 0, 1, 2, 3, 0});
  std::set<std::tuple<float, float, float>> distinct;
  for (const auto& col : c.colours) distinct.insert({col.r, col.g, col.b});
  CHECK(distinct.size() == names.size());
  const float angry = hue_of(c.colours[0].r, c.colours[0].g, c.colours[0].b);
  CHECK(hue_distance(angry, hue_of(c.colours[1].r, c.colours[1].g, c.colours[1].b)) < 1.0f);
  CHECK(hue_distance(angry, hue_of(c.colours[5].r, c.colours[5].g, c.colours[5].b)) < 1.0f);
  CHECK(hue_distance(angry, hue_of(c.colours[2].r, c.colours[2].g, c.colours[2].b)) > 20.0f);
}

TEST_CASE("no label hue comes near the skeleton's orange, and neighbours differ") {
  const glm::vec3 bone = ks::render::SkeletonStyle{}.bone_colour;
  const float bone_hue = hue_of(bone.r, bone.g, bone.b);
  for (int32_t i = 0; i < 500; ++i) {
    CAPTURE(i);
    const float h = ks::ui::label_hue(i);
    CHECK(h >= 0.0f);
    CHECK(h < 360.0f);
    CHECK(hue_distance(h, bone_hue) > 17.0f);
    if (i > 0) CHECK(hue_distance(h, ks::ui::label_hue(i - 1)) > 40.0f);
  }
}
