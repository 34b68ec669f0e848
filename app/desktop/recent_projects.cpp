#include "app/desktop/recent_projects.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/desktop/file_paths.h"
#include "core/base/atomic_file.h"
#include "core/base/read_file.h"

namespace ks::desktop {

namespace fs = std::filesystem;

std::string config_folder() {
  fs::path folder;
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg != nullptr && *xdg != '\0') {
    folder = xdg;
  } else if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
    folder = fs::path(home) / ".config";
  } else {
    return "";
  }
  return (folder / "kinesphere").string();
}

std::string recent_projects_file() {
  const std::string folder = config_folder();
  return folder.empty() ? "" : (fs::path(folder) / "recent.json").string();
}

std::vector<std::string> load_recent_projects(const std::string& file) {
  std::vector<std::string> list;
  if (file.empty()) return list;
  Result<std::string> text = read_file(file, 1 << 20);  // a list of ten paths is tiny
  if (!text) return list;
  const nlohmann::json j = nlohmann::json::parse(*text, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object() || !j.contains("projects") || !j["projects"].is_array()) return list;
  for (const nlohmann::json& entry : j["projects"]) {
    if (!entry.is_string() || entry.get<std::string>().empty()) continue;
    const std::string path = entry.get<std::string>();
    if (std::find(list.begin(), list.end(), path) != list.end()) continue;
    list.push_back(path);
    if (list.size() == kRecentProjectsLimit) break;
  }
  return list;
}

std::vector<std::string> add_recent_project(std::vector<std::string> list,
                                            const std::string& path) {
  const std::string added = absolute_path(path);
  list.erase(std::remove_if(list.begin(), list.end(),
                            [&](const std::string& p) { return absolute_path(p) == added; }),
             list.end());
  list.insert(list.begin(), added);
  if (list.size() > kRecentProjectsLimit) list.resize(kRecentProjectsLimit);
  return list;
}

Status save_recent_projects(const std::string& file, const std::vector<std::string>& list) {
  if (file.empty()) return Error{"no folder for the recent projects (HOME is not set)"};
  std::error_code ec;
  fs::create_directories(fs::path(file).parent_path(), ec);
  if (ec) return Error{file + ": cannot create its folder: " + ec.message()};
  const nlohmann::json j = {{"version", 1}, {"projects", list}};
  return write_file_atomically(file, j.dump(2) + "\n");
}

}  // namespace ks::desktop
