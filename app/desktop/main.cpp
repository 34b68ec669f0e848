// kinesphere: the desktop authoring tool. This reads the command line; app.cpp runs the window and
// wires the controllers to the panels.

#include <cstdio>

#include "app/desktop/app.h"
#include "app/desktop/desktop_options.h"
#include "app/desktop/freed_memory.h"
#include "core/base/atomic_file.h"
#include "core/base/cpu_isa.h"
#include "core/base/escaped_exception.h"

namespace {

int run_program(int argc, char** argv) {
  ks::desktop::limit_allocator_arenas();
  ks::report_file_size_limit_as_error();  // a save past `ulimit -f` fails with a message
  if (ks::Status isa = ks::check_isa_environment(); !isa) {
    std::fprintf(stderr, "kinesphere: %s\n", isa.error().message.c_str());
    return 2;
  }
  const auto options = ks::desktop::parse_options(argc, argv);
  if (!options) {
    std::fprintf(stderr, "kinesphere: %s\n%s", options.error().message.c_str(),
                 ks::desktop::usage());
    return 2;
  }
  if (options->help) {
    std::fputs(ks::desktop::usage(), stdout);
    return 0;
  }
  return ks::desktop::run_desktop(*options);
}

}  // namespace

// No exception leaves main: one that nothing else caught ends as a one-line error, exit 1.
int main(int argc, char** argv) {
  return ks::run_catching_escapes("kinesphere", [&] { return run_program(argc, argv); });
}
