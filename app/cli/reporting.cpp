#include "app/cli/reporting.h"

#include <cstdio>

#include "core/base/atomic_file.h"

namespace ks::cli {

std::optional<LoadedClip> load_clip_reporting(const std::string& path) {
  Result<LoadedClip> loaded = load_clip(path);
  if (!loaded) {
    std::fprintf(stderr, "%s\n", loaded.error().message.c_str());
    return std::nullopt;
  }
  for (const std::string& w : loaded->warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  return std::move(loaded).value();
}

Result<Project> load_project_reporting(const std::string& path) {
  Result<Project> loaded = load_project(path);
  if (loaded) {
    for (const std::string& w : loaded->outside_paths)
      std::fprintf(stderr, "warning: %s\n", w.c_str());
  }
  return loaded;
}

int save_reporting(const std::string& path, std::string_view bytes) {
  Status saved = write_file_atomically(path, bytes);
  if (saved) return 0;
  std::fprintf(stderr, "%s\n", saved.error().message.c_str());
  return 1;
}

}  // namespace ks::cli
