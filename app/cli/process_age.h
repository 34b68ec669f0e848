#pragma once
// How long this process has existed, from its start by the kernel (before the program's own
// code: loading and linking count too), for reports of the time a user waits.

namespace ks::cli {

/// Seconds since this process started (Linux: /proc/self/stat against /proc/uptime, 10 ms
/// steps), or a negative value where that cannot be read.
double process_age_seconds();

}  // namespace ks::cli
