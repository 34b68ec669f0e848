// Tests of ui/clip_search: the clip dropdowns' search field, on Bandai-like names.

#include "ui/clip_search.h"

#include <doctest/doctest.h>

TEST_CASE("a clip search matches every typed word anywhere in the name, ignoring case") {
  using ks::ui::clip_name_matches;
  CHECK(clip_name_matches("dataset-1_bow_angry_001", "angry"));
  CHECK(clip_name_matches("dataset-1_bow_angry_001", "ANG bow"));
  CHECK(clip_name_matches("dataset-1_bow_angry_001", "  bow   001 "));
  CHECK_FALSE(clip_name_matches("dataset-1_bow_angry_001", "walk"));
  CHECK_FALSE(clip_name_matches("dataset-1_bow_angry_001", "bow walk"));
  CHECK_FALSE(clip_name_matches("01_01", "01_011"));
}

TEST_CASE("an empty clip search lists every clip") {
  CHECK(ks::ui::clip_name_matches("dataset-1_bow_angry_001", ""));
  CHECK(ks::ui::clip_name_matches("dataset-1_bow_angry_001", "   "));
  CHECK(ks::ui::clip_name_matches("", ""));
}
