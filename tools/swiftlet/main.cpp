// swiftlet: the command-line front door (simulator, link, ground station and tools register
// their subcommands here as they arrive).
#include <CLI/CLI.hpp>

#include "commands.h"

#ifndef SWIFTLET_VERSION
#define SWIFTLET_VERSION "dev"
#endif

int main(int argc, char** argv) {
  CLI::App app{"Swiftlet: open quadcopter flight stack for the ESP32-S3, simulator and ground station"};
  app.set_version_flag("--version", std::string("swiftlet ") + SWIFTLET_VERSION);
  app.require_subcommand(1);
  swiftlet::cli::add_params_command(app);
  swiftlet::cli::add_ahrs_eval_command(app);
  swiftlet::cli::add_sim_commands(app);
  swiftlet::cli::add_experiment_command(app);
  swiftlet::cli::add_link_commands(app);
  swiftlet::cli::add_link_bench_command(app);
  swiftlet::cli::add_video_bench_command(app);
  swiftlet::cli::add_video_commands(app);
  swiftlet::cli::add_gcs_command(app);
  swiftlet::cli::add_pair_command(app);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
