#include "app/desktop/analysis_cache_location.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace ks::desktop {

std::string analysis_cache_folder() {
  namespace fs = std::filesystem;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg != '\0') {
    return (fs::path(xdg) / "kinesphere").string();
  }
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
    return (fs::path(home) / ".cache" / "kinesphere").string();
  }
  return {};
}

std::string analysis_cache_file(const std::string& folder, uint64_t key) {
  char name[32];
  std::snprintf(name, sizeof name, "%016llx.ksa", static_cast<unsigned long long>(key));
  return (std::filesystem::path(folder) / name).string();
}

}  // namespace ks::desktop
