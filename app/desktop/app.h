#pragma once
// The desktop program: one window with the 3D viewport and the panels, wired to the library.

#include "app/desktop/desktop_options.h"

namespace ks::desktop {

/// Opens the window, loads the library and runs until the window is closed (or, with
/// --screenshot, until the picture is saved). Returns the process exit code: 0 on success,
/// 1 when no OpenGL 3.3 window can be created or the screenshot cannot be saved.
int run_desktop(const DesktopOptions& options);

}  // namespace ks::desktop
