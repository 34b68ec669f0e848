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

void ClipLibrary::load(const std::string& path) {
  try {
    Result<LoadedClip> loaded = load_clip(path);
    if (loaded) {
      clips_.push_back(std::move(loaded).value());
      paths_.push_back(path);
    } else {
      failed_.push_back({path, loaded.error().message});
    }
  } catch (const std::exception& e) {
    // The loader reports bad input as values; this is for running out of memory on a huge file.
    failed_.push_back({path, path + ": " + e.what()});
  }
}

}  // namespace ks::desktop
