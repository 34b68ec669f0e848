#include "core/analysis/style_library.h"

#include <doctest/doctest.h>

#include <cmath>

#include "tests/core/analysis/lma_test_motions.h"

using namespace ks;
using ks::test::make_motion;
using ks::test::rest_pose;

namespace {

// A clip whose hands, pelvis and facing move with clip-specific rates.
CanonicalMotion swaying(int frames, double rate) {
  return make_motion(frames, 30.0, [&](int t) {
    const double s = t / 30.0;
    auto p = rest_pose();
    const Vec3 offset(0.3 * std::sin(rate * s), 0.05 * std::sin(2.3 * rate * s), 0.4 * s * rate);
    p[static_cast<int>(Role::l_hand)].y() += 0.3 * std::sin(3.1 * rate * s);
    p[static_cast<int>(Role::r_hand)] +=
        Vec3(0.1 * std::cos(1.7 * rate * s), 0.2 * std::sin(rate * s * rate), 0);
    p[static_cast<int>(Role::l_foot)].y() += 0.1 * std::max(0.0, std::sin(4.0 * rate * s));
    for (Vec3& v : p) v += offset;
    return p;
  });
}

CandidateTable table_of(const std::vector<Candidate>& rows) {
  CandidateTable t;
  for (const Candidate& c : rows) t.push_back(c);
  return t;
}

Candidate candidate(int src_clip, int src_frame, int dst_clip, int dst_frame) {
  Candidate c;
  c.src_clip = src_clip;
  c.src_frame = src_frame;
  c.dst_clip = dst_clip;
  c.dst_frame = dst_frame;
  c.s_body = c.s_effort = c.s_shape = c.s_space = NAN;
  return c;
}

}  // namespace

TEST_CASE("invalid libraries and candidate tables are rejected") {
  CHECK_FALSE(analyze_library_style({}).ok());
  const std::vector<CanonicalMotion> with_short = {swaying(60, 1.0), swaying(30, 1.2)};
  auto bad = analyze_library_style(with_short);
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.error().message.rfind("clip 1:", 0) == 0);
  StyleLibraryOptions bad_layout;
  bad_layout.style.layout.begin = {0, 50, 40, 107, 114};
  CHECK_FALSE(
      analyze_library_style(std::vector<CanonicalMotion>{swaying(60, 1.0)}, bad_layout).ok());

  const std::vector<CanonicalMotion> clips = {swaying(60, 1.0), swaying(50, 1.3)};
  auto lib = analyze_library_style(clips);
  REQUIRE(lib.ok());
  CandidateTable unknown_clip = table_of({candidate(0, 20, 2, 20)});
  CHECK_FALSE(fill_style_columns(unknown_clip, lib->vectors).ok());
  CHECK(std::isnan(unknown_clip.s_body[0]));                       // untouched
  CandidateTable no_window = table_of({candidate(0, 20, 1, 40)});  // clip 1 anchors end at 32
  CHECK_FALSE(fill_style_columns(no_window, lib->vectors).ok());
  CandidateTable ragged = table_of({candidate(0, 20, 1, 20)});
  ragged.s_space.pop_back();
  CHECK_FALSE(fill_style_columns(ragged, lib->vectors).ok());
  CandidateTable empty;
  CHECK(fill_style_columns(empty, lib->vectors).ok());
}

TEST_CASE("candidate similarities equal the per-pair similarity, for any thread count") {
  const std::vector<CanonicalMotion> clips = {swaying(80, 1.0), swaying(70, 1.4), swaying(90, 0.7)};
  ThreadPool one(1), two(2);
  StyleLibraryOptions o1, o2;
  o1.pool = &one;
  o2.pool = &two;
  auto lib = analyze_library_style(clips, o1);
  auto lib2 = analyze_library_style(clips, o2);
  REQUIRE(lib.ok());
  REQUIRE(lib2.ok());
  CHECK(lib->stats.window_count == (80 - 34) + (70 - 34) + (90 - 34));
  CHECK(lib->stats.mean == lib2->stats.mean);
  std::vector<Candidate> rows;
  for (int i = 17; i <= 62; i += 5) {
    rows.push_back(candidate(0, i, 1, 17 + (i * 7) % 36));
    rows.push_back(candidate(2, 17 + i % 50, 0, i));
    rows.push_back(candidate(1, 17 + i % 36, 1, 52 - i % 36));
  }
  CandidateTable t1 = table_of(rows), t2 = table_of(rows);
  REQUIRE(fill_style_columns(t1, lib->vectors, o1).ok());
  REQUIRE(fill_style_columns(t2, lib->vectors, o2).ok());
  CHECK(t1.s_body == t2.s_body);
  CHECK(t1.s_space == t2.s_space);
  for (size_t k = 0; k < rows.size(); ++k) {
    auto s = window_similarity(lib->vectors[rows[k].src_clip], rows[k].src_frame,
                               lib->vectors[rows[k].dst_clip], rows[k].dst_frame);
    REQUIRE(s.ok());
    CHECK(t1.s_body[k] == doctest::Approx((*s)[0]).epsilon(1e-6));
    CHECK(t1.s_effort[k] == doctest::Approx((*s)[1]).epsilon(1e-6));
    CHECK(t1.s_shape[k] == doctest::Approx((*s)[2]).epsilon(1e-6));
    CHECK(t1.s_space[k] == doctest::Approx((*s)[3]).epsilon(1e-6));
    CHECK(t1.s_body[k] >= 0.0f);
    CHECK(t1.s_body[k] <= 1.0f);
  }
}

TEST_CASE("an example clip scored with the frozen statistics matches its library twin") {
  const std::vector<CanonicalMotion> clips = {swaying(80, 1.0), swaying(70, 1.4)};
  auto lib = analyze_library_style(clips);
  REQUIRE(lib.ok());
  auto example = score_example(swaying(80, 1.0), *lib);
  REQUIRE(example.ok());
  auto s = window_similarity(*example, 40, lib->vectors[0], 40);
  REQUIRE(s.ok());
  for (double v : *s) CHECK(v == doctest::Approx(1.0));
  CHECK_FALSE(score_example(swaying(20, 1.0), *lib).ok());
}
