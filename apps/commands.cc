#include "apps/commands.h"

#include <map>
#include <string>

namespace mtmr {

namespace {
std::map<std::string, AddCommandFunction>& Registry() {
  static std::map<std::string, AddCommandFunction> registry;
  return registry;
}
}  // namespace

CommandRegistration::CommandRegistration(const char* name, AddCommandFunction add) {
  Registry().emplace(name, add);
}

void AddRegisteredCommands(CLI::App& app, int* status) {
  for (const auto& [name, add] : Registry()) add(app, status);
}

}  // namespace mtmr
