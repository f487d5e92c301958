// Subcommands register themselves: each apps/*_command.cc defines a function
// that adds its subcommand to the CLI11 app, and registers it with a static
// CommandRegistration.  mtmr.cc calls AddRegisteredCommands once.
//
//   namespace { void AddFoo(CLI::App& app, int* status) { ... } }
//   static const mtmr::CommandRegistration kFoo("foo", &AddFoo);
#ifndef MTMR_APPS_COMMANDS_H_
#define MTMR_APPS_COMMANDS_H_

#include <CLI/CLI.hpp>

namespace mtmr {

// Adds one subcommand; the subcommand's callback stores its exit status in
// *status (0 success, 1 negative answer, 2 invalid input or usage).
using AddCommandFunction = void (*)(CLI::App& app, int* status);

struct CommandRegistration {
  CommandRegistration(const char* name, AddCommandFunction add);
};

// Adds every registered subcommand, in name order (deterministic help text).
void AddRegisteredCommands(CLI::App& app, int* status);

}  // namespace mtmr

#endif  // MTMR_APPS_COMMANDS_H_
