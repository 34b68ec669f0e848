#pragma once
// Atomic file saves: a crash during a save leaves the old file or the new one, never a torn one.

#include <string>
#include <string_view>

#include "core/base/result.h"

namespace ks {

/// Writes `bytes` to a temporary file beside `path`, flushes it to disk (fsync), then renames it
/// over `path` and syncs the folder. Temporary files of earlier saves of `path` whose process
/// was killed midway ("<path>.tmp-<pid>-<n>", pid no longer running) are removed first.
Status write_file_atomically(const std::string& path, std::string_view bytes);

}  // namespace ks
