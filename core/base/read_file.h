#pragma once
// Reading a whole file into memory with a size limit, so a device, a FIFO or a huge file is an
// error, not a hang or an exhausted machine.

#include <cstdint>
#include <string>

#include "core/base/result.h"

namespace ks {

/// Reads the regular file at `path` (at most `max_bytes` bytes). Errors name the file.
Result<std::string> read_file(const std::string& path, std::uintmax_t max_bytes);

}  // namespace ks
