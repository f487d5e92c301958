#include "render/svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <vector>

namespace mtmr {
namespace {

constexpr double kPlotSize = 760.0;  // Pixels of the longer world side.
constexpr double kPad = 40.0;        // Pixels around the plot.
constexpr double kLegendWidth = 250.0;
constexpr double kTitleHeight = 30.0;

constexpr const char* kRed = "#d62728";
constexpr const char* kRobot = "#1f77b4";
constexpr const char* kTarget = "#ff7f0e";
constexpr const char* kRange = "#17becf";
constexpr const char* kSight = "#2ca02c";
constexpr const char* kCentroid = "#9467bd";
constexpr const char* kRelay = "#8c564b";
constexpr const char* kStart = "#7f7f7f";
constexpr const char* kObstacle = "#9e9e9e";

std::string Num(double v) {
  if (!std::isfinite(v)) v = 0.0;
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.2f", v);
  std::string s = buffer;
  if (s == "-0.00") s = "0.00";
  return s;
}

std::string Escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

// World-to-pixel mapping (y flipped).
struct View {
  Vec2 lo, hi;
  double scale = 1.0;
  double x0 = kPad, y0 = kPad + kTitleHeight;
  double X(double x) const { return x0 + (x - lo.x) * scale; }
  double Y(double y) const { return y0 + (hi.y - y) * scale; }
  double width() const { return (hi.x - lo.x) * scale; }
  double height() const { return (hi.y - lo.y) * scale; }
  double Pixels(double metres) const { return metres * scale; }
};

class Writer {
 public:
  explicit Writer(const View& view) : v_(view) {}
  void Raw(const std::string& text) { out_ << text << "\n"; }
  void Line(Vec2 a, Vec2 b, const std::string& color, double width,
            const std::string& extra = "") {
    out_ << "<line x1=\"" << Num(v_.X(a.x)) << "\" y1=\"" << Num(v_.Y(a.y))
         << "\" x2=\"" << Num(v_.X(b.x)) << "\" y2=\"" << Num(v_.Y(b.y))
         << "\" stroke=\"" << color << "\" stroke-width=\"" << Num(width)
         << "\"" << extra << "/>\n";
  }
  void Circle(Vec2 c, double r_px, const std::string& fill,
              const std::string& stroke, double width,
              const std::string& extra = "") {
    out_ << "<circle cx=\"" << Num(v_.X(c.x)) << "\" cy=\"" << Num(v_.Y(c.y))
         << "\" r=\"" << Num(r_px) << "\" fill=\"" << fill << "\" stroke=\""
         << stroke << "\" stroke-width=\"" << Num(width) << "\"" << extra
         << "/>\n";
  }
  void Text(double x_px, double y_px, const std::string& text, double size,
            const std::string& color, const std::string& extra = "") {
    out_ << "<text x=\"" << Num(x_px) << "\" y=\"" << Num(y_px)
         << "\" font-family=\"sans-serif\" font-size=\"" << Num(size)
         << "\" fill=\"" << color << "\"" << extra << ">" << Escape(text)
         << "</text>\n";
  }
  void Label(Vec2 p, const std::string& text, const std::string& color) {
    Text(v_.X(p.x) + 6, v_.Y(p.y) - 6, text, 11, color);
  }
  std::string Ring(const std::vector<Vec2>& ring) const {
    std::ostringstream d;
    for (size_t i = 0; i < ring.size(); ++i) {
      d << (i == 0 ? "M" : "L") << Num(v_.X(ring[i].x)) << " "
        << Num(v_.Y(ring[i].y)) << " ";
    }
    d << "Z ";
    return d.str();
  }
  std::string str() const { return out_.str(); }
  const View& view() const { return v_; }

 private:
  const View& v_;
  std::ostringstream out_;
};

double NiceLength(double approx) {
  if (!(approx > 0.0)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(approx)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * p >= approx) return m * p;
  }
  return 10.0 * p;
}

// Where each entity is drawn: robots at the solution, else at their start;
// targets at their fixed positions.
struct Placement {
  std::map<std::string, Vec2> start, at, fixed;

  // The drawn position of robot or target `id`; false when it has none.
  bool Find(const std::string& id, Vec2* p) const {
    auto r = at.find(id);
    if (r != at.end()) {
      *p = r->second;
      return true;
    }
    auto t = fixed.find(id);
    if (t != fixed.end()) {
      *p = t->second;
      return true;
    }
    return false;
  }
};

Placement Place(const Scenario& scenario, const Realization& realization) {
  Placement placement;
  for (const Robot& robot : scenario.robots) {
    auto it = realization.positions.find(robot.id);
    if (robot.start) placement.start[robot.id] = *robot.start;
    if (it != realization.positions.end()) {
      placement.at[robot.id] = it->second;
    } else if (robot.start) {
      placement.at[robot.id] = *robot.start;
    }
  }
  for (const Target& target : scenario.targets) {
    if (target.position) placement.fixed[target.id] = *target.position;
  }
  return placement;
}

// Which constraints hold: by (task, kind, nth), and the robots some
// robot-level constraint (clearance, separation) fails for.
struct Verdicts {
  std::map<std::pair<std::string, std::string>, std::vector<bool>> task_ok;
  std::set<std::string> robot_bad;

  bool Holds(const std::string& task, const std::string& kind, size_t nth) const {
    auto it = task_ok.find({task, kind});
    return it == task_ok.end() || nth >= it->second.size() || it->second[nth];
  }
};

Verdicts Judge(const Realization& realization) {
  Verdicts verdicts;
  for (const ConstraintReport& c : realization.constraints) {
    if (!c.task.empty()) {
      verdicts.task_ok[{c.task, c.kind}].push_back(c.satisfied);
    } else if (!c.satisfied) {
      verdicts.robot_bad.insert(c.detail.substr(0, c.detail.find(':')));
    }
  }
  return verdicts;
}

// The world window: the workspace, else everything drawn, padded by 4 %.
View Frame(const Scenario& scenario, const Placement& where) {
  const double inf = std::numeric_limits<double>::infinity();
  Vec2 lo{inf, inf}, hi{-inf, -inf};
  auto grow = [&](Vec2 p, double r) {
    lo = {std::min(lo.x, p.x - r), std::min(lo.y, p.y - r)};
    hi = {std::max(hi.x, p.x + r), std::max(hi.y, p.y + r)};
  };
  if (scenario.workspace) {
    grow(scenario.workspace->min, 0);
    grow(scenario.workspace->max, 0);
  } else {
    for (const auto& [id, p] : where.start) grow(p, 1);
    for (const auto& [id, p] : where.at) grow(p, 1);
    for (const auto& [id, p] : where.fixed) grow(p, 1);
    for (const Obstacle& o : scenario.obstacles) {
      for (Vec2 p : o.polygon) grow(p, 0);
    }
    for (const Task& task : scenario.tasks) {
      if (task.at_point) grow(*task.at_point, 1);
      if (task.type == TaskType::kMonitor && task.range) {
        Vec2 p;
        if (where.Find(task.target, &p)) grow(p, *task.range);
      }
    }
  }
  if (!(lo.x <= hi.x)) lo = {-1, -1}, hi = {1, 1};
  const double span = std::max({hi.x - lo.x, hi.y - lo.y, 1e-9});
  const double pad = 0.04 * span;
  lo = lo - Vec2{pad, pad};
  hi = hi + Vec2{pad, pad};
  View view;
  view.lo = lo;
  view.hi = hi;
  view.scale = kPlotSize / std::max(hi.x - lo.x, hi.y - lo.y);
  return view;
}

void DrawHeader(const Scenario& scenario, const Realization& realization, double width,
                double height, Writer& w) {
  w.Raw("<?xml version=\"1.0\" encoding=\"UTF-8\"?>");
  w.Raw("<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" +
        Num(width) + "\" height=\"" + Num(height) + "\" viewBox=\"0 0 " +
        Num(width) + " " + Num(height) + "\">");
  w.Raw("<title>mtmr realize: " + Escape(scenario.file) + "</title>");
  w.Raw("<defs><marker id=\"arrow\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" "
        "markerWidth=\"6\" markerHeight=\"6\" orient=\"auto\">"
        "<path d=\"M0 0 L10 5 L0 10 z\" fill=\"" + std::string(kStart) +
        "\"/></marker></defs>");
  w.Raw("<rect x=\"0\" y=\"0\" width=\"" + Num(width) + "\" height=\"" +
        Num(height) + "\" fill=\"white\"/>");

  // Title: the status and the cross-check.
  std::string title = std::string(RealizeStatusName(realization.status));
  if (realization.symbolic) {
    title += " | symbolic: " + std::string(VerdictName(*realization.symbolic)) +
             " | " + CrossCheckName(realization.cross_check);
  }
  w.Text(kPad, kPad + 4, title, 16,
         realization.realized() ? "#222222" : kRed, " font-weight=\"bold\"");

}

void DrawWorkspace(const Scenario& scenario, const View& view, Writer& w) {
  w.Raw("<g id=\"workspace\">");
  if (scenario.workspace) {
    const Vec2 a = scenario.workspace->min, b = scenario.workspace->max;
    w.Raw("<rect x=\"" + Num(view.X(a.x)) + "\" y=\"" + Num(view.Y(b.y)) +
          "\" width=\"" + Num(view.Pixels(b.x - a.x)) + "\" height=\"" +
          Num(view.Pixels(b.y - a.y)) +
          "\" fill=\"#fbfbfb\" stroke=\"#444444\" stroke-width=\"1.5\"/>");
  } else {
    w.Raw("<rect x=\"" + Num(view.X(view.lo.x)) + "\" y=\"" + Num(view.Y(view.hi.y)) +
          "\" width=\"" + Num(view.width()) + "\" height=\"" +
          Num(view.height()) +
          "\" fill=\"#fbfbfb\" stroke=\"#cccccc\" stroke-width=\"1\"/>");
  }
  w.Raw("</g>");

}

void DrawObstacles(const Scenario& scenario, const View& view, Writer& w) {
  w.Raw("<g id=\"obstacles\">");
  for (const Obstacle& o : scenario.obstacles) {
    std::string d = w.Ring(o.polygon);
    for (const auto& hole : o.holes) d += w.Ring(hole);
    w.Raw("<path d=\"" + d + "\" fill=\"" + kObstacle +
          "\" fill-opacity=\"0.75\" fill-rule=\"evenodd\" stroke=\"#555555\" "
          "stroke-width=\"1\"><title>obstacle " + Escape(o.id) +
          "</title></path>");
    if (!o.polygon.empty()) {
      // Above the top-most vertex (clear of anything inside a hole).
      Vec2 top = o.polygon[0];
      for (Vec2 p : o.polygon) {
        if (p.y > top.y || (p.y == top.y && p.x < top.x)) top = p;
      }
      w.Text(view.X(top.x), view.Y(top.y) - 4, o.id, 10, "#333333");
    }
  }
  w.Raw("</g>");

}

void DrawMonitor(const Task& task, const Placement& where, const Verdicts& verdicts,
                 const View& view, Writer& w) {
  Vec2 target, robot;
  if (!where.Find(task.target, &target) || !where.Find(task.robots[0], &robot)) return;
  if (task.range) {
    const bool good = verdicts.Holds(task.id, "range", 0);
    w.Circle(target, view.Pixels(*task.range), "none", good ? kRange : kRed,
             good ? 1.0 : 2.0, " stroke-dasharray=\"6 4\"");
  }
  const bool seen = verdicts.Holds(task.id, "sight", 0);
  w.Line(robot, target, seen ? kSight : kRed, seen ? 1.2 : 2.0,
         task.line_of_sight ? "" : " stroke-dasharray=\"2 3\"");
}

void DrawCentroid(const Task& task, const Placement& where, const Verdicts& verdicts,
                  const View& view, Writer& w) {
  Vec2 goal;
  bool have = false;
  if (task.at_point) {
    goal = *task.at_point;
    have = true;
  } else {
    have = where.Find(task.at_entity, &goal);
  }
  if (!have) return;
  const bool good = verdicts.Holds(task.id, "centroid", 0);
  const char* color = good ? kCentroid : kRed;
  Vec2 mean;
  int members = 0;
  for (const std::string& id : task.robots) {
    Vec2 p;
    if (!where.Find(id, &p)) return;
    w.Line(p, goal, color, 0.8, " stroke-dasharray=\"1 3\"");
    mean = mean + p;
    ++members;
  }
  const double gx = view.X(goal.x), gy = view.Y(goal.y);
  w.Raw("<path d=\"M" + Num(gx - 7) + " " + Num(gy - 7) + " L" +
        Num(gx + 7) + " " + Num(gy + 7) + " M" + Num(gx - 7) + " " +
        Num(gy + 7) + " L" + Num(gx + 7) + " " + Num(gy - 7) +
        "\" stroke=\"" + color + "\" stroke-width=\"2.5\"/>");
  if (members > 0) {
    mean = (1.0 / members) * mean;
    const double mx = view.X(mean.x), my = view.Y(mean.y);
    w.Raw("<path d=\"M" + Num(mx) + " " + Num(my - 5) + " L" +
          Num(mx + 5) + " " + Num(my) + " L" + Num(mx) + " " +
          Num(my + 5) + " L" + Num(mx - 5) + " " + Num(my) +
          " Z\" fill=\"none\" stroke=\"" + color +
          "\" stroke-width=\"1.5\"><title>mean of " + Escape(task.id) +
          "</title></path>");
  }
  w.Text(gx + 8, gy + 14, task.id, 10, color);
}

void DrawRelay(const Task& task, const Placement& where, const Verdicts& verdicts,
               const View& view, Writer& w) {
  Vec2 relay;
  if (!where.Find(task.robots[0], &relay)) return;
  for (size_t k = 0; k < task.between.size(); ++k) {
    Vec2 end;
    if (!where.Find(task.between[k], &end)) return;
    const bool good = verdicts.Holds(task.id, "relay_range", k) &&
                      verdicts.Holds(task.id, "relay_sight", k);
    w.Line(relay, end, good ? kRelay : kRed, good ? 2.0 : 2.5,
           " stroke-dasharray=\"8 3 2 3\"");
  }
  if (task.range) {
    w.Circle(relay, view.Pixels(*task.range), "none", kRelay, 0.6,
             " stroke-dasharray=\"2 4\" stroke-opacity=\"0.6\"");
  }
}

void DrawTasks(const Scenario& scenario, const Placement& where, const Verdicts& verdicts,
               const View& view, Writer& w) {
  w.Raw("<g id=\"tasks\">");
  for (const Task& task : scenario.tasks) {
    if (task.type == TaskType::kMonitor && !task.robots.empty()) {
      DrawMonitor(task, where, verdicts, view, w);
    } else if (task.type == TaskType::kCentroid) {
      DrawCentroid(task, where, verdicts, view, w);
    } else if (task.type == TaskType::kRelay && !task.robots.empty()) {
      DrawRelay(task, where, verdicts, view, w);
    }
  }
  w.Raw("</g>");
}

// Moves from start to solution.
void DrawMoves(const Scenario& scenario, const Placement& where, const View& view, Writer& w) {
  w.Raw("<g id=\"moves\">");
  for (const Robot& robot : scenario.robots) {
    auto s = where.start.find(robot.id);
    auto p = where.at.find(robot.id);
    if (s == where.start.end()) continue;
    w.Circle(s->second, std::max(view.Pixels(robot.radius), 2.5), "none", kStart, 1.0,
             " stroke-dasharray=\"2 2\"");
    if (p != where.at.end() && Norm(p->second - s->second) * view.scale > 1.0) {
      w.Line(s->second, p->second, kStart, 1.0, " marker-end=\"url(#arrow)\"");
    }
  }
  w.Raw("</g>");

}

// Targets and robots.
void DrawEntities(const Scenario& scenario, const Placement& where, const Verdicts& verdicts,
                  const View& view, Writer& w) {
  w.Raw("<g id=\"targets\">");
  for (const auto& [id, p] : where.fixed) {
    const double x = view.X(p.x), y = view.Y(p.y);
    w.Raw("<rect x=\"" + Num(x - 5) + "\" y=\"" + Num(y - 5) +
          "\" width=\"10\" height=\"10\" fill=\"" + kTarget +
          "\" stroke=\"#663300\" stroke-width=\"1\"><title>target " +
          Escape(id) + "</title></rect>");
    w.Label(p, id, "#663300");
  }
  w.Raw("</g>");
  w.Raw("<g id=\"robots\">");
  for (const Robot& robot : scenario.robots) {
    auto p = where.at.find(robot.id);
    if (p == where.at.end()) continue;
    const bool bad = verdicts.robot_bad.count(robot.id) > 0;
    w.Circle(p->second, std::max(view.Pixels(robot.radius), 3.0), kRobot,
             bad ? kRed : "#0b3c5d", bad ? 3.0 : 1.0,
             " fill-opacity=\"0.85\"");
    w.Label(p->second, robot.id, bad ? kRed : "#0b3c5d");
  }
  w.Raw("</g>");

}

// Scale bar: a round length near a fifth of the plot.
void DrawScaleBar(const View& view, Writer& w) {
  const double metres = NiceLength((view.hi.x - view.lo.x) / 5.0);
  const double x = view.X(view.lo.x) + 10, y = view.Y(view.lo.y) + 22;
  std::ostringstream bar;
  bar << "<g id=\"scale\"><line x1=\"" << Num(x) << "\" y1=\"" << Num(y)
      << "\" x2=\"" << Num(x + view.Pixels(metres)) << "\" y2=\"" << Num(y)
      << "\" stroke=\"#000000\" stroke-width=\"3\"/>";
  for (double e : {x, x + view.Pixels(metres)}) {
    bar << "<line x1=\"" << Num(e) << "\" y1=\"" << Num(y - 5) << "\" x2=\""
        << Num(e) << "\" y2=\"" << Num(y + 5)
        << "\" stroke=\"#000000\" stroke-width=\"1.5\"/>";
  }
  char text[64];
  std::snprintf(text, sizeof(text), "%g m", metres);
  bar << "<text x=\"" << Num(x + view.Pixels(metres) + 6) << "\" y=\"" << Num(y + 4)
      << "\" font-family=\"sans-serif\" font-size=\"11\" fill=\"#000000\">"
      << text << "</text></g>";
  w.Raw(bar.str());
}

void DrawLegend(const Realization& realization, const View& view, Writer& w) {
  const double x = kPad + view.width() + 20, y0 = kPad + kTitleHeight;
  std::ostringstream g;
  g << "<g id=\"legend\"><rect x=\"" << Num(x - 8) << "\" y=\"" << Num(y0 - 18)
    << "\" width=\"" << Num(kLegendWidth - 24)
    << "\" height=\"" << Num(24 + 22 * 9 + 30 + 14 * std::min<size_t>(3, realization.ViolatedConstraints().size()))
    << "\" fill=\"white\" stroke=\"#999999\"/>";
  w.Raw(g.str());
  w.Text(x, y0, "legend", 13, "#000000", " font-weight=\"bold\"");
  struct Item {
    std::string swatch;
    std::string text;
  };
  auto line = [](const char* color, const char* dash) {
    return std::string("<line x1=\"0\" y1=\"0\" x2=\"24\" y2=\"0\" stroke=\"") +
           color + "\" stroke-width=\"2\"" +
           (dash[0] ? std::string(" stroke-dasharray=\"") + dash + "\"" : "") +
           "/>";
  };
  const std::vector<Item> items = {
      {std::string("<circle cx=\"12\" cy=\"0\" r=\"6\" fill=\"") + kRobot +
           "\" stroke=\"#0b3c5d\"/>",
       "robot at solution"},
      {std::string("<circle cx=\"12\" cy=\"0\" r=\"6\" fill=\"none\" stroke=\"") +
           kStart + "\" stroke-dasharray=\"2 2\"/>",
       "robot at start, arrow = move"},
      {std::string("<rect x=\"7\" y=\"-5\" width=\"10\" height=\"10\" fill=\"") +
           kTarget + "\"/>",
       "target (fixed)"},
      {std::string("<rect x=\"0\" y=\"-6\" width=\"24\" height=\"12\" fill=\"") +
           kObstacle + "\"/>",
       "obstacle"},
      {line(kRange, "6 4"), "monitor range"},
      {line(kSight, ""), "monitor sight line"},
      {std::string("<path d=\"M6 -6 L18 6 M6 6 L18 -6\" stroke=\"") + kCentroid +
           "\" stroke-width=\"2.5\"/>",
       "centroid point (diamond = mean)"},
      {line(kRelay, "8 3 2 3"), "relay link"},
      {line(kRed, ""), "violated constraint"},
  };
  double y = y0 + 24;
  for (const Item& item : items) {
    w.Raw("<g transform=\"translate(" + Num(x) + " " + Num(y) + ")\">" +
          item.swatch + "</g>");
    w.Text(x + 32, y + 4, item.text, 11, "#000000");
    y += 22;
  }
  const std::vector<std::string> violated = realization.ViolatedConstraints();
  w.Text(x, y + 6,
         violated.empty() ? "all constraints hold"
                          : std::to_string(violated.size()) + " violated:",
         11, violated.empty() ? "#222222" : kRed);
  for (size_t k = 0; k < violated.size() && k < 3; ++k) {
    w.Text(x + 8, y + 22 + 14 * k, violated[k], 10, kRed);
  }
  w.Raw("</g>");
}

}  // namespace

std::string RenderSvg(const Scenario& scenario, const Realization& realization) {
  const Placement where = Place(scenario, realization);
  const Verdicts verdicts = Judge(realization);
  const View view = Frame(scenario, where);
  const double width = kPad * 2 + view.width() + kLegendWidth;
  const double height = std::max(kPad * 2 + kTitleHeight + view.height(), 460.0);
  Writer w(view);
  DrawHeader(scenario, realization, width, height, w);
  DrawWorkspace(scenario, view, w);
  DrawObstacles(scenario, view, w);
  DrawTasks(scenario, where, verdicts, view, w);
  DrawMoves(scenario, where, view, w);
  DrawEntities(scenario, where, verdicts, view, w);
  DrawScaleBar(view, w);
  DrawLegend(realization, view, w);
  w.Raw("</svg>");
  return w.str();
}

}  // namespace mtmr
