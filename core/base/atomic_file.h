#pragma once
// Atomic file saves: a crash during a save leaves the old file or the new one, never a torn one,
// and a save that fails (a full disk, a read-only or missing folder) leaves the old file as it
// was, removes its temporary file and says why in one line.

#include <string>
#include <string_view>

#include "core/base/result.h"

namespace ks {

/// Writes `bytes` to a temporary file beside `path`, flushes it to disk (fsync), then renames it
/// over `path` and syncs the folder. Temporary files of earlier saves of `path` whose process
/// was killed midway are removed first (see remove_abandoned_temporaries). Errors read
/// "<path>: cannot save: <why>", the why in words ("the disk is full", "the folder F does not
/// exist", "it is a folder"), and say when the file already on disk is left unchanged.
Status write_file_atomically(const std::string& path, std::string_view bytes);

/// Whether a save of `path` can start: `path` is not a folder, and its folder exists and may be
/// written (a full disk shows only when writing). Errors as write_file_atomically's. For long
/// work whose result is saved at the end, so it is not done for nothing.
Status check_can_save(const std::string& path);

/// Removes the temporary files "<path>.tmp-<pid>-<n>" that saves of `path` killed midway left
/// behind: only those whose process no longer exists, so a save in flight elsewhere is kept.
void remove_abandoned_temporaries(const std::string& path);

/// Makes a write past the process's file size limit (`ulimit -f`) fail with EFBIG, which a save
/// reports, instead of killing the process with SIGXFSZ. Each program calls it once at start.
void report_file_size_limit_as_error();

}  // namespace ks
