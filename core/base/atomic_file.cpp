#include "core/base/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>

namespace ks {

namespace {

// The folder a file at `path` is written in ("." for a bare name).
std::string folder_of(const std::string& path) {
  const std::string folder = std::filesystem::path(path).parent_path().string();
  return folder.empty() ? "." : folder;
}

// Why a save into `folder` failed with `err`, in words a user can act on.
std::string why(int err, const std::string& folder) {
  switch (err) {
    case ENOSPC:
      return "the disk is full";
    case EDQUOT:
      return "the disk quota is used up";
    case EFBIG:
      return "the file would be larger than this process may write (ulimit -f)";
    case EROFS:
      return "the folder " + folder + " is on a read-only file system";
    case EACCES:
    case EPERM:
      return "no permission to write in the folder " + folder;
    case ENOENT: {  // also what a file system that takes no new files (/proc) says
      std::error_code ec;
      if (!std::filesystem::is_directory(folder, ec))
        return "the folder " + folder + " does not exist";
      return "the folder " + folder + " takes no new files";
    }
    case ENOTDIR:
      return "the folder " + folder + " is not a folder";
    default:
      return std::strerror(err);
  }
}

// The one-line error of a save of `path` that failed with `err`. `kept`: a file was there
// before, and it still is, as it was.
Error save_error(const std::string& path, int err, bool kept) {
  return Error{path + ": cannot save: " + why(err, folder_of(path)) +
               (kept ? " (the file on disk is unchanged)" : "")};
}

// Writes all of `bytes` to `fd`; 0, or the errno of the write that failed.
int write_all(int fd, std::string_view bytes) {
  size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return errno;
    if (n == 0) return EIO;
    written += static_cast<size_t>(n);
  }
  return 0;
}

// Writes `bytes` to the new file `temp` and flushes it to disk; 0, or the errno that stopped it.
// The file is removed when anything failed.
int write_temporary(const std::string& temp, std::string_view bytes) {
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return errno;
  int err = write_all(fd, bytes);
  if (err == 0 && ::fsync(fd) != 0) err = errno;
  if (::close(fd) != 0 && err == 0) err = errno;
  if (err != 0) ::unlink(temp.c_str());
  return err;
}

}  // namespace

void remove_abandoned_temporaries(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const std::string prefix = target.filename().string() + ".tmp-";
  const fs::path folder = folder_of(path);
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = name.substr(prefix.size());
    const std::string digits = rest.substr(0, rest.find('-'));
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos ||
        digits.size() > 9)
      continue;
    const pid_t pid = static_cast<pid_t>(std::stol(digits));
    if (pid != ::getpid() && ::kill(pid, 0) != 0 && errno == ESRCH) {
      std::error_code ignored;
      fs::remove(it->path(), ignored);
    }
  }
}

Status check_can_save(const std::string& path) {
  struct stat target {};
  const bool existed = ::stat(path.c_str(), &target) == 0;
  if (existed && S_ISDIR(target.st_mode)) return Error{path + ": cannot save: it is a folder"};
  const std::string folder = folder_of(path);
  struct stat in {};
  if (::stat(folder.c_str(), &in) != 0) return save_error(path, errno, false);
  if (!S_ISDIR(in.st_mode)) return save_error(path, ENOTDIR, false);
  if (::access(folder.c_str(), W_OK) != 0) return save_error(path, errno, existed);
  return Ok{};
}

Status write_file_atomically(const std::string& path, std::string_view bytes) {
  struct stat before {};
  const bool existed = ::stat(path.c_str(), &before) == 0;
  if (existed && S_ISDIR(before.st_mode)) return Error{path + ": cannot save: it is a folder"};
  remove_abandoned_temporaries(path);
  // Unique per save, so two saves of one path from one process never share a temporary file.
  static std::atomic<unsigned> counter{0};
  const std::string temp =
      path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  if (const int err = write_temporary(temp, bytes); err != 0) return save_error(path, err, existed);
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(temp.c_str());
    return save_error(path, err, existed);
  }
  // Make the rename itself durable.
  const int dir = ::open(folder_of(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
  return Ok{};
}

void report_file_size_limit_as_error() {
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGXFSZ, &ignore, nullptr);
}

}  // namespace ks
