// Running many mission files and the table (include/mtmr/mission.h,
// docs/missions.md "The batch").
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>
#include <thread>

#include "core/file_util.h"
#include "core/yaml_input.h"
#include "mtmr/mission.h"

namespace mtmr {
namespace sim {
namespace {

// A minimal rest of a simulation file, appended to a controller file to have
// its keys checked (and located) by the normal parser.
constexpr const char* kSkeleton =
    "\nsimulation:\n  area: {min: [0, 0], max: [1, 1]}\n"
    "vehicles: [{id: x, controlled: false, start: [0, 0]}]\n";

// Checks the override: a mapping whose only key is `controller` (a
// mapping), whose keys the simulation parser accepts.  Returns its
// controller node, or nullopt and *error.
std::optional<YAML::Node> ControllerOverride(const BatchOptions& options, Error* error) {
  const std::string& file =
      options.controller_file.empty() ? "controller" : options.controller_file;
  try {
    const internal::YamlReader reader(file);
    const YAML::Node root = reader.Parse(options.controller_yaml);
    reader.ExpectMap(root, "the controller file");
    reader.ExpectKeys(root, {"controller"}, "the controller file");
    const YAML::Node controller = reader.Require(root, "controller", "the controller file");
    reader.ExpectMap(controller, "controller");
    // Block style: the normal parser reads it with the skeleton after it, so
    // its errors keep this file's lines.
    const size_t first = options.controller_yaml.find_first_not_of(" \t\r\n");
    if (first != std::string::npos && options.controller_yaml[first] != '{') {
      if (!ParseSimulationConfig(options.controller_yaml + kSkeleton, file, error))
        return std::nullopt;
    }
    return controller;
  } catch (const internal::InputError& failure) {
    *error = failure.error;
  } catch (const YAML::Exception& e) {
    *error = Error{{file, e.mark.line + 1, e.mark.column + 1}, e.msg};
  }
  return std::nullopt;
}

double Median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

std::string F(double v, int decimals) {
  if (!std::isfinite(v)) return "";
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  std::string text = buffer;
  if (text.find_first_not_of("-0.") == std::string::npos && text[0] == '-') text.erase(0, 1);
  return text;
}

// The held fraction of the first task of `type` (0 when there is none).
double Held(const RunSummary& summary, const std::string& type) {
  for (const TaskHeld& t : summary.tasks)
    if (t.type == type) return t.held_fraction();
  return 0.0;
}

// The monitoring tasks of one run: accepted ones (accepted_at set), those
// among them that held kMonitorGoal, and the intruders' ticks.
struct MonitorCounts {
  int accepted = 0, held = 0, monitorable = 0, monitored = 0;
};

MonitorCounts CountMonitors(const RunSummary& summary) {
  MonitorCounts counts;
  for (const TaskHeld& t : summary.tasks)
    if (t.type == "monitor" && t.accepted_at) {
      ++counts.accepted;
      counts.held += t.held_fraction() >= MissionTable::kMonitorGoal;
    }
  for (const IntruderCoverage& c : summary.intruders) {
    counts.monitorable += c.monitorable_ticks;
    counts.monitored += c.monitored_ticks;
  }
  return counts;
}

}  // namespace

bool BatchOptions::IsValid(std::string* error) const {
  if (jobs < 1) {
    if (error) *error = "jobs must be >= 1";
    return false;
  }
  return simulation.IsValid(error);
}

bool operator==(const MissionRun& a, const MissionRun& b) {
  return a.file == b.file && a.name == b.name && a.summary == b.summary;
}

std::ostream& operator<<(std::ostream& os, const MissionRun& run) {
  return os << run.name << "\n" << run.summary;
}

std::optional<SimulationConfig> LoadMission(const std::string& path, const BatchOptions& options,
                                            Error* error) {
  assert(error != nullptr);
  std::optional<SimulationConfig> config = LoadSimulationConfig(path, error);
  if (!config || options.controller_yaml.empty()) return config;
  const std::optional<YAML::Node> controller = ControllerOverride(options, error);
  if (!controller) return std::nullopt;
  const std::optional<std::string> text = internal::ReadFile(path);
  if (!text) {
    *error = Error{{path, 0, 0}, "cannot read the file"};
    return std::nullopt;
  }
  YAML::Node root = YAML::Load(*text);
  YAML::Node merged = root["controller"];
  if (!merged.IsMap()) merged = YAML::Node(YAML::NodeType::Map);
  for (const auto& entry : *controller) merged[entry.first.as<std::string>()] = entry.second;
  root["controller"] = merged;
  YAML::Emitter out;
  out << root;
  config = ParseSimulationConfig(out.c_str(), path, error);
  if (!config) {
    error->location = {path, 0, 0};
    error->message = "with the controller of " + options.controller_file + ": " + error->message;
  }
  return config;
}

std::vector<std::string> MissionFiles(const std::string& directory, std::string* error) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_regular_file(directory, ec)) return {directory};
  std::vector<std::string> files;
  for (fs::directory_iterator it(directory, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().extension() == ".yaml" && it->is_regular_file())
      files.push_back(it->path().string());
  if (ec) {
    *error = "cannot read " + directory + ": " + ec.message();
    return {};
  }
  if (files.empty()) *error = directory + ": no .yaml files";
  std::sort(files.begin(), files.end());
  return files;
}

std::optional<std::vector<MissionRun>> RunMissions(const std::vector<std::string>& files,
                                                   const BatchOptions& options, Error* error) {
  assert(error != nullptr);
  std::string message;
  assert(options.IsValid(&message));
  std::vector<SimulationConfig> configs;
  for (const std::string& file : files) {
    std::optional<SimulationConfig> config = LoadMission(file, options, error);
    if (!config) return std::nullopt;
    configs.push_back(std::move(*config));
  }
  std::vector<MissionRun> runs(files.size());
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t i = next++; i < files.size(); i = next++) {
      const SimulationResult result = RunSimulation(configs[i], options.simulation);
      runs[i].file = files[i];
      runs[i].name = std::filesystem::path(files[i]).stem().string();
      runs[i].summary = Summarize(configs[i], result.ticks);
    }
  };
  const int jobs = std::min<int>(options.jobs, static_cast<int>(files.size()));
  std::vector<std::thread> threads;
  for (int j = 1; j < jobs; ++j) threads.emplace_back(work);
  work();
  for (std::thread& t : threads) t.join();
  return runs;
}

double MissionTable::coverage() const {
  return monitorable_ticks > 0 ? static_cast<double>(monitored_ticks) / monitorable_ticks : 0.0;
}

bool operator==(const MissionTable& a, const MissionTable& b) {
  return a.missions == b.missions && a.escort_held == b.escort_held &&
         a.escort_median == b.escort_median && a.escort_worst == b.escort_worst &&
         a.relay_held == b.relay_held && a.relay_median == b.relay_median &&
         a.relay_worst == b.relay_worst && a.monitors_accepted == b.monitors_accepted &&
         a.monitors_held == b.monitors_held && a.monitorable_ticks == b.monitorable_ticks &&
         a.monitored_ticks == b.monitored_ticks && a.close_missions == b.close_missions &&
         a.closest == b.closest;
}

MissionTable Tabulate(const std::vector<MissionRun>& runs) {
  MissionTable table;
  table.missions = static_cast<int>(runs.size());
  table.closest = std::numeric_limits<double>::infinity();
  std::vector<double> escort, relay;
  for (const MissionRun& run : runs) {
    const RunSummary& s = run.summary;
    escort.push_back(Held(s, "centroid"));
    relay.push_back(Held(s, "relay"));
    table.escort_held += escort.back() >= MissionTable::kHeldGoal;
    table.relay_held += relay.back() >= MissionTable::kHeldGoal;
    const MonitorCounts counts = CountMonitors(s);
    table.monitors_accepted += counts.accepted;
    table.monitors_held += counts.held;
    table.monitorable_ticks += counts.monitorable;
    table.monitored_ticks += counts.monitored;
    if (const auto& c = s.closest_aircraft_approach) {
      table.close_missions += c->clearance < MissionTable::kCloseClearance;
      table.closest = std::min(table.closest, c->clearance);
    }
  }
  table.escort_median = Median(escort);
  table.relay_median = Median(relay);
  table.escort_worst = escort.empty() ? 0.0 : *std::min_element(escort.begin(), escort.end());
  table.relay_worst = relay.empty() ? 0.0 : *std::min_element(relay.begin(), relay.end());
  return table;
}

std::ostream& operator<<(std::ostream& os, const MissionTable& t) {
  os << "| missions | escort held >= 0.90 (count, median, worst) | relay held >= 0.90 (count, "
        "median, worst) | accepted monitoring tasks held >= 0.85 | monitoring coverage "
        "(monitored / monitorable ticks) | closer than radii + 10 m (missions; closest) |\n"
     << "|---|---|---|---|---|---|\n"
     << "| " << t.missions << " | " << t.escort_held << " of " << t.missions << ", "
     << F(t.escort_median, 3) << ", " << F(t.escort_worst, 3) << " | " << t.relay_held << " of "
     << t.missions << ", " << F(t.relay_median, 3) << ", " << F(t.relay_worst, 3) << " | "
     << t.monitors_held << " of " << t.monitors_accepted << " | " << F(t.coverage(), 3) << " ("
     << t.monitored_ticks << " / " << t.monitorable_ticks << ") | " << t.close_missions << "; "
     << (std::isfinite(t.closest) ? F(t.closest, 1) + " m" : "none") << " |\n";
  return os;
}

std::string MissionTableCsv(const MissionTable& t) {
  std::ostringstream os;
  os << "missions,escort_held,escort_median,escort_worst,relay_held,relay_median,relay_worst,"
        "monitors_accepted,monitors_held,monitorable_ticks,monitored_ticks,coverage,"
        "close_missions,closest\n"
     << t.missions << "," << t.escort_held << "," << F(t.escort_median, 4) << ","
     << F(t.escort_worst, 4) << "," << t.relay_held << "," << F(t.relay_median, 4) << ","
     << F(t.relay_worst, 4) << "," << t.monitors_accepted << "," << t.monitors_held << ","
     << t.monitorable_ticks << "," << t.monitored_ticks << "," << F(t.coverage(), 4) << ","
     << t.close_missions << "," << F(t.closest, 2) << "\n";
  return os.str();
}

std::string MissionRunsCsv(const std::vector<MissionRun>& runs) {
  std::ostringstream os;
  os << "mission,escort,relay,monitors_accepted,monitors_held,monitorable_ticks,monitored_ticks,"
        "closest,closest_between,closest_time\n";
  for (const MissionRun& run : runs) {
    const RunSummary& s = run.summary;
    const MonitorCounts c = CountMonitors(s);
    os << run.name << "," << F(Held(s, "centroid"), 4) << "," << F(Held(s, "relay"), 4) << ","
       << c.accepted << "," << c.held << "," << c.monitorable << "," << c.monitored << ",";
    if (const auto& a = s.closest_aircraft_approach)
      os << F(a->clearance, 2) << "," << a->first << "-" << a->second << "," << F(a->time, 1);
    else
      os << ",,";
    os << "\n";
  }
  return os.str();
}

}  // namespace sim
}  // namespace mtmr
