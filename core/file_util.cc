#include "core/file_util.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

extern char** environ;

namespace mtmr {
namespace internal {
namespace {

std::string TemporaryName(const std::string& path) {
  return path + ".tmp." + std::to_string(static_cast<long>(::getpid()));
}

// Writes `text` to `temporary`; on failure removes it.
bool WriteTemporary(const std::string& temporary, const std::string& text, std::string* error) {
  std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
  if (!file) {
    if (error) *error = "cannot write " + temporary + ": " + std::strerror(errno);
    return false;
  }
  file << text;
  file.flush();
  if (!file) {
    if (error) *error = "cannot write " + temporary;
    file.close();
    std::remove(temporary.c_str());
    return false;
  }
  return true;
}

}  // namespace

bool WriteFileAtomically(const std::string& path, const std::string& text, std::string* error) {
  return WriteFilesAtomically({{path, text}}, error);
}

bool WriteFilesAtomically(const std::vector<std::pair<std::string, std::string>>& files,
                          std::string* error) {
  auto remove_temporaries = [&files] {
    for (const auto& file : files) std::remove(TemporaryName(file.first).c_str());
  };
  for (const auto& [path, text] : files) {
    if (!WriteTemporary(TemporaryName(path), text, error)) {
      remove_temporaries();
      return false;
    }
  }
  for (const auto& file : files) {
    const std::string temporary = TemporaryName(file.first);
    if (std::rename(temporary.c_str(), file.first.c_str()) != 0) {
      if (error)
        *error = "cannot rename " + temporary + " to " + file.first + ": " + std::strerror(errno);
      remove_temporaries();
      return false;
    }
  }
  return true;
}

bool RunPlotScript(const std::string& python, const std::string& script,
                   const std::vector<std::string>& arguments, const std::string& script_hint,
                   std::string* message) {
  if (::access(python.c_str(), X_OK) != 0) {
    *message = "plot skipped: " + python + " is not available (the CSV is written)";
    return false;
  }
  if (script.empty() || ::access(script.c_str(), R_OK) != 0) {
    *message = "plot skipped: the plot script '" + script + "' is not readable (" +
               (script_hint.empty() ? "" : script_hint + "; ") + "the CSV is written)";
    return false;
  }
  std::vector<std::string> args = {python, script};
  args.insert(args.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = ::posix_spawn(&pid, python.c_str(), nullptr, nullptr, argv.data(), environ);
  if (spawned != 0) {
    *message = "plot skipped: cannot run " + python + ": " + std::strerror(spawned);
    return false;
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      *message = "plot skipped: waiting for the plot script failed";
      return false;
    }
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return true;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 3) {
    *message = "plot skipped: matplotlib is not available to " + python + " (the CSV is written)";
  } else {
    *message = "plot skipped: the plot script failed (status " +
               std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
               "; the CSV is written)";
  }
  return false;
}

}  // namespace internal
}  // namespace mtmr
