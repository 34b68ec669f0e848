#pragma once
// Helpers shared by tests: where the real data lives, and skipping when it is absent.

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

namespace ks::test {

/// Path of the shared mocap folder (outside the repository; may be absent).
inline std::string shared_mocap(const std::string& rel) {
  return std::string(KS_SHARED_MOCAP) + "/" + rel;
}
/// Path of a Debian assimp-testmodels CMU file.
inline std::string cmu_bvh(const std::string& name) {
  return std::string(KS_CMU_BVH) + "/" + name;
}
/// The recorded music of the audio tests: a track of Debian's gunroar-data (may be absent).
inline std::string music_track() {
  return KS_MUSIC_TRACK;
}
/// Path inside tests/data.
inline std::string test_data(const std::string& rel) {
  return std::string(KS_TEST_DATA) + "/" + rel;
}
inline bool exists(const std::string& path) {
  return std::filesystem::exists(path);
}
/// The malformed BVH files of tests/data/bad, sorted (its folders hold other formats' inputs
/// that once broke their readers, for the fuzz targets).
inline std::vector<std::string> bad_bvh_files() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(test_data("bad"))) {
    if (entry.is_regular_file() && entry.path().extension() == ".bvh")
      files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}
/// Whether a path lies in the shared mocap folder, the only data a test may skip without.
inline bool is_shared_mocap(const std::string& path) {
  return path.rfind(std::string(KS_SHARED_MOCAP) + "/", 0) == 0;
}
/// A path in the temporary folder unique to this test process (parallel test runs of several
/// build folders must not share files).
inline std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("ks_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

/// Files removed when the test program exits (caches a program makes once and shares between
/// its test cases, so that no run leaves them behind in the temporary folder).
struct FilesRemovedAtExit {
  /// The files.
  std::vector<std::string> paths;
  ~FilesRemovedAtExit() {
    std::error_code ignored;
    for (const std::string& p : paths) std::filesystem::remove(p, ignored);
  }
};

/// Removes `path` when the test program exits; returns it.
inline const std::string& remove_at_exit(const std::string& path) {
  static FilesRemovedAtExit files;
  files.paths.push_back(path);
  return path;
}

/// Whether `text` contains `part`.
inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}
/// Sets an environment variable (unsets it for nullptr) for one scope and puts the old value back.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value) {
      ::setenv(name, value, 1);
    } else {
      ::unsetenv(name);
    }
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;
  ~ScopedEnv() {
    if (old_) {
      ::setenv(name_.c_str(), old_->c_str(), 1);
    } else {
      ::unsetenv(name_.c_str());
    }
  }

 private:
  std::string name_;
  std::optional<std::string> old_;
};
/// Radians per degree.
inline constexpr double kDegree = std::numbers::pi / 180.0;
/// The absolute difference of two angles in radians, wrapped to [0, pi].
inline double angle_difference(double a, double b) {
  return std::abs(std::remainder(a - b, 2.0 * std::numbers::pi));
}

}  // namespace ks::test

/// The CMU files come with the project's set-up (assimp-testmodels): their absence is a failure.
#define KS_REQUIRE_CMU()                                            \
  REQUIRE_MESSAGE(ks::test::exists(ks::test::cmu_bvh("01_01.bvh")), \
                  "Debian's assimp-testmodels is missing: run scripts/setup.sh")

/// Skips the rest of a test case, with a message, when the recorded music of the audio tests is
/// absent (scripts/setup.sh installs it).
#define KS_REQUIRE_MUSIC()                                                                    \
  do {                                                                                        \
    if (!ks::test::exists(ks::test::music_track())) {                                         \
      MESSAGE("skipped: " << ks::test::music_track() << " is absent (run scripts/setup.sh)"); \
      return;                                                                                 \
    }                                                                                         \
  } while (0)

/// Skips the rest of a test case, with a message, when shared motion capture is absent (it lives
/// outside the repository). Any other data comes with the repository or the project's set-up, so
/// its absence fails the test.
#define KS_REQUIRE_DATA(path)                                                    \
  do {                                                                           \
    const std::string ks_required_path_ = (path);                                \
    if (!ks::test::exists(ks_required_path_)) {                                  \
      REQUIRE_MESSAGE(ks::test::is_shared_mocap(ks_required_path_),              \
                      ks_required_path_ << " is missing: run scripts/setup.sh"); \
      MESSAGE("skipped: " << ks_required_path_ << " is absent");                 \
      return;                                                                    \
    }                                                                            \
  } while (0)

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

namespace ks::test {

/// What a finished command printed and returned.
struct CommandResult {
  /// Exit status of the process (-1 if it did not exit normally).
  int exit_code = -1;
  /// Everything written to standard output.
  std::string out;
  /// Everything written to standard error.
  std::string err;
};

/// Quotes one argument for /bin/sh.
inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Runs a program through /bin/sh with quoted arguments (stdin empty), capturing its output.
inline CommandResult run_program(const std::vector<std::string>& argv) {
  static int counter = 0;
  const std::string base = temp_path("run_" + std::to_string(counter++));
  std::string cmd;
  for (const std::string& a : argv) cmd.append(cmd.empty() ? "" : " ").append(shell_quote(a));
  cmd.append(" </dev/null >").append(base).append(".out 2>").append(base).append(".err");
  const int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(base + ".out");
  r.err = read_text(base + ".err");
  std::filesystem::remove(base + ".out");
  std::filesystem::remove(base + ".err");
  return r;
}

/// Runs kinesphere-cli with `args`, capturing its output streams.
inline CommandResult run_cli(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {KS_CLI};
  argv.insert(argv.end(), args.begin(), args.end());
  return run_program(argv);
}

}  // namespace ks::test
