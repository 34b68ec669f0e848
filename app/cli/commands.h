#pragma once
// The subcommands of kinesphere-cli. Each one lives in its own <name>_command.cpp, parses its
// own arguments and returns the process exit code (0 success, 1 error, 2 usage error).

#include <string>
#include <vector>

namespace ks::cli {

using Args = std::vector<std::string>;

int info_command(const Args& args);
int analyze_command(const Args& args);
int candidates_command(const Args& args);
int distance_command(const Args& args);
int features_command(const Args& args);
int convert_command(const Args& args);
int eval_command(const Args& args);
int graph_command(const Args& args);
int synth_command(const Args& args);
int export_command(const Args& args);
int beats_command(const Args& args);
int clicks_command(const Args& args);

}  // namespace ks::cli
