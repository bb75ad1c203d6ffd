#include "sensepath/experiments/svg.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "sensepath/core/error.h"

namespace sensepath::experiments {

namespace {

constexpr const char* kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                                   "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"};
// After every colour has been used once in a panel, the next plans are dashed.
constexpr const char* kDashes[] = {"", " stroke-dasharray=\"9 4\"", " stroke-dasharray=\"2 3\""};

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

std::string RenderSvg(const Scenario& scenario, const std::vector<PlanResult>& plans,
                      const std::string& title) {
  return RenderSvgPanels(scenario, {{"", plans}}, title);
}

std::string RenderSvgPanels(const Scenario& scenario, const std::vector<SvgPanel>& panels,
                            const std::string& title) {
  const double rt = scenario.vehicle.turn_radius;
  // One world box and scale for every panel, so the panels compare at a glance.
  // A free start is the one the first plan chose.
  const SvgPanel* first = nullptr;
  for (const auto& panel : panels)
    if (!first && !panel.plans.empty()) first = &panel;
  const Pose start =
      scenario.free_start && first ? first->plans.front().path.start() : scenario.start;
  Box box;
  box.Add(start.x, start.y);
  for (size_t i = 0; i < scenario.targets.size(); ++i) {
    const auto& t = scenario.targets[i];
    const double r = scenario.region(i);
    box.Add(t.x() - r, t.y() - r);
    box.Add(t.x() + r, t.y() + r);
  }
  std::vector<std::vector<std::vector<Pose>>> samples(panels.size());
  size_t longest_label = 36;  // the legend's footnote
  for (size_t k = 0; k < panels.size(); ++k)
    for (const auto& plan : panels[k].plans) {
      samples[k].push_back(plan.path.Sample(rt / 60.0));
      for (const Pose& p : samples[k].back()) box.Add(p.x, p.y);
      longest_label = std::max(longest_label, plan.planner.size() + 13);
    }
  const double margin = 0.25 * rt;
  box.x0 -= margin, box.y0 -= margin, box.x1 += margin, box.y1 += margin;

  // The legend's width from its longest label (about 7 px a character at 12 px sans-serif), so
  // nothing is drawn past the canvas.
  const double width_px = 900.0, pad_l = 70, pad_b = 50, pad_r = 60 + 7.0 * longest_label;
  const double title_h = title.empty() ? 0 : 36, panel_title_h = 26;
  const double scale = width_px / (box.x1 - box.x0);
  const double height_px = (box.y1 - box.y0) * scale;
  size_t legend_rows = 0;
  for (const auto& panel : panels) legend_rows = std::max(legend_rows, panel.plans.size() + 2);
  const double panel_h =
      std::max(height_px, 20.0 * legend_rows) + pad_b + (panels.size() > 1 || !panels[0].title.empty() ? panel_title_h : 10);
  const double W = pad_l + width_px + pad_r, H = title_h + panel_h * panels.size();

  std::ostringstream o;
  o.precision(2);
  o << std::fixed;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
    << "\" viewBox=\"0 0 " << W << " " << H << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  if (!title.empty())
    o << "<text x=\"" << W / 2 << "\" y=\"24\" text-anchor=\"middle\" font-size=\"15\">"
      << Escape(title) << "</text>\n";

  for (size_t panel = 0; panel < panels.size(); ++panel) {
    const double top = title_h + panel * panel_h;
    const double pad_t = top + (panels.size() > 1 || !panels[panel].title.empty() ? panel_title_h : 10);
    const auto& plans = panels[panel].plans;
    auto X = [&](double x) { return pad_l + (x - box.x0) * scale; };
    auto Y = [&](double y) { return pad_t + (box.y1 - y) * scale; };
    if (pad_t > top + 10)
      o << "<text x=\"" << pad_l << "\" y=\"" << top + 18 << "\" font-weight=\"bold\">"
        << Escape(panels[panel].title) << "</text>\n";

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
    o << "<text x=\"" << pad_l + width_px / 2 << "\" y=\"" << Y(box.y0) + 36
      << "\">x (scenario units; Rt = " << std::setprecision(6) << std::defaultfloat << rt
      << std::fixed << std::setprecision(2) << ")</text>\n</g>\n";
    o << "<g text-anchor=\"end\">\n";
    for (double y = std::ceil(box.y0 / step) * step; y <= box.y1; y += step)
      o << "<text x=\"" << X(box.x0) - 6 << "\" y=\"" << Y(y) + 4 << "\">" << std::lround(y) << "</text>\n";
    o << "</g>\n<text x=\"16\" y=\"" << pad_t + height_px / 2 << "\" transform=\"rotate(-90 16 "
      << pad_t + height_px / 2 << ")\" text-anchor=\"middle\">y</text>\n";

    // Disk regions, footprints at first sensing, then paths, sensing points, targets and start
    // on top. Each plan of a panel has its own colour and dash pattern.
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
            << "\" fill-opacity=\"0.06\" stroke=\"" << color
            << "\" stroke-opacity=\"0.5\" stroke-dasharray=\"2 3\"/>\n";
          continue;
        }
        o << "<polygon fill=\"" << color << "\" fill-opacity=\"0.06\" stroke=\"" << color
          << "\" stroke-opacity=\"0.5\" stroke-dasharray=\"2 3\" points=\"";
        for (const auto& c : scenario.sensor.vertices()) {
          const Eigen::Vector2d w = p.ToWorld(c);
          o << X(w.x()) << "," << Y(w.y()) << " ";
        }
        o << "\"/>\n";
      }
    }
    for (size_t k = 0; k < plans.size(); ++k) {
      const char* color = kColors[k % std::size(kColors)];
      const char* dash = kDashes[(k / std::size(kColors)) % std::size(kDashes)];
      o << "<polyline fill=\"none\" stroke=\"" << color << "\" stroke-width=\"2\"" << dash
        << " points=\"";
      for (const Pose& p : samples[panel][k]) o << X(p.x) << "," << Y(p.y) << " ";
      o << "\"/>\n";
      for (const Visit& v : plans[k].visits) {
        const Pose p = plans[k].path.PoseAt(v.s);
        const auto& t = scenario.targets[v.target];
        o << "<line x1=\"" << X(p.x) << "\" y1=\"" << Y(p.y) << "\" x2=\"" << X(t.x()) << "\" y2=\""
          << Y(t.y()) << "\" stroke=\"" << color << "\" stroke-width=\"0.8\"/>\n";
        o << "<circle cx=\"" << X(p.x) << "\" cy=\"" << Y(p.y) << "\" r=\"4\" fill=\"" << color
          << "\"><title>" << Escape(plans[k].planner) << ": target " << v.target
          << " sensed at s = " << v.s << "</title></circle>\n";
      }
    }
    for (size_t i = 0; i < scenario.targets.size(); ++i) {
      const auto& t = scenario.targets[i];
      bool sensed = !plans.empty();
      for (const auto& plan : plans)
        sensed = sensed && std::any_of(plan.visits.begin(), plan.visits.end(), [&](const Visit& v) {
                   return v.target == static_cast<int>(i);
                 });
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
    // Legend, right of the panel.
    double ly = pad_t + 10;
    const double lx = pad_l + width_px + 16;
    for (size_t k = 0; k < plans.size(); ++k) {
      const char* color = kColors[k % std::size(kColors)];
      const char* dash = kDashes[(k / std::size(kColors)) % std::size(kDashes)];
      o << "<line x1=\"" << lx << "\" y1=\"" << ly << "\" x2=\"" << lx + 24 << "\" y2=\"" << ly
        << "\" stroke=\"" << color << "\" stroke-width=\"3\"" << dash << "/>\n";
      o << "<text x=\"" << lx + 30 << "\" y=\"" << ly + 4 << "\">" << Escape(plans[k].planner)
        << " (" << std::setprecision(3) << plans[k].length / rt << std::setprecision(2)
        << " Rt)</text>\n";
      ly += 20;
    }
    o << "<text x=\"" << lx << "\" y=\"" << ly + 10
      << "\" fill=\"#555\">dotted: footprint at first sensing</text>\n";
  }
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
