#pragma once
// The recently opened and saved projects, newest first, kept as a small JSON file in the user's
// config folder ($XDG_CONFIG_HOME/kinesphere/recent.json, else ~/.config/kinesphere/recent.json)
// and saved atomically. A missing or corrupt file is an empty list, never an error.

#include <string>
#include <vector>

#include "core/base/result.h"

namespace ks::desktop {

/// How many projects the list keeps.
inline constexpr size_t kRecentProjectsLimit = 10;

/// Kinesphere's settings folder: $XDG_CONFIG_HOME/kinesphere, else ~/.config/kinesphere; empty
/// when neither variable is set.
std::string config_folder();

/// The file the list is kept in; empty when neither XDG_CONFIG_HOME nor HOME is set.
std::string recent_projects_file();

/// Reads the list (at most kRecentProjectsLimit paths, duplicates dropped); empty when the file
/// is missing, unreadable or not a list written by this program.
std::vector<std::string> load_recent_projects(const std::string& file);

/// `list` with `path` (made absolute) at the front: an earlier entry of the same file is
/// removed, and the oldest entries beyond kRecentProjectsLimit are dropped.
std::vector<std::string> add_recent_project(std::vector<std::string> list, const std::string& path);

/// Writes the list atomically, creating its folder. Errors name the file.
Status save_recent_projects(const std::string& file, const std::vector<std::string>& list);

}  // namespace ks::desktop
