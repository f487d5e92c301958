// Pictures and files of a run: Fig. 4 style snapshots, an animated SVG, the
// margins CSV and its plot (sim/plot_margins.py), written atomically.

#include <algorithm>
#include <cassert>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/file_util.h"
#include "mtmr/simulation.h"

namespace mtmr {
namespace sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kWidth = 960.0;  // pixels of the drawing area
constexpr double kPad = 20.0;
constexpr double kPanel = 190.0;  // text panel on the right

const char* const kPalette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

std::string F(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f", v);
  if (std::strcmp(buffer, "-0.0") == 0) return "0.0";
  return buffer;
}

std::string Escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

class Canvas {
 public:
  explicit Canvas(const Workspace& area) : area_(area) {
    scale_ = kWidth / (area.max.x - area.min.x);
    height_ = (area.max.y - area.min.y) * scale_ + 2 * kPad;
  }
  double X(double x) const { return kPad + (x - area_.min.x) * scale_; }
  double Y(double y) const { return kPad + (area_.max.y - y) * scale_; }
  std::string P(Vec2 p) const { return F(X(p.x)) + "," + F(Y(p.y)); }
  double L(double metres) const { return metres * scale_; }
  double width() const { return kWidth + 2 * kPad + kPanel; }
  double height() const { return std::max(height_, 360.0); }

  std::string Header(const std::string& title) const {
    std::ostringstream os;
    os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
       << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << F(width())
       << "\" height=\"" << F(height()) << "\" viewBox=\"0 0 " << F(width()) << " "
       << F(height()) << "\" font-family=\"sans-serif\">\n"
       << "<title>" << Escape(title) << "</title>\n"
       << "<rect x=\"0\" y=\"0\" width=\"" << F(width()) << "\" height=\"" << F(height())
       << "\" fill=\"#ffffff\"/>\n"
       << "<rect x=\"" << F(X(area_.min.x)) << "\" y=\"" << F(Y(area_.max.y)) << "\" width=\""
       << F(L(area_.max.x - area_.min.x)) << "\" height=\"" << F(L(area_.max.y - area_.min.y))
       << "\" fill=\"#f4f7f0\" stroke=\"#888888\"/>\n";
    return os.str();
  }

  // A scale bar of `metres` at the bottom left.
  std::string ScaleBar(double metres) const {
    const double x = X(area_.min.x) + 15, y = Y(area_.min.y) - 15;
    std::ostringstream os;
    os << "<path d=\"M" << F(x) << "," << F(y) << " h" << F(L(metres))
       << "\" stroke=\"#000000\" stroke-width=\"2\"/>\n"
       << "<text x=\"" << F(x) << "\" y=\"" << F(y - 5) << "\" font-size=\"11\">" << F(metres)
       << " m</text>\n";
    return os.str();
  }

 private:
  Workspace area_;
  double scale_ = 1.0;
  double height_ = 0.0;
};

std::string Colour(const SimulationConfig& config, int index) {
  const VehicleSpec& v = config.vehicles[index];
  if (!v.colour.empty()) return v.colour;
  return kPalette[index % (sizeof kPalette / sizeof kPalette[0])];
}

std::string Chevron(const std::string& colour) {
  return "<polygon points=\"11,0 -7,7 -3,0 -7,-7\" fill=\"" + colour +
         "\" stroke=\"#000000\" stroke-width=\"0.8\"/>";
}

std::string Obstacles(const SimulationConfig& config, const Canvas& c) {
  std::ostringstream os;
  for (const Obstacle& o : config.obstacles) {
    os << "<path fill=\"#9a9a9a\" fill-rule=\"evenodd\" stroke=\"#555555\" d=\"";
    auto ring = [&](const std::vector<Vec2>& points) {
      for (size_t i = 0; i < points.size(); ++i) os << (i ? " L" : "M") << c.P(points[i]);
      os << " Z ";
    };
    ring(o.polygon);
    for (const auto& h : o.holes) ring(h);
    os << "\"><title>" << Escape(o.id) << "</title></path>\n";
  }
  // Scripted routes, faint.
  for (const VehicleSpec& v : config.vehicles) {
    if (!v.route || v.route->waypoints.size() < 2) continue;
    os << "<polyline fill=\"none\" stroke=\"#b0b0b0\" stroke-dasharray=\"6,4\" points=\"";
    for (const Vec2& p : v.route->waypoints) os << c.P(p) << " ";
    os << "\"/>\n";
  }
  return os.str();
}

// The links a tick draws: monitor and relay sight lines, whether they hold.
struct Link {
  std::string key;  // "monitor-v5", "relay v8"
  std::string from, to;
  std::string colour;
  bool holds = true;
};

std::vector<Link> Links(const SimulationConfig& config, const Scenario& scenario,
                        const TickRecord& t) {
  std::vector<Link> links;
  auto holds = [&](const std::string& task, const std::string& pair) {
    for (const ConstraintReport& r : t.holds)
      if (r.task == task && r.detail == pair && !r.satisfied) return false;
    return true;
  };
  for (const Task& task : scenario.tasks) {
    const int robot = task.robots.empty() ? -1 : config.FindVehicle(task.robots[0]);
    if (task.type == TaskType::kMonitor) {
      links.push_back({task.id, task.robots[0], task.target, Colour(config, robot),
                       holds(task.id, task.robots[0] + "-" + task.target)});
    } else if (task.type == TaskType::kRelay) {
      for (const std::string& end : task.between)
        links.push_back({task.id + " " + end, task.robots[0], end, Colour(config, robot),
                         holds(task.id, task.robots[0] + "-" + end)});
    }
  }
  return links;
}

Vec2 PositionOf(const TickRecord& t, const std::string& id) {
  const EntityState* e = t.observed.Find(id);
  return e ? e->position : Vec2{};
}

}  // namespace

std::string SnapshotSvg(const SimulationConfig& config, const SimulationResult& result,
                        int index) {
  assert(index >= 0 && index < static_cast<int>(result.ticks.size()));
  const TickRecord& t = result.ticks[index];
  const Scenario& scenario = result.scenarios[index];
  const Canvas c(config.area);
  std::ostringstream os;
  os << c.Header("convoy simulation at t = " + F(t.time) + " s");
  os << Obstacles(config, c);
  // Trails: the last 30 s.
  const int first = std::max(0, index - static_cast<int>(std::lround(30.0 / config.time_step)));
  for (size_t v = 0; v < config.vehicles.size(); ++v) {
    std::string points;
    for (int k = first; k <= index; ++k) {
      const EntityState* e = result.ticks[k].observed.Find(config.vehicles[v].id);
      if (e) points += c.P(e->position) + " ";
    }
    if (!points.empty())
      os << "<polyline fill=\"none\" stroke=\"" << Colour(config, v)
         << "\" stroke-opacity=\"0.5\" stroke-width=\"1.2\" points=\"" << points << "\"/>\n";
  }
  // Ranges and tolerances.
  for (const Task& task : scenario.tasks) {
    const std::string colour = Colour(config, config.FindVehicle(task.robots[0]));
    if (task.type == TaskType::kMonitor) {
      const Vec2 p = PositionOf(t, task.target);
      os << "<circle cx=\"" << F(c.X(p.x)) << "\" cy=\"" << F(c.Y(p.y)) << "\" r=\""
         << F(c.L(*task.range)) << "\" fill=\"" << colour << "\" fill-opacity=\"0.06\" stroke=\""
         << colour << "\" stroke-dasharray=\"5,3\"/>\n";
    } else if (task.type == TaskType::kCentroid) {
      const Vec2 at = task.at_point ? *task.at_point : PositionOf(t, task.at_entity);
      os << "<circle cx=\"" << F(c.X(at.x)) << "\" cy=\"" << F(c.Y(at.y)) << "\" r=\""
         << F(c.L(*task.tolerance)) << "\" fill=\"none\" stroke=\"#333333\""
         << " stroke-dasharray=\"2,2\"/>\n";
      Vec2 mean{0, 0};
      for (const std::string& r : task.robots) mean = mean + PositionOf(t, r);
      mean = (1.0 / task.robots.size()) * mean;
      for (const std::string& r : task.robots)
        os << "<path d=\"M" << c.P(PositionOf(t, r)) << " L" << c.P(mean)
           << "\" stroke=\"#333333\" stroke-opacity=\"0.35\" stroke-width=\"0.8\"/>\n";
      os << "<path d=\"M" << F(c.X(mean.x) - 5) << "," << F(c.Y(mean.y)) << " h10 M"
         << F(c.X(mean.x)) << "," << F(c.Y(mean.y) - 5)
         << " v10\" stroke=\"#000000\" stroke-width=\"1.5\"><title>centroid of " << task.id
         << "</title></path>\n";
    } else if (task.type == TaskType::kRelay) {
      for (const std::string& end : task.between) {
        const Vec2 p = PositionOf(t, end);
        os << "<circle cx=\"" << F(c.X(p.x)) << "\" cy=\"" << F(c.Y(p.y)) << "\" r=\""
           << F(c.L(*task.range)) << "\" fill=\"none\" stroke=\"" << colour
           << "\" stroke-opacity=\"0.35\" stroke-dasharray=\"8,6\"/>\n";
      }
    }
  }
  // Sight lines.
  for (const Link& link : Links(config, scenario, t)) {
    os << "<path d=\"M" << c.P(PositionOf(t, link.from)) << " L" << c.P(PositionOf(t, link.to))
       << "\" stroke=\"" << (link.holds ? link.colour : "#e00000") << "\" stroke-width=\"1.5\""
       << (link.holds ? "" : " stroke-dasharray=\"4,3\"") << "><title>" << Escape(link.key)
       << (link.holds ? " holds" : " broken") << "</title></path>\n";
  }
  // Goals, then vehicles on top.
  for (size_t v = 0; v < config.vehicles.size(); ++v) {
    const auto it = t.goals.find(config.vehicles[v].id);
    if (it == t.goals.end()) continue;
    os << "<circle cx=\"" << F(c.X(it->second.x)) << "\" cy=\"" << F(c.Y(it->second.y))
       << "\" r=\"4\" fill=\"" << Colour(config, v) << "\" stroke=\"#000000\" stroke-width=\"0.5\">"
       << "<title>goal of " << config.vehicles[v].id << "</title></circle>\n";
  }
  for (size_t v = 0; v < config.vehicles.size(); ++v) {
    const EntityState* e = t.observed.Find(config.vehicles[v].id);
    if (!e) continue;
    const double degrees = -e->heading * 180.0 / kPi;
    os << "<g transform=\"translate(" << c.P(e->position) << ")\"><g transform=\"rotate("
       << F(degrees) << ")\">" << Chevron(Colour(config, v)) << "</g><text x=\"9\" y=\"-8\""
       << " font-size=\"13\" font-weight=\"bold\" fill=\"" << Colour(config, v) << "\">"
       << Escape(config.vehicles[v].id) << "</text></g>\n";
  }
  // The panel: time, tasks and who holds them, the verdict.
  double y = kPad + 14;
  const double x = kWidth + 2 * kPad + 4;
  auto line = [&](const std::string& text, const std::string& colour = "#000000",
                  int size = 12) {
    os << "<text x=\"" << F(x) << "\" y=\"" << F(y) << "\" font-size=\"" << size << "\" fill=\""
       << colour << "\">" << Escape(text) << "</text>\n";
    y += size + 5;
  };
  line("t = " + F(t.time) + " s", "#000000", 16);
  line("tasks:");
  for (const TaskStatus& s : t.tasks) {
    std::string who;
    for (const std::string& r : s.robots) who += (who.empty() ? "" : ",") + r;
    line("  " + s.id + ": " + (who.empty() ? "unassigned" : who));
  }
  line("realize: " + t.realize_status + (t.goals_kept ? " (goals kept)" : ""),
       t.goals_kept ? "#e00000" : "#000000");
  for (const std::string& v : t.violated) line("  violated " + v, "#e00000", 10);
  y += 6;
  line("chevron: vehicle, heading", "#555555", 10);
  line("dot: goal from realize()", "#555555", 10);
  line("dashed circle: range / tolerance", "#555555", 10);
  line("red dashed: broken link", "#555555", 10);
  os << c.ScaleBar(500.0);
  os << "</svg>\n";
  return os.str();
}

namespace {

// The frames of the animation (one per simulated second, or per tick when
// ticks are longer) and the SMIL timing attributes all its animations share.
struct AnimationClock {
  std::vector<int> frames;  // tick indices
  double span = 0.0;        // simulated seconds from the first frame to the last
  double duration = 0.0;    // seconds the animation plays
  std::string timing;       // dur, repeatCount and keyTimes
};

AnimationClock MakeAnimationClock(const SimulationConfig& config, const SimulationResult& result,
                                  double speedup) {
  AnimationClock clock;
  const int stride = std::max(1, static_cast<int>(std::lround(1.0 / config.time_step)));
  for (int k = 0; k < static_cast<int>(result.ticks.size()); k += stride) clock.frames.push_back(k);
  if (clock.frames.empty()) return clock;
  const std::vector<int>& frames = clock.frames;
  clock.span = result.ticks[frames.back()].time - result.ticks[frames.front()].time;
  clock.duration = std::max(clock.span / speedup, 1.0);
  std::string key_times;
  for (size_t i = 0; i < frames.size(); ++i) {
    const double f =
        clock.span > 0.0 ? (result.ticks[frames[i]].time - result.ticks[0].time) / clock.span : 0;
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.5f", frames.size() == 1 ? 0.0 : f);
    key_times += (i ? ";" : "") + std::string(buffer);
  }
  clock.timing = "dur=\"" + F(clock.duration) + "s\" repeatCount=\"indefinite\" keyTimes=\"" +
                 key_times + "\"";
  return clock;
}

// Links: one line per task end ever seen, hidden while absent, red while broken.
void AnimateLinks(const SimulationConfig& config, const SimulationResult& result,
                  const AnimationClock& clock, const Canvas& c, std::ostream& os) {
  const std::vector<int>& frames = clock.frames;
  const std::string& timing = clock.timing;
  std::vector<std::string> keys;
  std::map<std::string, std::string> colours;
  std::vector<std::map<std::string, Link>> per_frame;
  for (int k : frames) {
    std::map<std::string, Link> links;
    for (const Link& l : Links(config, result.scenarios[k], result.ticks[k])) {
      if (!colours.count(l.key)) {
        keys.push_back(l.key);
        colours[l.key] = l.colour;
      }
      links[l.key] = l;
    }
    per_frame.push_back(links);
  }
  for (const std::string& key : keys) {
    std::string x1, y1, x2, y2, opacity, stroke;
    Vec2 last_a, last_b;
    for (size_t i = 0; i < frames.size(); ++i) {
      const auto it = per_frame[i].find(key);
      const bool on = it != per_frame[i].end();
      if (on) {
        last_a = PositionOf(result.ticks[frames[i]], it->second.from);
        last_b = PositionOf(result.ticks[frames[i]], it->second.to);
      }
      const std::string sep = i ? ";" : "";
      x1 += sep + F(c.X(last_a.x));
      y1 += sep + F(c.Y(last_a.y));
      x2 += sep + F(c.X(last_b.x));
      y2 += sep + F(c.Y(last_b.y));
      opacity += sep + (on ? "1" : "0");
      stroke += sep + (on && !it->second.holds ? "#e00000" : colours[key]);
    }
    os << "<line stroke-width=\"1.5\" stroke=\"" << colours[key] << "\">"
       << "<title>" << Escape(key) << "</title>"
       << "<animate attributeName=\"x1\" values=\"" << x1 << "\" " << timing << "/>"
       << "<animate attributeName=\"y1\" values=\"" << y1 << "\" " << timing << "/>"
       << "<animate attributeName=\"x2\" values=\"" << x2 << "\" " << timing << "/>"
       << "<animate attributeName=\"y2\" values=\"" << y2 << "\" " << timing << "/>"
       << "<animate attributeName=\"opacity\" calcMode=\"discrete\" values=\"" << opacity << "\" "
       << timing << "/>"
       << "<animate attributeName=\"stroke\" calcMode=\"discrete\" values=\"" << stroke << "\" "
       << timing << "/></line>\n";
  }
}

// Goals: a dot per controlled vehicle (its position while it has none).
void AnimateGoals(const SimulationConfig& config, const SimulationResult& result,
                  const AnimationClock& clock, const Canvas& c, std::ostream& os) {
  const std::vector<int>& frames = clock.frames;
  for (size_t v = 0; v < config.vehicles.size(); ++v) {
    if (!config.vehicles[v].controlled) continue;
    std::string cx, cy;
    for (size_t i = 0; i < frames.size(); ++i) {
      const auto it = result.ticks[frames[i]].goals.find(config.vehicles[v].id);
      const Vec2 g = it != result.ticks[frames[i]].goals.end()
                         ? it->second
                         : PositionOf(result.ticks[frames[i]], config.vehicles[v].id);
      cx += (i ? ";" : "") + F(c.X(g.x));
      cy += (i ? ";" : "") + F(c.Y(g.y));
    }
    os << "<circle r=\"4\" fill=\"" << Colour(config, v) << "\" stroke=\"#000000\""
       << " stroke-width=\"0.5\"><animate attributeName=\"cx\" values=\"" << cx << "\" "
       << clock.timing << "/><animate attributeName=\"cy\" values=\"" << cy << "\" "
       << clock.timing << "/></circle>\n";
  }
}

// Vehicles: translate and (unwrapped) rotate, hidden while absent.
void AnimateVehicles(const SimulationConfig& config, const SimulationResult& result,
                     const AnimationClock& clock, const Canvas& c, std::ostream& os) {
  const std::vector<int>& frames = clock.frames;
  const std::string& timing = clock.timing;
  for (size_t v = 0; v < config.vehicles.size(); ++v) {
    std::string translate, rotate, opacity;
    double previous = 0.0, unwrapped = 0.0;
    Vec2 last = config.vehicles[v].start;
    for (size_t i = 0; i < frames.size(); ++i) {
      const EntityState& e = result.ticks[frames[i]].observed.entities[v];
      if (e.present) last = e.position;
      if (i == 0) {
        unwrapped = e.heading;
      } else {
        double d = e.heading - previous;
        while (d > kPi) d -= 2 * kPi;
        while (d < -kPi) d += 2 * kPi;
        unwrapped += d;
      }
      previous = e.heading;
      const std::string sep = i ? ";" : "";
      translate += sep + F(c.X(last.x)) + "," + F(c.Y(last.y));
      rotate += sep + F(-unwrapped * 180.0 / kPi);
      opacity += sep + (e.present ? "1" : "0");
    }
    os << "<g><animateTransform attributeName=\"transform\" type=\"translate\" values=\""
       << translate << "\" " << timing << "/>"
       << "<animate attributeName=\"opacity\" calcMode=\"discrete\" values=\"" << opacity << "\" "
       << timing << "/><g><animateTransform attributeName=\"transform\" type=\"rotate\" values=\""
       << rotate << "\" " << timing << "/>" << Chevron(Colour(config, v)) << "</g>"
       << "<text x=\"9\" y=\"-8\" font-size=\"13\" font-weight=\"bold\" fill=\""
       << Colour(config, v) << "\">" << Escape(config.vehicles[v].id) << "</text></g>\n";
  }
}

// A progress bar (SMIL cannot animate text) and the legend.
void AnimationLegend(const AnimationClock& clock, double speedup, std::ostream& os) {
  const double x = kWidth + 2 * kPad + 4;
  os << "<text x=\"" << F(x) << "\" y=\"" << F(kPad + 14) << "\" font-size=\"14\">"
     << F(clock.span) << " s at " << F(speedup) << "x</text>\n"
     << "<rect x=\"" << F(x) << "\" y=\"" << F(kPad + 22) << "\" width=\"160\" height=\"8\""
     << " fill=\"none\" stroke=\"#000000\"/>\n"
     << "<rect x=\"" << F(x) << "\" y=\"" << F(kPad + 22) << "\" height=\"8\" fill=\"#1f77b4\">"
     << "<animate attributeName=\"width\" values=\"0;160\" dur=\"" << F(clock.duration)
     << "s\" repeatCount=\"indefinite\"/></rect>\n";
  double y = kPad + 50;
  for (const char* text :
       {"chevron: vehicle, heading", "dot: goal from realize()", "line: monitor / relay link",
        "red: link broken"}) {
    os << "<text x=\"" << F(x) << "\" y=\"" << F(y) << "\" font-size=\"10\" fill=\"#555555\">"
       << text << "</text>\n";
    y += 15;
  }
}

}  // namespace

std::string AnimationSvg(const SimulationConfig& config, const SimulationResult& result,
                         double speedup) {
  assert(speedup > 0.0);
  const Canvas c(config.area);
  const AnimationClock clock = MakeAnimationClock(config, result, speedup);
  if (clock.frames.empty()) return "";
  std::ostringstream os;
  os << c.Header("convoy simulation, animated (" + F(speedup) + "x)");
  os << Obstacles(config, c);
  AnimateLinks(config, result, clock, c, os);
  AnimateGoals(config, result, clock, c, os);
  AnimateVehicles(config, result, clock, c, os);
  AnimationLegend(clock, speedup, os);
  os << c.ScaleBar(500.0) << "</svg>\n";
  return os.str();
}

std::string MarginsCsv(const SimulationResult& result) {
  std::vector<std::string> keys;
  std::set<std::string> known;
  for (const TickRecord& t : result.ticks)
    for (const ConstraintReport& r : t.holds) {
      if (r.kind == "separation") continue;
      const std::string key = r.task + "/" + r.kind + " " + r.detail;
      if (known.insert(key).second) keys.push_back(key);
    }
  std::ostringstream os;
  os << "time";
  for (const std::string& k : keys) os << "," << k;
  os << ",separation\n";
  char buffer[32];
  for (const TickRecord& t : result.ticks) {
    std::map<std::string, double> values;
    double separation = std::numeric_limits<double>::infinity();
    for (const ConstraintReport& r : t.holds) {
      if (r.kind == "separation") {
        separation = std::min(separation, r.margin);
      } else {
        values[r.task + "/" + r.kind + " " + r.detail] = r.margin;
      }
    }
    std::snprintf(buffer, sizeof buffer, "%.2f", t.time);
    os << buffer;
    for (const std::string& k : keys) {
      os << ",";
      const auto it = values.find(k);
      if (it == values.end()) continue;
      if (!std::isfinite(it->second)) {
        os << "inf";
        continue;
      }
      std::snprintf(buffer, sizeof buffer, "%.3f", it->second);
      os << (std::strcmp(buffer, "-0.000") == 0 ? "0.000" : buffer);
    }
    os << ",";
    if (std::isfinite(separation)) {
      std::snprintf(buffer, sizeof buffer, "%.3f", separation);
      os << buffer;
    }
    os << "\n";
  }
  return os.str();
}

namespace {

// Runs the plot script; false and *message when skipped.
bool RunPlot(const OutputOptions& options, const std::string& csv, const std::string& prefix,
             std::string* message) {
  std::string script = options.plot_script;
#ifdef MTMR_SIM_PLOT_SCRIPT
  if (script.empty()) script = MTMR_SIM_PLOT_SCRIPT;
#endif
  if (const char* from_environment = std::getenv("MTMR_SIM_PLOT_SCRIPT"))
    if (options.plot_script.empty()) script = from_environment;
  return internal::RunPlotScript(options.python, script, {csv, prefix}, "", message);
}

}  // namespace

bool WriteOutputs(const SimulationConfig& config, const SimulationResult& result,
                  const std::string& directory, const OutputOptions& options,
                  std::vector<std::string>* notes, std::string* error) {
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec) {
    *error = "cannot create " + directory + ": " + ec.message();
    return false;
  }
  const std::string base = (std::filesystem::path(directory) / options.prefix).string();
  std::vector<std::pair<std::string, std::string>> files;  // name, text
  if (options.log) files.push_back({base + "log.jsonl", LogJsonl(result)});
  files.push_back({base + "summary.json", SummaryJson(Summarize(config, result.ticks))});
  std::set<int> taken;
  for (double time : config.snapshot_times) {
    int index = static_cast<int>(std::lround(time / config.time_step));
    if (index < 0 || index >= static_cast<int>(result.ticks.size()) || !taken.insert(index).second)
      continue;
    char name[32];
    std::snprintf(name, sizeof name, "snapshot-%03ds.svg",
                  static_cast<int>(std::lround(result.ticks[index].time)));
    files.push_back({base + name, SnapshotSvg(config, result, index)});
  }
  if (options.animation)
    files.push_back({base + "animation.svg", AnimationSvg(config, result, options.animation_speedup)});
  const std::string csv = base + "margins.csv";
  files.push_back({csv, MarginsCsv(result)});
  // Everything to temporary files first, then renamed: nothing half-written.
  if (!internal::WriteFilesAtomically(files, error)) return false;
  for (const auto& file : files) notes->push_back("wrote " + file.first);
  if (options.plot) {
    std::string message;
    if (RunPlot(options, csv, base + "margins", &message)) {
      notes->push_back("wrote " + base + "margins.png");
      notes->push_back("wrote " + base + "margins.svg");
    } else {
      notes->push_back(message);
    }
  }
  return true;
}

}  // namespace sim
}  // namespace mtmr
