#include "apps/commands.h"

namespace mtmr {

void AddCommands(CLI::App& app, int* status) {}

}  // namespace mtmr
