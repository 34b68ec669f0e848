#pragma once
// Where the desktop program keeps saved analyses: one .ksa file per library, named by the
// library's analysis key, in the user's cache folder (XDG_CACHE_HOME, or ~/.cache).

#include <cstdint>
#include <string>

namespace ks::desktop {

/// The folder for saved analyses: $XDG_CACHE_HOME/kinesphere, else $HOME/.cache/kinesphere;
/// empty when neither variable is set (nothing is then saved).
std::string analysis_cache_folder();

/// The file in `folder` that holds the analysis with this key: <folder>/<16 hex digits>.ksa.
std::string analysis_cache_file(const std::string& folder, uint64_t key);

}  // namespace ks::desktop
