#include "app/cli/command_steps.h"

#include <cstdio>

#include "app/cli/command_table.h"

namespace ks::cli {

Failure usage_failure(const std::string& command, const std::string& message) {
  return {2, "kinesphere-cli " + command + ": " + message};
}

Failure usage_line_failure(const std::string& command) {
  return usage_failure(command, std::string("usage: ") + command_usage(command));
}

Failure command_failure(const std::string& command, const std::string& message) {
  return {1, "kinesphere-cli " + command + ": " + message};
}

Failure file_failure(const std::string& message) {
  return {1, message};
}

int report_failure(const Failure& failure) {
  std::fprintf(stderr, "%s\n", failure.message.c_str());
  return failure.exit_code;
}

}  // namespace ks::cli
