#include <iostream>

#include "tools/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"ltsim: a physics-simulated testbed for two-sensor lead-through programming"};
  app.require_subcommand(1);
  int exit_code = ltsim::tools::kExitOk;
  ltsim::tools::add_run_command(app, &exit_code);
  ltsim::tools::add_batch_command(app, &exit_code);
  ltsim::tools::add_merge_command(app, &exit_code);
  ltsim::tools::add_replay_command(app, &exit_code);
  ltsim::tools::add_plot_command(app, &exit_code);
  ltsim::tools::add_regress_command(app, &exit_code);
  ltsim::tools::add_render_command(app, &exit_code);
  ltsim::tools::add_report_command(app, &exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : ltsim::tools::kExitBadInput;
  }
  return exit_code;
}
