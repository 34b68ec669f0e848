// kinesphere-cli killed with SIGKILL at random moments of `analyze -o` and of `export -o`: the
// file under the final name is always the one before or the whole new one (their bytes are the
// same on every run), never a truncated one; the next command reads it, and the next save
// removes the temporary file a killed save left.

#include <doctest/doctest.h>

#include <chrono>
#include <filesystem>
#include <random>

#include "core/base/atomic_file.h"
#include "tests/app/cli/synth_fixtures.h"
#include "tests/fault_support.h"
#include "tests/test_support.h"

using namespace ks;
namespace fs = std::filesystem;

namespace {

// How kills of one command went.
struct KillTally {
  int killed = 0;    // kills that landed before the command ended
  int mid_save = 0;  // kills that left a save's temporary file
  int torn = 0;      // files under the final name that were neither the old nor the new one
};

// Runs `args` (the CLI's arguments, writing `out`) `rounds` times, killing each run: every
// third kill once the save's temporary file appears (so some surely land mid-save), the rest at
// random moments over `seconds` (one run's time, measured). After each kill, `out` must be
// `before` or `after`, and `next` (a command reading it), when given, must succeed.
KillTally kill_while_saving(const std::vector<std::string>& args, const std::string& out,
                            const std::string& before, const std::string& after, double seconds,
                            const std::vector<std::string>& next, int rounds) {
  std::vector<std::string> argv = {KS_CLI};
  argv.insert(argv.end(), args.begin(), args.end());
  const fs::path dir = fs::path(out).parent_path();
  const std::string name = fs::path(out).filename().string();
  std::mt19937 rng(20261218);
  std::uniform_real_distribution<double> delay(0.0, 1.2 * seconds);
  KillTally t;
  for (int i = 0; i < rounds; ++i) {
    const pid_t child = test::start_program(argv);
    // This run's temporary file (those of runs killed before stay until a save removes them).
    const std::string own = name + ".tmp-" + std::to_string(child) + "-";
    auto temporary = [&] {
      for (const std::string& f : test::files_besides(dir, {name}))
        if (f.rfind(own, 0) == 0) return true;
      return false;
    };
    if (i % 3 == 0) {
      test::wait_until(temporary, 30);
    } else {
      ::usleep(static_cast<useconds_t>(delay(rng) * 1e6));
    }
    if (test::kill_child(child)) ++t.killed;
    if (temporary()) ++t.mid_save;  // a save killed midway leaves its temporary file
    const std::string now = test::read_text(out);
    if (now != before && now != after) ++t.torn;
    if (next.empty()) continue;
    const test::CommandResult r = test::run_cli(next);
    CHECK_MESSAGE(r.exit_code == 0, r.err);
  }
  return t;
}

// Seconds one run of the CLI with `args` takes (it must succeed).
double timed_run(const std::vector<std::string>& args) {
  const auto start = std::chrono::steady_clock::now();
  const test::CommandResult r = test::run_cli(args);
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

TEST_CASE("cli-kill-analyze: kill -9 during analyze leaves the old cache or the whole new one") {
  KS_REQUIRE_CMU();
  const fs::path dir = test::fresh_folder("cli_kill_analyze");
  const std::string ksa = (dir / "lib.ksa").string(), whole = (dir / "whole.ksa").string();
  const std::vector<std::string> inputs = {test::cmu_bvh("01_01.bvh"), test::cmu_bvh("01_03.bvh"),
                                           test::cmu_bvh("Boxing_Toes.bvh")};
  std::vector<std::string> analyze = {"analyze"};
  analyze.insert(analyze.end(), inputs.begin(), inputs.end());
  std::vector<std::string> args = analyze;
  args.insert(args.end(), {"-o", whole});
  const double seconds = timed_run(args);
  const std::string after = test::read_text(whole);
  fs::remove(whole);
  REQUIRE(test::run_cli({"analyze", test::cmu_bvh("01_01.bvh"), "-o", ksa}).exit_code == 0);
  const std::string before = test::read_text(ksa);
  REQUIRE(before != after);

  args = analyze;
  args.insert(args.end(), {"-o", ksa});
  const KillTally t = kill_while_saving(args, ksa, before, after, seconds, {"graph", ksa}, 9);
  MESSAGE("9 runs of analyze (" << seconds << " s each): " << t.killed << " killed, " << t.mid_save
                                << " mid-save");
  CHECK(t.torn == 0);
  CHECK(t.mid_save > 0);
  CHECK(t.killed > t.mid_save);  // and some before the save began

  // The next analysis saves the same bytes and removes what killed saves left.
  REQUIRE(test::run_cli(args).exit_code == 0);
  CHECK(test::read_text(ksa) == after);
  CHECK(test::files_besides(dir, {"lib.ksa"}).empty());
  fs::remove_all(dir);
}

TEST_CASE("cli-kill-export: kill -9 during export never leaves a truncated .glb") {
  KS_REQUIRE_CMU();
  const fs::path dir = test::fresh_folder("cli_kill_export");
  const std::string project = (dir / "p.json").string();
  REQUIRE(test::run_cli({"synth", test::cmu_library(), "--transitions", "30", "--seed", "8",
                         "--name", "long", "--project", project})
              .exit_code == 0);
  const std::string glb = (dir / "d.glb").string(), whole = (dir / "whole.glb").string();
  const double seconds = timed_run({"export", project, "-o", whole});
  const std::string after = test::read_text(whole);
  fs::remove(whole);
  const std::string before = "the export before";
  REQUIRE(write_file_atomically(glb, before).ok());

  const KillTally t =
      kill_while_saving({"export", project, "-o", glb}, glb, before, after, seconds, {}, 9);
  MESSAGE("9 runs of export (" << seconds << " s each): " << t.killed << " killed, " << t.mid_save
                               << " mid-save");
  CHECK(t.torn == 0);
  CHECK(t.mid_save > 0);

  REQUIRE(test::run_cli({"export", project, "-o", glb}).exit_code == 0);
  CHECK(test::read_text(glb) == after);
  CHECK(test::files_besides(dir, {"d.glb", "p.json"}).empty());
  fs::remove_all(dir);
}
