#include "ui/file_listing.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "core/base/text.h"

namespace ks::ui {
namespace {

namespace fs = std::filesystem;

// Case-insensitive order, with the exact spelling as a tie-break so the order is total.
bool name_before(const FileEntry& a, const FileEntry& b) {
  if (a.folder != b.folder) return a.folder;
  const std::string la = lower_case(a.name), lb = lower_case(b.name);
  return la != lb ? la < lb : a.name < b.name;
}

std::string normal(const fs::path& p) {
  std::string s = p.lexically_normal().string();
  // "/a/b/" and "/a/b" are the same folder; the root keeps its slash.
  while (s.size() > 1 && s.back() == '/') s.pop_back();
  return s;
}

}  // namespace

bool has_extension(const std::string& name, const std::vector<std::string>& extensions) {
  if (extensions.empty()) return true;
  const std::string l = lower_case(name);
  for (const std::string& ext : extensions) {
    const std::string e = lower_case(ext);
    if (l.size() > e.size() && l.compare(l.size() - e.size(), e.size(), e) == 0) return true;
  }
  return false;
}

FolderListing list_folder(const std::string& folder, const std::vector<std::string>& extensions) {
  FolderListing out;
  std::error_code ec;
  fs::path where = folder.empty() ? fs::current_path(ec) : fs::path(folder);
  if (ec) where = "/";
  out.folder = normal(fs::absolute(where, ec));
  if (ec) out.folder = normal(where);
  fs::directory_iterator it(out.folder, fs::directory_options::skip_permission_denied, ec);
  if (ec) {
    out.error = "Cannot read " + out.folder + ": " + ec.message();
    return out;
  }
  for (const fs::directory_iterator end; it != end; it.increment(ec)) {
    if (ec) break;
    const std::string name = it->path().filename().string();
    if (name.empty() || name.front() == '.') continue;
    std::error_code entry_ec;
    // is_directory follows links, so a link to a folder is opened like one; a broken link is a
    // file that cannot be read, shown only if its name passes the filter.
    const bool is_folder = it->is_directory(entry_ec);
    if (!is_folder && !has_extension(name, extensions)) continue;
    FileEntry entry{name, is_folder, 0};
    if (!is_folder) {
      const uintmax_t size = it->file_size(entry_ec);
      entry.size = entry_ec ? 0 : size;
    }
    out.entries.push_back(std::move(entry));
  }
  if (ec) out.error = "Cannot read all of " + out.folder + ": " + ec.message();
  std::sort(out.entries.begin(), out.entries.end(), name_before);
  return out;
}

std::string parent_folder(const std::string& folder) {
  const fs::path p(normal(folder.empty() ? "/" : folder));
  return p.has_parent_path() ? normal(p.parent_path()) : normal(p);
}

std::string join_path(const std::string& folder, const std::string& name) {
  if (name.empty()) return normal(folder);
  if (name.front() == '/') return normal(name);
  if (name == "~" || name.starts_with("~/")) {
    const char* home = std::getenv("HOME");
    if (home != nullptr && *home != '\0') {
      return normal(fs::path(home) / (name.size() > 2 ? name.substr(2) : std::string()));
    }
  }
  return normal(fs::path(folder) / name);
}

std::string ensure_extension(const std::string& path, const std::string& extension,
                             const std::vector<std::string>& extensions) {
  if (path.empty() || has_extension(path, extensions) || has_extension(path, {extension})) {
    return path;
  }
  return path + extension;
}

FileChoice choose_path(FileDialogMode mode, const std::string& folder, const std::string& name,
                       const std::vector<std::string>& extensions,
                       const std::string& default_extension) {
  using Kind = FileChoice::Kind;
  if (name.empty() && mode != FileDialogMode::add_inputs) {
    return {Kind::reject, "", "Type a file name or pick a file."};
  }
  std::string path = join_path(folder, name);
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  const bool exists = !ec && fs::exists(status);
  const bool is_folder = exists && fs::is_directory(status);
  if (mode == FileDialogMode::add_inputs) {
    if (!exists) return {Kind::reject, "", "No such file or folder: " + path};
    return {Kind::accept, path, ""};
  }
  if (is_folder) return {Kind::navigate, path, ""};
  if (mode == FileDialogMode::open) {
    if (!exists) return {Kind::reject, "", "No such file: " + path};
    return {Kind::accept, path, ""};
  }
  path = ensure_extension(path, default_extension, extensions);
  const fs::path parent = fs::path(path).parent_path();
  if (!fs::is_directory(parent, ec)) {
    return {Kind::reject, "", "No such folder: " + parent.string()};
  }
  if (fs::is_directory(path, ec)) return {Kind::reject, "", path + " is a folder"};
  return {Kind::accept, path, ""};
}

std::string format_size(uintmax_t bytes) {
  char text[32];
  if (bytes < 1024) {
    std::snprintf(text, sizeof text, "%ju B", bytes);
  } else if (bytes < 1024 * 1024) {
    std::snprintf(text, sizeof text, "%.1f KB", static_cast<double>(bytes) / 1024.0);
  } else if (bytes < uintmax_t{1024} * 1024 * 1024) {
    std::snprintf(text, sizeof text, "%.1f MB", static_cast<double>(bytes) / (1024.0 * 1024.0));
  } else {
    std::snprintf(text, sizeof text, "%.1f GB",
                  static_cast<double>(bytes) / (1024.0 * 1024.0 * 1024.0));
  }
  return text;
}

}  // namespace ks::ui
