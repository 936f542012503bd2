// ltsim replay: the command line of tools/harness/replay.h.

#include <iostream>
#include <memory>

#include "tools/cli/commands.h"
#include "tools/harness/replay.h"

namespace ltsim::tools {

void add_replay_command(CLI::App& app, int* exit_code) {
  auto options = std::make_shared<ReplayOptions>();
  CLI::App* command = app.add_subcommand(
      "replay", "run a controller over recorded forces (CSV) and write every state (CSV)");
  command->add_option("--controller", options->controller, "fmod, impedance or contact_frame_fmod")
      ->required()
      ->check(CLI::IsMember({"fmod", "impedance", "contact_frame_fmod"}));
  command->add_option("--params", options->params_file,
                      "YAML mapping of parameter names to values (default: the thesis values)");
  command->add_option("--rotational-params", options->rotational_params_file,
                      "YAML mapping of controller.rotational's parameters, for an input with torques "
                      "(default: the rotational defaults)");
  command->add_option("--input", options->input_file,
                      "CSV t,f_switch,F1x,F1y,F1z,F2x,F2y,F2z[,px,py,pz]; with the TCP position the whole loop")
      ->required();
  command->add_option("--output", options->output_file, "CSV of every state, written on success")
      ->required();
  command->callback([options, exit_code] { *exit_code = replay(*options, std::cerr); });
}

}  // namespace ltsim::tools
