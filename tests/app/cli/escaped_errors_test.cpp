// kinesphere-cli never ends by an exception escaping main: a path the system refuses used to
// abort synth --project (a throwing std::filesystem::exists), and running out of memory ends,
// like every other failure, in one line on stderr and exit code 1 (core/base/escaped_exception).

#include <doctest/doctest.h>

#include <filesystem>

#include "tests/app/cli/synth_fixtures.h"
#include "tests/fault_support.h"
#include "tests/test_support.h"

using namespace ks;
namespace fs = std::filesystem;

TEST_CASE("cli: a --project whose file name is too long is refused in one line, not aborted") {
  KS_REQUIRE_CMU();
  const fs::path dir = test::fresh_folder("cli_long_name");
  const std::string project = (dir / (std::string(300, 'n') + ".json")).string();
  const test::CommandResult r = test::run_cli(
      {"synth", test::cmu_library(), "--transitions", "3", "--name", "solo", "--project", project});
  CHECK(r.exit_code == 1);  // was 134: std::filesystem::filesystem_error escaped main
  CHECK(r.err == project + ": cannot save: File name too long\n");
  CHECK(test::files_besides(dir, {}).empty());
  fs::remove_all(dir);
}

TEST_CASE("cli: out of memory ends in one line and exit code 1, not an abort") {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  MESSAGE("skipped: a sanitizer's shadow memory does not fit under an address space limit");
#else
  KS_REQUIRE_CMU();
  const fs::path dir = test::fresh_folder("cli_out_of_memory");
  // Address space limits in steps of 5 MB, from too little to load the shared libraries (about
  // 165 MB here: the loader refuses, exit 127) to enough for the analysis of two clips. At each
  // the program works, or fails with exit code 1 and no abort: the analysis reports a clip it
  // had no memory for as a value, and what runs out elsewhere escapes to main, which says so in
  // one line. Where memory runs out depends on the libraries' sizes, hence every step.
  int out_of_memory = 0;
  for (int kib = 160000; kib <= 400000; kib += 5000) {
    CAPTURE(kib);
    const test::CommandResult r = test::run_program(
        {"sh", "-c", "ulimit -v " + std::to_string(kib) + " && exec \"$0\" \"$@\"", KS_CLI,
         "analyze", test::cmu_bvh("01_01.bvh"), test::cmu_bvh("01_03.bvh"), "-o",
         (dir / "lib.ksa").string()});
    CAPTURE(r.err);
    if (r.exit_code == 0) break;
    if (r.exit_code == 127) continue;  // the loader could not map a library
    CHECK(r.exit_code == 1);           // an exception escaping main would abort: 134
    CHECK_FALSE(test::contains(r.err, "terminate called"));
    CHECK_FALSE(fs::exists(dir / "lib.ksa"));
    if (r.err == "kinesphere-cli: stopped by an unexpected error: out of memory\n") ++out_of_memory;
  }
  CHECK(out_of_memory >= 1);
  CHECK(fs::exists(dir / "lib.ksa"));  // and with enough memory, the analysis is saved
  fs::remove_all(dir);
#endif
}
