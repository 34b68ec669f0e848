#pragma once
// Saving what the window shows as a PNG.

#include <string>

#include "core/base/result.h"

namespace ks::desktop {

/// Reads the whole default framebuffer (width x height pixels, the back buffer before it is
/// swapped) and writes it to `path` as an RGB PNG, top row first.
Status save_screenshot(const std::string& path, int width, int height);

}  // namespace ks::desktop
