#pragma once
// Helpers of the fault tests: a forked child to kill with SIGKILL, a program started without
// waiting for it, the files a save left beside its target, a file size limit for one scope, and
// a small tmpfs (disk full, read-only) mounted where only this test process sees it.
//
// Sections: children and kills, folders, file size limit, small file systems.

#include <doctest/doctest.h>
#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "tests/test_support.h"

namespace ks::test {

// ---- Children and kills -----------------------------------------------------------------------

/// Forks a child that runs `work()` and exits with its int result, without running the parent's
/// destructors or test framework; returns the child's pid (the parent's REQUIRE checks fork).
template <class Work>
pid_t start_child(Work&& work) {
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) ::_exit(work());
  return child;
}

/// Starts `argv` (argv[0] a path) with stdin, stdout and stderr on /dev/null, not waiting for it.
inline pid_t start_program(const std::vector<std::string>& argv) {
  return start_child([&] {
    const int null = ::open("/dev/null", O_RDWR);
    for (int fd : {0, 1, 2}) ::dup2(null, fd);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    return 127;
  });
}

/// Kills `child` with SIGKILL and reaps it. True when the kill ended it; false when it had
/// exited on its own before (a failure the caller should see).
inline bool kill_child(pid_t child) {
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  return WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
}

/// Waits until `done()` holds or `seconds` passed, polling every 20 µs; returns done().
template <class Done>
bool wait_until(Done&& done, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!done() && std::chrono::steady_clock::now() < deadline) ::usleep(20);
  return done();
}

// ---- Folders ----------------------------------------------------------------------------------

/// A fresh empty folder for one test (removed first if a killed run left it).
inline std::filesystem::path fresh_folder(const std::string& name) {
  const std::filesystem::path dir = temp_path(name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// The names in `dir` other than those in `keep`, sorted: what a save left behind.
inline std::vector<std::string> files_besides(const std::filesystem::path& dir,
                                              const std::set<std::string>& keep) {
  std::set<std::string> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (!keep.count(name)) out.insert(name);
  }
  return {out.begin(), out.end()};
}

// ---- File size limit --------------------------------------------------------------------------

/// Lowers this process's file size limit (RLIMIT_FSIZE, inherited by the programs it starts)
/// to `bytes` for one scope. With `ignore_signal` a write past it fails with EFBIG here instead
/// of killing the process; leave it false when a started program is to show its own handling.
class ScopedFileSizeLimit {
 public:
  ScopedFileSizeLimit(rlim_t bytes, bool ignore_signal) {
    REQUIRE(::getrlimit(RLIMIT_FSIZE, &old_) == 0);
    rlimit lower = old_;
    lower.rlim_cur = bytes;
    REQUIRE(::setrlimit(RLIMIT_FSIZE, &lower) == 0);
    struct sigaction action {};
    action.sa_handler = ignore_signal ? SIG_IGN : SIG_DFL;
    ::sigaction(SIGXFSZ, &action, &old_action_);
  }
  ScopedFileSizeLimit(const ScopedFileSizeLimit&) = delete;
  ScopedFileSizeLimit& operator=(const ScopedFileSizeLimit&) = delete;
  ~ScopedFileSizeLimit() {
    ::setrlimit(RLIMIT_FSIZE, &old_);
    ::sigaction(SIGXFSZ, &old_action_, nullptr);
  }

 private:
  rlimit old_{};
  struct sigaction old_action_ {};
};

// ---- Small file systems -----------------------------------------------------------------------

/// Moves the calling thread (and the programs it starts later) into a mount namespace of its
/// own, once per process, so a test's mounts are seen by nobody else and vanish with it. Empty
/// when done, else why not (it needs root: CAP_SYS_ADMIN). Other threads stay outside it.
inline const std::string& private_mounts() {
  static const std::string why_not = []() -> std::string {
    if (::unshare(CLONE_NEWNS) != 0)
      return std::string("no mount namespace of its own (needs root): ") + std::strerror(errno);
    if (::mount("none", "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0)
      return std::string("cannot make mounts private: ") + std::strerror(errno);
    return "";
  }();
  return why_not;
}

/// A tmpfs of `kib` KiB mounted at a fresh folder for one scope (unmounted and removed after):
/// a disk that fills up, and that can be made read-only. When it cannot be mounted, ok() is
/// false and why_not() says why (see KS_REQUIRE_MOUNT).
class ScopedTmpfs {
 public:
  ScopedTmpfs(const std::string& name, int kib) : dir_(fresh_folder(name)) {
    why_not_ = private_mounts();
    const std::string size = "size=" + std::to_string(kib) + "k";
    if (why_not_.empty() && ::mount("tmpfs", dir_.c_str(), "tmpfs", 0, size.c_str()) != 0)
      why_not_ = std::string("cannot mount a tmpfs: ") + std::strerror(errno);
    mounted_ = why_not_.empty();
  }
  ScopedTmpfs(const ScopedTmpfs&) = delete;
  ScopedTmpfs& operator=(const ScopedTmpfs&) = delete;
  ~ScopedTmpfs() {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }

  /// Whether the tmpfs is mounted.
  bool ok() const { return mounted_; }
  /// Why it is not (empty when ok()).
  const std::string& why_not() const { return why_not_; }
  /// The mount point.
  const std::filesystem::path& dir() const { return dir_; }
  /// Remounts the tmpfs read-only (root too is then refused, with EROFS).
  void make_read_only() {
    REQUIRE(::mount("tmpfs", dir_.c_str(), "tmpfs", MS_REMOUNT | MS_RDONLY, nullptr) == 0);
  }
  /// Fills the tmpfs up: its free space is taken by one file, `name`.
  void fill(const std::string& name) {
    const std::string block(1024, 'x');
    const int fd = ::open((dir_ / name).c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    REQUIRE(fd >= 0);
    while (::write(fd, block.data(), block.size()) > 0) {
    }
    REQUIRE(errno == ENOSPC);
    ::close(fd);
  }

 private:
  std::filesystem::path dir_;
  std::string why_not_;
  bool mounted_ = false;
};

}  // namespace ks::test

/// Skips the rest of a test case, with a message, when the ScopedTmpfs `fs` could not be mounted
/// (a test run without root).
#define KS_REQUIRE_MOUNT(fs)                  \
  do {                                        \
    if (!(fs).ok()) {                         \
      MESSAGE("skipped: " << (fs).why_not()); \
      return;                                 \
    }                                         \
  } while (0)
