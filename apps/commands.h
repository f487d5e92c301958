// Subcommands beyond check and rules, each in its own apps/*_command.cc.
#ifndef MTMR_APPS_COMMANDS_H_
#define MTMR_APPS_COMMANDS_H_

#include <CLI/CLI.hpp>

namespace mtmr {

// Registers the remaining subcommands on `app`; each stores its exit status
// in *status when it runs.
void AddCommands(CLI::App& app, int* status);

}  // namespace mtmr

#endif  // MTMR_APPS_COMMANDS_H_
