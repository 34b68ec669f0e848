// The similarity map in the desktop program: which clips it starts with, nothing to show
// without an analysis, its pictures drawn again only when the map or its weights change, and a
// map of two analysed clips that becomes ready with the walked graph's marks.

#include "app/desktop/heatmap_controller.h"

#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "core/synthesis/style_guide.h"
#include "tests/app/desktop/controllers_fixture.h"
#include "tests/test_support.h"

using ks::desktop::HeatmapController;

TEST_CASE("the map starts with the first two clips, or the only one twice") {
  HeatmapController heatmap;
  heatmap.pick_first_clips(3);
  CHECK(heatmap.settings().clip_a == 0);
  CHECK(heatmap.settings().clip_b == 1);
  heatmap.pick_first_clips(1);
  CHECK(heatmap.settings().clip_b == 0);
}

TEST_CASE("without an analysis there is nothing to map") {
  HeatmapController heatmap;
  ks::desktop::DanceComposer composer;
  ks::desktop::ClipLibrary library;
  heatmap.start(composer, library, {});
  CHECK(heatmap.job().state() == ks::desktop::HeatmapJobState::idle);
  const std::vector<std::string> names;
  CHECK(heatmap.view(composer, names, {}).status == ks::ui::HeatmapStatus::no_analysis);
}

TEST_CASE("the pictures are drawn again only for another map or other weights") {
  HeatmapController heatmap;
  ks::PairHeatmap a, b;
  CHECK(heatmap.needs_pictures(a));
  heatmap.pictures_drawn(a);
  CHECK_FALSE(heatmap.needs_pictures(a));
  CHECK(heatmap.needs_pictures(b));
  a.weights.w[0] += 1.0;
  CHECK(heatmap.needs_pictures(a));
  heatmap.pictures_drawn(a);
  a.weights.w[3] = 0.0;  // SPACE dropped, as LMA MG* weighs
  CHECK(heatmap.needs_pictures(a));
}

TEST_CASE("a map of two analysed clips becomes ready, with the kept marks of the graph") {
  KS_REQUIRE_CMU();
  ks::test::Controllers c;
  REQUIRE(c.adopt_cmu_pair());
  const ks::StyleWeights weights = ks::guide_weights(c.dance.settings().params);
  c.heatmap.pick_first_clips(static_cast<int>(c.dance.clip_names().size()));
  c.heatmap.start(c.dance.composer(), c.library.library(), weights);
  CHECK(c.heatmap.view(c.dance.composer(), c.dance.clip_names(), weights).status ==
        ks::ui::HeatmapStatus::computing);
  REQUIRE(c.heatmap.job().wait(300.0));
  const ks::ui::HeatmapView view =
      c.heatmap.view(c.dance.composer(), c.dance.clip_names(), weights);
  REQUIRE_MESSAGE(view.status == ks::ui::HeatmapStatus::ready, std::string(view.message));
  REQUIRE(view.heatmap != nullptr);
  CHECK(view.heatmap->clip_a == 0);
  CHECK(view.heatmap->clip_b == 1);
  CHECK(view.kept.size() == view.heatmap->candidates.size());
  CHECK(view.graph_name == "LMA Motion Graph");
}
