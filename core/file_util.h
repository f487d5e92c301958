// Writing output files so that nothing half-written is left behind, and
// running a plotting script.  Internal: used by the CLI, the experiments and
// the simulation's outputs; not part of the installed API.
#ifndef MTMR_CORE_FILE_UTIL_H_
#define MTMR_CORE_FILE_UTIL_H_

#include <string>
#include <utility>
#include <vector>

namespace mtmr {
namespace internal {

// Writes `text` to `path` through a temporary file next to it, renamed into
// place.  False and *error (when given) if it cannot; then no temporary file
// remains and `path` is untouched.
//   std::string error;
//   if (!WriteFileAtomically("out/witness.json", text, &error)) Report(error);
bool WriteFileAtomically(const std::string& path, const std::string& text, std::string* error);

// Writes every (path, text) of `files` to a temporary file first and renames
// them only when all are written, so that a failure while writing leaves none
// of them changed.  False and *error (when given) on the first failure.
bool WriteFilesAtomically(const std::vector<std::pair<std::string, std::string>>& files,
                          std::string* error);

// Runs `python script arguments...` and waits for it.  True when the script
// exits 0.  Otherwise false, and *message says why, starting "plot skipped:"
// and ending "(the CSV is written)": the interpreter is not executable, the
// script is not readable (`script_hint`, when not empty, is added, e.g. the
// environment variable that names the script), the script reports that
// matplotlib is missing (exit status 3), or it fails (its status is given).
bool RunPlotScript(const std::string& python, const std::string& script,
                   const std::vector<std::string>& arguments, const std::string& script_hint,
                   std::string* message);

}  // namespace internal
}  // namespace mtmr

#endif  // MTMR_CORE_FILE_UTIL_H_
