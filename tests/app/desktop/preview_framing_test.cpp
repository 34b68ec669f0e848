// Issue 14, point 15: a clip or a transition preview that starts in the viewport re-frames the
// figure. The controllers ask the viewport to show the clip from its start (which frames it);
// the box the program frames (FigurePlacement::framing_box) with the program's camera puts
// every joint of the figure's first second inside the viewport of the default layout, at the
// default and the minimum window size, its bounding box a good part of the view; and "Frame the
// dancer" brings the figure back after the camera was zoomed far out and turned.

#include "app/desktop/figure_placement.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

#include "render/camera.h"
#include "tests/app/desktop/controllers_fixture.h"
#include "tests/test_support.h"
#include "ui/panel_layout.h"

using ks::desktop::FigurePlacement;
using ks::render::OrbitCamera;

namespace {

// Width over height of the 3D view in the default layout of a window of this size (a 20-pixel
// menu bar along the top).
float viewport_aspect(float width, float height) {
  const ks::ui::Rect v = ks::ui::default_layout(width, height, 1.0f, 20.0f).viewport;
  REQUIRE(v.height > 0.0f);
  return v.width / v.height;
}

// Where the figure's joints (from the anchor on) fall over `frames` frames from `first`, in
// normalised device coordinates: the largest |x| or |y|, and the share of the view the
// figure's projected bounding box over those frames spans (the larger of its width's and its
// height's share).
struct Projected {
  float largest = 0.0f;
  float share = 0.0f;
};

Projected project_figure(const FigurePlacement& figure, const OrbitCamera& camera, float aspect,
                         int first, int frames) {
  const glm::mat4 vp = camera.matrices(aspect).view_projection;
  Projected out;
  const int joints = figure.joint_count();
  glm::vec2 low(INFINITY), high(-INFINITY);
  for (int f = first; f < std::min(first + frames, figure.frame_count()); ++f) {
    for (int j = figure.anchor(); j < joints; ++j) {
      const glm::vec3& p = figure.positions()[static_cast<size_t>(f * joints + j)];
      const glm::vec4 c = vp * glm::vec4(p, 1.0f);
      REQUIRE(c.w > 0.0f);  // in front of the eye
      const glm::vec2 ndc(c.x / c.w, c.y / c.w);
      out.largest = std::max({out.largest, std::abs(ndc.x), std::abs(ndc.y)});
      low = glm::min(low, ndc);
      high = glm::max(high, ndc);
    }
  }
  out.share = std::max(high.x - low.x, high.y - low.y) / 2.0f;
  return out;
}

// Frames the figure's first second as the program does when a clip starts, and checks that it
// is inside the view and that its bounding box spans at least a third of the view, in both
// window sizes.
void check_framed(const ks::Clip& clip) {
  const FigurePlacement figure(clip);
  glm::vec3 lo, hi;
  REQUIRE(figure.framing_box(0, 30, lo, hi));
  for (const float aspect : {viewport_aspect(1280, 720), viewport_aspect(1000, 600)}) {
    CAPTURE(aspect);
    OrbitCamera camera;
    camera.zoom(20.0f);  // wherever the user left the camera
    camera.orbit(1.0f, 0.3f);
    camera.frame(lo, hi, aspect);
    const Projected p = project_figure(figure, camera, aspect, 0, 30);
    CHECK(p.largest <= 1.0f);
    // The framed envelope spans the whole clip's reach and jumps, so the figure of one second
    // is a part of it; a third of the view or more is clearly seen, not a speck.
    CHECK(p.share >= 0.33f);
  }
}

}  // namespace

TEST_CASE("a library clip and a transition preview start framed: the figure fills the view") {
  KS_REQUIRE_CMU();
  ks::test::Controllers c;
  REQUIRE(c.adopt_cmu_pair());
  // A library clip picked in the library panel starts from its beginning, framed.
  c.dance.select(1);
  REQUIRE_FALSE(c.viewport.from_starts.empty());
  CHECK(c.viewport.from_starts.back());
  check_framed(*c.dance.shown_clip());

  // A transition of the similarity map: the first cut of the first dance, as its marker asks.
  const ks::Composition& dance = c.dance.composer().composition();
  REQUIRE_FALSE(dance.transitions.empty());
  const ks::CompositionTransition& t = dance.transitions.front();
  ks::ui::HeatmapAction asked;
  asked.preview = true;
  asked.clip_a = t.src_clip;
  asked.clip_b = t.dst_clip;
  asked.candidate.row = static_cast<int32_t>(t.candidate_row);
  asked.candidate.frame_a = t.src_frame;
  asked.candidate.frame_b = t.dst_frame;
  asked.candidate.posture = static_cast<float>(t.score);
  const size_t shown_before = c.viewport.shown.size();
  REQUIRE(c.dance.preview_transition(asked).ok());
  REQUIRE(c.viewport.shown.size() == shown_before + 1);
  CHECK(c.viewport.shown.back() == "transition preview");
  CHECK(c.viewport.from_starts.back());  // so the window frames it anew
  const ks::Clip* preview = c.dance.shown_clip();
  REQUIRE(preview != nullptr);
  CHECK(preview->frame_count > 60);  // two seconds of clip A, then clip B
  check_framed(*preview);
  c.library.stop_analysis();
}

TEST_CASE("frame the dancer at the playhead brings the figure back after zoom and orbit") {
  KS_REQUIRE_CMU();
  ks::test::Controllers c;
  c.dance.add_clips({ks::test::cmu_bvh("01_01.bvh")});
  const FigurePlacement figure(*c.dance.shown_clip());
  const int playhead = figure.frame_count() / 2;
  const float aspect = viewport_aspect(1280, 720);
  OrbitCamera camera;
  camera.zoom(50.0f);  // so far out that the figure is a speck
  camera.orbit(2.0f, 0.6f);
  CHECK(project_figure(figure, camera, aspect, playhead, 1).share < 0.1f);
  glm::vec3 lo, hi;
  REQUIRE(figure.framing_box(playhead, 1, lo, hi));  // View > Frame the dancer
  camera.frame(lo, hi, aspect);
  const Projected p = project_figure(figure, camera, aspect, playhead, 1);
  CHECK(p.largest <= 1.0f);
  CHECK(p.share >= 0.33f);
  CHECK(camera.eye().y >= OrbitCamera::kFloorClearance - 1e-6f);  // never under the floor
  c.library.stop_analysis();
}
