#pragma once
// The three steps every larger command is made of: parse the arguments into a plain options
// struct, run the work on core into a plain report struct, print the report. A step that cannot
// go on returns a Failure: the one line the command prints on stderr and its exit code.

#include <string>
#include <variant>

#include "app/cli/commands.h"

namespace ks::cli {

/// Why a command stopped: the line it prints on stderr and its exit code (1 error, 2 usage).
struct Failure {
  /// The process exit code.
  int exit_code = 1;
  /// The whole line, as printed (without the line break).
  std::string message;
};

/// A step's value, or why it stopped.
template <class T>
using Outcome = std::variant<T, Failure>;

/// A usage error of `command`: "kinesphere-cli <command>: <message>", exit 2.
Failure usage_failure(const std::string& command, const std::string& message);

/// The usage error quoting the command's usage line from the command table, exit 2.
Failure usage_line_failure(const std::string& command);

/// An error of `command`: "kinesphere-cli <command>: <message>", exit 1.
Failure command_failure(const std::string& command, const std::string& message);

/// An error whose message names its file already (printed as it is), exit 1.
Failure file_failure(const std::string& message);

/// Prints the failure's line on stderr and returns its exit code.
int report_failure(const Failure& failure);

/// Runs parse → run → print; the first failure is printed and its exit code returned, else 0.
template <class Options, class Report>
int run_steps(const Args& args, Outcome<Options> (*parse)(const Args&),
              Outcome<Report> (*run)(const Options&),
              void (*print)(const Options&, const Report&)) {
  Outcome<Options> options = parse(args);
  if (const Failure* f = std::get_if<Failure>(&options)) return report_failure(*f);
  Outcome<Report> report = run(std::get<Options>(options));
  if (const Failure* f = std::get_if<Failure>(&report)) return report_failure(*f);
  print(std::get<Options>(options), std::get<Report>(report));
  return 0;
}

}  // namespace ks::cli
