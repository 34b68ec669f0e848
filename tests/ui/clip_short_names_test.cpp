// Tests of ui/clip_short_names: the prefix every clip name shares is dropped at a word boundary,
// on names worked out by hand.

#include "ui/clip_short_names.h"

#include <doctest/doctest.h>

#include <string>
#include <vector>

TEST_CASE("the timeline drops the prefix all Bandai clip names share, at a separator") {
  const std::vector<std::string> names = {"dataset-1_bow_active_001", "dataset-1_bow_angry_001",
                                          "dataset-1_walk_giant_002"};
  CHECK(ks::ui::common_name_prefix(names) == 10);  // "dataset-1_"
  CHECK(ks::ui::distinguishing_names(names) ==
        std::vector<std::string>{"bow_active_001", "bow_angry_001", "walk_giant_002"});
}

TEST_CASE("a shared prefix ending inside a word is cut back to the word's start") {
  // "dataset-1_bow_a" is shared; the part after the last separator ("a") stays.
  const std::vector<std::string> names = {"dataset-1_bow_active_001", "dataset-1_bow_angry_001"};
  CHECK(ks::ui::common_name_prefix(names) == 14);  // "dataset-1_bow_"
  CHECK(ks::ui::distinguishing_names(names) == std::vector<std::string>{"active_001", "angry_001"});
  // CMU's "01_01" and "01_03" share "01_0": cut back to "01_".
  const std::vector<std::string> cmu = {"01_01", "01_03"};
  CHECK(ks::ui::distinguishing_names(cmu) == std::vector<std::string>{"01", "03"});
}

TEST_CASE("names without a shared word, a single name and a name that is all prefix stay whole") {
  const std::vector<std::string> apart = {"walk", "wave"};
  CHECK(ks::ui::common_name_prefix(apart) == 0);
  CHECK(ks::ui::distinguishing_names(apart) == apart);
  const std::vector<std::string> one = {"dataset-1_bow_active_001"};
  CHECK(ks::ui::distinguishing_names(one) == one);
  // "take_" is shared; "take_" itself would be left empty, so it keeps its name.
  const std::vector<std::string> all = {"take_", "take_2"};
  CHECK(ks::ui::distinguishing_names(all) == std::vector<std::string>{"take_", "2"});
  CHECK(ks::ui::distinguishing_names({}).empty());
}
