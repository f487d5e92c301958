#include "apps/realize_command.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <unistd.h>

#include "apps/commands.h"
#include "core/file_util.h"
#include "mtmr/check.h"
#include "mtmr/realize.h"
#include "mtmr/scenario.h"
#include "render/svg.h"

namespace mtmr {
namespace {

nlohmann::json Number(double value) {
  if (!std::isfinite(value)) return nullptr;
  return value;
}

nlohmann::json ToJson(const Realization& r, const RealizeSummary& summary) {
  nlohmann::json doc;
  doc["status"] = RealizeStatusName(r.status);
  doc["realized"] = r.realized();
  doc["reason"] = r.reason;
  doc["certificate"] = r.certificate;
  doc["certificate_constraints"] = r.certificate_constraints;
  nlohmann::json positions = nlohmann::json::object();
  for (const auto& [id, p] : r.positions) {
    positions[id] = {Number(p.x), Number(p.y)};
  }
  doc["positions"] = positions;
  nlohmann::json constraints = nlohmann::json::array();
  for (const ConstraintReport& c : r.constraints) {
    constraints.push_back({{"task", c.task},
                           {"kind", c.kind},
                           {"satisfied", c.satisfied},
                           {"margin", Number(c.margin)},
                           {"detail", c.detail}});
  }
  doc["constraints"] = constraints;
  doc["violated"] = r.ViolatedConstraints();
  nlohmann::json symbolic;
  if (r.symbolic) {
    symbolic["verdict"] = VerdictName(*r.symbolic);
    symbolic["compatible"] = *r.symbolic == Verdict::kCompatible;
  } else {
    symbolic["verdict"] = nullptr;
  }
  symbolic["cross_check"] = CrossCheckName(r.cross_check);
  symbolic["detail"] = r.cross_check_detail;
  doc["symbolic"] = symbolic;
  // Deterministic statistics only (no wall time).
  doc["summary"] = {{"starts_tried", summary.starts_tried},
                    {"solves", summary.solves},
                    {"iterations", summary.iterations},
                    {"final_cost", Number(summary.final_cost)},
                    {"linear_solver", summary.linear_solver},
                    {"starts_by_origin", summary.starts_by_origin},
                    {"stopped_by", summary.stopped_by}};
  return doc;
}

void AddRealize(CLI::App& app, int* status) {
  CLI::App* command = app.add_subcommand(
      "realize",
      "find robot positions that satisfy every task in the environment");
  struct Arguments {
    std::string file;
    std::string svg;
    bool json = false;
  };
  auto arguments = std::make_shared<Arguments>();
  command->add_option("FILE", arguments->file, "scenario file (YAML)")
      ->required();
  command->add_flag("--json", arguments->json, "print a JSON document");
  command->add_option("--svg", arguments->svg,
                      "also write a picture of the result to this SVG file");
  command->callback([arguments, status] {
    *status = RunRealizeCommand(arguments->file, arguments->json,
                                arguments->svg, std::cout, std::cerr);
  });
}

const CommandRegistration kRealize("realize", &AddRealize);

}  // namespace

int RunRealizeCommand(const std::string& scenario_path, bool json,
                      const std::string& svg_path, std::ostream& out,
                      std::ostream& err) {
  Error error;
  std::optional<Scenario> scenario = LoadScenario(scenario_path, &error);
  if (!scenario) {
    err << error.ToString() << "\n";
    return 2;
  }
  RealizeSummary summary;
  const Realization result = Realize(*scenario, RealizeOptions{}, &summary);
  if (result.status == RealizeStatus::kInvalidInput) {
    err << result.error.ToString() << "\n";
    return 2;
  }
  if (!svg_path.empty()) {
    std::string write_error;
    if (!internal::WriteFileAtomically(svg_path, RenderSvg(*scenario, result), &write_error)) {
      err << svg_path << ": " << write_error << "\n";
      return 2;
    }
  }
  if (json) {
    out << ToJson(result, summary).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  } else {
    out << scenario_path << ": " << RealizeStatusName(result.status) << "\n"
        << result << "solver: " << summary.BriefReport() << "\n";
  }
  return result.realized() ? 0 : 1;
}

}  // namespace mtmr
