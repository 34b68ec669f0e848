#include "app/desktop/clip_library.h"

#include <exception>

namespace ks::desktop {

int ClipLibrary::add(const std::vector<std::string>& inputs) {
  const size_t before = clips_.size();
  for (const std::string& input : inputs) {
    // One input at a time, so that an error can be filed under the input it is about.
    std::vector<std::string> errors;
    for (const std::string& path : find_bvh_files({input}, errors)) load(path);
    for (std::string& message : errors) failed_.push_back({input, std::move(message)});
  }
  return clips_.size() > before ? static_cast<int>(before) : -1;
}

Result<LoadedClip> ClipLibrary::try_load(const std::string& path, const LoadOptions& options) {
  try {
    return load_clip(path, options);
  } catch (const std::exception& e) {
    // The loader reports bad input as values; this is for running out of memory on a huge file.
    return Error{path + ": " + e.what()};
  }
}

void ClipLibrary::load(const std::string& path) {
  Result<LoadedClip> loaded = try_load(path, LoadOptions{});
  if (loaded) {
    clips_.push_back(std::move(loaded).value());
    paths_.push_back(path);
  } else {
    failed_.push_back({path, loaded.error().message});
  }
}

int ClipLibrary::retry(size_t failed_index, const LoadOptions& options) {
  if (failed_index >= failed_.size()) return -1;
  const std::string path = failed_[failed_index].path;
  Result<LoadedClip> loaded = try_load(path, options);
  if (!loaded) {
    failed_[failed_index].message = loaded.error().message;
    return -1;
  }
  failed_.erase(failed_.begin() + static_cast<std::ptrdiff_t>(failed_index));
  clips_.push_back(std::move(loaded).value());
  paths_.push_back(path);
  return static_cast<int>(clips_.size()) - 1;
}

}  // namespace ks::desktop
