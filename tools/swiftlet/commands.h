// Subcommands of the `swiftlet` command-line tool, one registration function each.
#pragma once

#include <CLI/CLI.hpp>

namespace swiftlet::cli {

void add_params_command(CLI::App& app);
void add_ahrs_eval_command(CLI::App& app);

}  // namespace swiftlet::cli
