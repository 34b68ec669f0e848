// Saved analyses go to $XDG_CACHE_HOME/kinesphere, else ~/.cache/kinesphere, one file per key.

#include <doctest/doctest.h>

#include <string>

#include "app/desktop/analysis_cache_location.h"
#include "tests/test_support.h"

using ks::desktop::analysis_cache_file;
using ks::desktop::analysis_cache_folder;

using ks::test::ScopedEnv;

TEST_CASE("the cache folder follows XDG_CACHE_HOME, then HOME, else there is none") {
  {
    ScopedEnv xdg("XDG_CACHE_HOME", "/tmp/xdg");
    ScopedEnv home("HOME", "/home/someone");
    CHECK(analysis_cache_folder() == "/tmp/xdg/kinesphere");
  }
  {
    ScopedEnv xdg("XDG_CACHE_HOME", "");
    ScopedEnv home("HOME", "/home/someone");
    CHECK(analysis_cache_folder() == "/home/someone/.cache/kinesphere");
  }
  {
    ScopedEnv xdg("XDG_CACHE_HOME", nullptr);
    ScopedEnv home("HOME", nullptr);
    CHECK(analysis_cache_folder().empty());
  }
}

TEST_CASE("the file is named by the key in 16 hex digits") {
  CHECK(analysis_cache_file("/c", 0x1bULL) == "/c/000000000000001b.ksa");
  CHECK(analysis_cache_file("/c", 0xfedcba9876543210ULL) == "/c/fedcba9876543210.ksa");
}
