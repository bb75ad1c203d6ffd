#include "sensepath/experiments/svg.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "sensepath/core/error.h"

namespace sensepath::experiments {

namespace {

constexpr const char* kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                                   "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"};

struct Box {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  void Add(double x, double y) {
    x0 = std::min(x0, x);
    y0 = std::min(y0, y);
    x1 = std::max(x1, x);
    y1 = std::max(y1, y);
  }
};

double NiceStep(double span) {
  const double raw = span / 8.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10.0 * p;
}

std::string Escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

}  // namespace

std::string RenderSvg(const Scenario& scenario, const std::vector<PlanResult>& plans) {
  const double rt = scenario.vehicle.turn_radius;
  // A free start is the one the first plan chose.
  const Pose start = scenario.free_start && !plans.empty() ? plans.front().path.start() : scenario.start;
  Box box;
  box.Add(start.x, start.y);
  for (size_t i = 0; i < scenario.targets.size(); ++i) {
    const auto& t = scenario.targets[i];
    const double r = scenario.region(i);
    box.Add(t.x() - r, t.y() - r);
    box.Add(t.x() + r, t.y() + r);
  }
  std::vector<std::vector<Pose>> samples;
  for (const auto& plan : plans) {
    samples.push_back(plan.path.Sample(rt / 60.0));
    for (const Pose& p : samples.back()) box.Add(p.x, p.y);
  }
  const double margin = 0.25 * rt;
  box.x0 -= margin, box.y0 -= margin, box.x1 += margin, box.y1 += margin;

  const double width_px = 900.0, pad_l = 70, pad_b = 50, pad_t = 20, pad_r = 230;
  const double scale = width_px / (box.x1 - box.x0);
  const double height_px = (box.y1 - box.y0) * scale;
  const double W = pad_l + width_px + pad_r, H = pad_t + height_px + pad_b;
  auto X = [&](double x) { return pad_l + (x - box.x0) * scale; };
  auto Y = [&](double y) { return pad_t + (box.y1 - y) * scale; };

  std::ostringstream o;
  o.precision(2);
  o << std::fixed;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
    << "\" viewBox=\"0 0 " << W << " " << H << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";

  // Axes: frame, grid and ticks in scenario units.
  const double step = NiceStep(std::max(box.x1 - box.x0, box.y1 - box.y0));
  o << "<g stroke=\"#e6e6e6\" stroke-width=\"1\">\n";
  for (double x = std::ceil(box.x0 / step) * step; x <= box.x1; x += step)
    o << "<line x1=\"" << X(x) << "\" y1=\"" << Y(box.y0) << "\" x2=\"" << X(x) << "\" y2=\""
      << Y(box.y1) << "\"/>\n";
  for (double y = std::ceil(box.y0 / step) * step; y <= box.y1; y += step)
    o << "<line x1=\"" << X(box.x0) << "\" y1=\"" << Y(y) << "\" x2=\"" << X(box.x1) << "\" y2=\""
      << Y(y) << "\"/>\n";
  o << "</g>\n<rect x=\"" << X(box.x0) << "\" y=\"" << Y(box.y1) << "\" width=\"" << width_px
    << "\" height=\"" << height_px << "\" fill=\"none\" stroke=\"black\"/>\n";
  o << "<g text-anchor=\"middle\">\n";
  for (double x = std::ceil(box.x0 / step) * step; x <= box.x1; x += step)
    o << "<text x=\"" << X(x) << "\" y=\"" << Y(box.y0) + 16 << "\">" << std::lround(x) << "</text>\n";
  o << "<text x=\"" << pad_l + width_px / 2 << "\" y=\"" << H - 10 << "\">x (ft)</text>\n</g>\n";
  o << "<g text-anchor=\"end\">\n";
  for (double y = std::ceil(box.y0 / step) * step; y <= box.y1; y += step)
    o << "<text x=\"" << X(box.x0) - 6 << "\" y=\"" << Y(y) + 4 << "\">" << std::lround(y) << "</text>\n";
  o << "</g>\n<text x=\"16\" y=\"" << pad_t + height_px / 2 << "\" transform=\"rotate(-90 16 "
    << pad_t + height_px / 2 << ")\" text-anchor=\"middle\">y (ft)</text>\n";

  // Disk regions, footprints at first sensing, then paths, sensing points, targets and start on
  // top.
  for (size_t i = 0; i < scenario.targets.size(); ++i) {
    if (const double r = scenario.region(i); r > 0.0)
      o << "<circle cx=\"" << X(scenario.targets[i].x()) << "\" cy=\"" << Y(scenario.targets[i].y())
        << "\" r=\"" << r * scale << "\" fill=\"#888\" fill-opacity=\"0.08\" stroke=\"#888\"/>\n";
  }
  for (size_t k = 0; k < plans.size(); ++k) {
    const char* color = kColors[k % std::size(kColors)];
    for (const Visit& v : plans[k].visits) {
      if (scenario.region(v.target) > 0.0) continue;  // its region is drawn
      const Pose p = plans[k].path.PoseAt(v.s);
      if (scenario.sensor.is_disk()) {
        o << "<circle cx=\"" << X(p.x) << "\" cy=\"" << Y(p.y) << "\" r=\""
          << scenario.sensor.radius() * scale << "\" fill=\"" << color
          << "\" fill-opacity=\"0.08\" stroke=\"" << color
          << "\" stroke-opacity=\"0.6\" stroke-dasharray=\"4 3\"/>\n";
        continue;
      }
      o << "<polygon fill=\"" << color << "\" fill-opacity=\"0.08\" stroke=\"" << color
        << "\" stroke-opacity=\"0.6\" stroke-dasharray=\"4 3\" points=\"";
      for (const auto& c : scenario.sensor.vertices()) {
        const Eigen::Vector2d w = p.ToWorld(c);
        o << X(w.x()) << "," << Y(w.y()) << " ";
      }
      o << "\"/>\n";
    }
  }
  for (size_t k = 0; k < plans.size(); ++k) {
    const char* color = kColors[k % std::size(kColors)];
    o << "<polyline fill=\"none\" stroke=\"" << color << "\" stroke-width=\"2\" points=\"";
    for (const Pose& p : samples[k]) o << X(p.x) << "," << Y(p.y) << " ";
    o << "\"/>\n";
    for (const Visit& v : plans[k].visits) {
      const Pose p = plans[k].path.PoseAt(v.s);
      const auto& t = scenario.targets[v.target];
      o << "<line x1=\"" << X(p.x) << "\" y1=\"" << Y(p.y) << "\" x2=\"" << X(t.x()) << "\" y2=\""
        << Y(t.y()) << "\" stroke=\"" << color << "\" stroke-width=\"0.8\"/>\n";
      o << "<circle cx=\"" << X(p.x) << "\" cy=\"" << Y(p.y) << "\" r=\"4\" fill=\"" << color
        << "\"><title>" << Escape(plans[k].planner) << ": target " << v.target << " sensed at s = "
        << v.s << "</title></circle>\n";
    }
  }
  for (size_t i = 0; i < scenario.targets.size(); ++i) {
    const auto& t = scenario.targets[i];
    bool sensed = !plans.empty();
    for (const auto& plan : plans)
      sensed = sensed && std::any_of(plan.visits.begin(), plan.visits.end(),
                                     [&](const Visit& v) { return v.target == static_cast<int>(i); });
    const double cx = X(t.x()), cy = Y(t.y());
    o << "<path d=\"M" << cx - 6 << "," << cy - 6 << " L" << cx + 6 << "," << cy + 6 << " M"
      << cx - 6 << "," << cy + 6 << " L" << cx + 6 << "," << cy - 6 << "\" stroke=\""
      << (sensed ? "black" : "red") << "\" stroke-width=\"2.5\"/>\n";
    o << "<text x=\"" << cx + 8 << "\" y=\"" << cy - 8 << "\">T" << i << "</text>\n";
  }
  {
    const double sx = X(start.x), sy = Y(start.y);
    const double len = 0.35 * rt * scale, h = start.heading;
    const double ex = sx + len * std::cos(h), ey = sy - len * std::sin(h);
    const double a1 = h + 2.6, a2 = h - 2.6, hl = 10;
    o << "<g stroke=\"black\" stroke-width=\"2.5\" fill=\"black\"><line x1=\"" << sx << "\" y1=\""
      << sy << "\" x2=\"" << ex << "\" y2=\"" << ey << "\"/><polygon points=\"" << ex << "," << ey
      << " " << ex + hl * std::cos(a1) << "," << ey - hl * std::sin(a1) << " "
      << ex + hl * std::cos(a2) << "," << ey - hl * std::sin(a2) << "\"/><circle cx=\"" << sx
      << "\" cy=\"" << sy << "\" r=\"4\"/></g>\n";
    o << "<text x=\"" << sx + 6 << "\" y=\"" << sy + 16 << "\">start</text>\n";
  }
  // Legend.
  double ly = pad_t + 10;
  const double lx = pad_l + width_px + 16;
  for (size_t k = 0; k < plans.size(); ++k) {
    const char* color = kColors[k % std::size(kColors)];
    o << "<line x1=\"" << lx << "\" y1=\"" << ly << "\" x2=\"" << lx + 24 << "\" y2=\"" << ly
      << "\" stroke=\"" << color << "\" stroke-width=\"3\"/>\n";
    o << "<text x=\"" << lx + 30 << "\" y=\"" << ly + 4 << "\">" << Escape(plans[k].planner) << " ("
      << plans[k].length / rt << " Rt)</text>\n";
    ly += 20;
  }
  o << "<text x=\"" << lx << "\" y=\"" << ly + 10 << "\" fill=\"#555\">dashed: footprint at first sensing</text>\n";
  o << "</svg>\n";
  return o.str();
}

void WriteTextFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError("cannot write '" + path + "'");
  out << text;
  if (!out) throw InputError("cannot write '" + path + "'");
}

}  // namespace sensepath::experiments
