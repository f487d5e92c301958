// `mtmr realize FILE [--json] [--svg PATH]`: the numeric stage on a scenario
// file.
//
// Example:
//   std::ostringstream out, err;
//   int status = mtmr::RunRealizeCommand("data/scenarios/fig1_obstacle.yaml",
//                                        /*json=*/false, "fig1.svg", out, err);
#ifndef MTMR_APPS_REALIZE_COMMAND_H_
#define MTMR_APPS_REALIZE_COMMAND_H_

#include <ostream>
#include <string>

namespace mtmr {

// Loads `scenario_path`, runs Realize with default options and prints a
// human report (or, with `json`, one JSON document: "status", "realized",
// "reason", "positions", "constraints", "symbolic", "summary") to `out`.
// When `svg_path` is not empty, writes RenderSvg's picture there atomically
// (a temporary file renamed into place).  Returns 0 when realized, 1 when not,
// 2 on invalid input (error.ToString() on `err`, no file written) or when the
// SVG cannot be written.
int RunRealizeCommand(const std::string& scenario_path, bool json,
                      const std::string& svg_path, std::ostream& out,
                      std::ostream& err);

}  // namespace mtmr

#endif  // MTMR_APPS_REALIZE_COMMAND_H_
