#pragma once
// The table of kinesphere-cli's commands: name, usage and what each does. It is the one place a
// usage string is written; `kinesphere-cli --help` lists it and every command's usage error
// quotes its own line (the README's "Command line" table shows the same options).

#include <cstdio>
#include <span>
#include <string>

#include "app/cli/commands.h"

namespace ks::cli {

/// One subcommand.
struct Command {
  /// The name typed after kinesphere-cli.
  const char* name;
  /// Its arguments and options, starting with the name ("graph LIB.ksa [--json]").
  const char* usage;
  /// What it does, in a few words.
  const char* summary;
  /// Runs it on the arguments after the name; returns the exit code.
  int (*run)(const Args&);
};

/// Every command, in the order --help lists them.
std::span<const Command> commands();

/// The usage of command `name` ("" for an unknown name).
const char* command_usage(const std::string& name);

/// Prints the usage of kinesphere-cli with every command.
void print_usage(std::FILE* out);

}  // namespace ks::cli
