// Every seed file (tests/data/seeds/FORMAT) and every input a fuzzer once broke the product with
// (tests/data/bad/FORMAT, and the BVH files of tests/data/bad) goes through that format's fuzz
// target in the normal suite: the same code libFuzzer runs (tests/fuzz/*_fuzzer.cpp), which
// aborts when a promise breaks, so a regression fails here without a fuzzing build.

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "tests/fuzz/fuzz_target.h"
#include "tests/test_support.h"

namespace {

namespace fs = std::filesystem;
using Target = void (*)(const std::uint8_t*, std::size_t);

// The regular files directly in `folder` but its README, sorted.
std::vector<fs::path> files_in(const fs::path& folder) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(folder, ec)) {
    if (e.is_regular_file() && e.path().filename() != "README.md") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Runs every file of `format`'s seed and regression folders through `target`; returns how many.
size_t run_format(const std::string& format, Target target) {
  std::vector<fs::path> files = files_in(ks::test::test_data("seeds/" + format));
  for (const fs::path& p : files_in(ks::test::test_data("bad/" + format))) files.push_back(p);
  for (const fs::path& p : files) {
    INFO("input: " << p.string());
    std::ifstream in(p, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    target(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  return files.size();
}

}  // namespace

TEST_CASE("every BVH seed and regression file goes through the BVH fuzz target") {
  size_t n = run_format("bvh", ks::fuzz::bvh);
  for (const std::string& p : ks::test::bad_bvh_files()) {
    INFO("input: " << p);
    const std::string bytes = ks::test::read_text(p);
    ks::fuzz::bvh(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    ++n;
  }
  CHECK(n >= 25);
}

TEST_CASE("every project seed and regression file goes through the project fuzz target") {
  CHECK(run_format("project", ks::fuzz::project) >= 1);
}

TEST_CASE("every analysis cache seed and regression file goes through the cache fuzz target") {
  CHECK(run_format("analysis_cache", ks::fuzz::analysis_cache) >= 1);
}

TEST_CASE("every plan seed and regression file goes through the plan fuzz target") {
  CHECK(run_format("plan", ks::fuzz::plan) >= 2);
}

TEST_CASE("every joint map seed and regression file goes through the joint map fuzz target") {
  CHECK(run_format("joint_map", ks::fuzz::joint_map) >= 1);
}

TEST_CASE("every label rule seed and regression file goes through the label rule fuzz target") {
  CHECK(run_format("label_rule", ks::fuzz::label_rule) >= 1);
}

TEST_CASE("every label CSV seed and regression file goes through the label CSV fuzz target") {
  CHECK(run_format("label_csv", ks::fuzz::label_csv) >= 1);
}

TEST_CASE("every label distance seed and regression file goes through its fuzz target") {
  CHECK(run_format("label_distances", ks::fuzz::label_distances) >= 1);
}

TEST_CASE("every audio seed and regression file goes through the audio fuzz target") {
  CHECK(run_format("audio", ks::fuzz::audio) >= 1);
}
