// The library and its analysis in the desktop program: only inputs that exist join the
// analysis, failures are listed, files wait to join, and closing stops a running analysis.

#include "app/desktop/library_controller.h"

#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "app/desktop/joint_fix_controller.h"
#include "tests/test_support.h"

using ks::desktop::AnalysisState;
using ks::desktop::JointFixController;
using ks::desktop::LibraryController;

TEST_CASE("an input that does not exist is listed as failed and starts no analysis") {
  JointFixController joints;
  LibraryController library(joints, "");
  CHECK(library.add({"/no/such/file.bvh"}) == -1);
  CHECK(library.inputs().empty());
  CHECK(library.library().failed().size() == 1);
  CHECK(library.job().state() == AnalysisState::idle);
  CHECK(library.job().run_number() == 0);
}

TEST_CASE("clips join in order, the analysis starts, and closing stops it") {
  KS_REQUIRE_CMU();
  JointFixController joints;
  LibraryController library(joints, "");
  const std::string a = ks::test::cmu_bvh("01_01.bvh"), b = ks::test::cmu_bvh("01_03.bvh");
  CHECK(library.add({a}) == 0);
  CHECK(library.job().state() == AnalysisState::running);
  CHECK(library.add({"/no/such/file.bvh", b}) == 1);  // the first new clip
  CHECK(library.inputs() == std::vector<std::string>{a, b});
  CHECK(library.job().run_number() == 2);
  CHECK(library.library().clips().size() == 2);
  library.stop_analysis();
  CHECK(library.job().state() != AnalysisState::running);

  library.reset();
  CHECK(library.inputs().empty());
  CHECK(library.library().clips().empty());
}

TEST_CASE("dropped files wait, in order, until they are taken") {
  JointFixController joints;
  LibraryController library(joints, "");
  CHECK_FALSE(library.has_waiting());
  library.wait_to_add("/a.bvh");
  library.wait_to_add("/b");
  CHECK(library.has_waiting());
  CHECK(library.take_waiting() == std::vector<std::string>{"/a.bvh", "/b"});
  CHECK_FALSE(library.has_waiting());
  CHECK(library.take_waiting().empty());
}
