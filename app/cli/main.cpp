// kinesphere-cli: every non-interactive capability of Kinesphere, for scripts and tests.

#include <cstdio>
#include <string>

#include "app/cli/command_table.h"
#include "core/base/atomic_file.h"
#include "core/base/cpu_isa.h"
#include "core/base/escaped_exception.h"

namespace {

int run_cli(int argc, char** argv) {
  using ks::cli::print_usage;
  ks::report_file_size_limit_as_error();  // a save past `ulimit -f` fails with a message
  if (ks::Status isa = ks::check_isa_environment(); !isa) {
    std::fprintf(stderr, "kinesphere-cli: %s\n", isa.error().message.c_str());
    return 2;
  }
  if (argc < 2) {
    print_usage(stderr);
    return 2;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    print_usage(stdout);
    return 0;
  }
  for (const ks::cli::Command& c : ks::cli::commands()) {
    if (name == c.name) return c.run(ks::cli::Args(argv + 2, argv + argc));
  }
  std::fprintf(stderr, "kinesphere-cli: unknown command '%s'\n", name.c_str());
  print_usage(stderr);
  return 2;
}

}  // namespace

// No exception leaves main: one that nothing else caught ends as a one-line error, exit 1.
int main(int argc, char** argv) {
  return ks::run_catching_escapes("kinesphere-cli", [&] { return run_cli(argc, argv); });
}
