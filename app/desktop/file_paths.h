#pragma once
// Spellings of file paths that compare and store well.

#include <string>

namespace ks::desktop {

/// One spelling per file, so that "./a.bvh" and "/abs/a.bvh" name the same clip: the canonical
/// form of `path`, or its lexically normal form when it cannot be resolved.
std::string same_file_key(const std::string& path);

/// `path` made absolute and lexically normal (empty stays empty), for saving in projects and lists.
std::string absolute_path(const std::string& path);

}  // namespace ks::desktop
