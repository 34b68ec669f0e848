#include "app/desktop/desktop_options.h"

#include <charconv>
#include <string_view>

namespace ks::desktop {

const char* usage() {
  return "usage: kinesphere [INPUT...] [--screenshot OUT.png [--frames N]]\n"
         "  INPUT              BVH files or folders (searched for *.bvh); default: the CMU\n"
         "                     samples in /usr/share/assimp/models/BVH\n"
         "  --screenshot FILE  render N frames, save the window as a PNG and exit\n"
         "  --frames N         frames to render before the screenshot (default 60)\n";
}

Result<DesktopOptions> parse_options(int argc, const char* const* argv) {
  DesktopOptions options;
  bool frames_given = false;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    // The argument after an option is its value.
    auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    if (arg == "-h" || arg == "--help") {
      options.help = true;
    } else if (arg == "--screenshot") {
      const char* path = value();
      if (path == nullptr) return Error{"--screenshot needs a file name"};
      options.screenshot = path;
    } else if (arg == "--frames") {
      const char* text = value();
      if (text == nullptr) return Error{"--frames needs a number"};
      const std::string_view number = text;
      int frames = 0;
      const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), frames);
      if (ec != std::errc() || end != number.data() + number.size() || frames < 1) {
        return Error{"--frames: expected a whole number of at least 1, got '" +
                     std::string(number) + "'"};
      }
      options.frames = frames;
      frames_given = true;
    } else if (arg.starts_with("-") && arg != "-") {
      return Error{"unknown option '" + std::string(arg) + "'"};
    } else {
      options.inputs.emplace_back(arg);
    }
  }
  if (frames_given && !options.screenshot) return Error{"--frames only applies with --screenshot"};
  return options;
}

}  // namespace ks::desktop
