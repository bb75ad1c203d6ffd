#include "sensepath/experiments/svg.h"

#include <gtest/gtest.h>

#include <regex>
#include <set>

#include "sensepath/experiments/builtin.h"

namespace sensepath::experiments {
namespace {

size_t Count(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

TEST(Svg, DrawsEveryElement) {
  const auto registry = BuiltinRegistry();
  const Scenario s = DemoScenario();
  const PlanResult r = registry.Create("potential-single")->Plan(s);
  const std::string svg = RenderSvg(s, {r});
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_EQ(Count(svg, "<polyline"), 1u);                    // the path
  EXPECT_EQ(Count(svg, "<polygon fill="), r.visits.size());  // footprint at each first sensing
  EXPECT_GE(Count(svg, "sensed at s ="), r.visits.size());   // sensing markers
  EXPECT_NE(svg.find(">start<"), std::string::npos);
  EXPECT_NE(svg.find("x (scenario units; Rt = 1700)"), std::string::npos);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
}

// Every number of an attribute that places something (x, y, cx, ..., points) in the canvas.
void ExpectInsideCanvas(const std::string& svg) {
  const std::regex size(R"re(width="([0-9.]+)" height="([0-9.]+)")re");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(svg, m, size));
  const double w = std::stod(m[1]), h = std::stod(m[2]);
  const std::regex coord(R"re( (x|x1|x2|cx|y|y1|y2|cy)="(-?[0-9.]+)")re");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), coord); it != std::sregex_iterator(); ++it) {
    const double v = std::stod((*it)[2]);
    const double limit = (*it)[1].str().find('x') != std::string::npos ? w : h;
    EXPECT_GE(v, 0.0) << (*it)[0];
    EXPECT_LE(v, limit) << (*it)[0];
  }
  // Legend labels: the text's end (about 7 px a character) within the canvas.
  const std::regex label(R"re(<text x="([0-9.]+)" y="[0-9.]+">([^<]*Rt\))</text>)re");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), label); it != std::sregex_iterator(); ++it)
    EXPECT_LE(std::stod((*it)[1]) + 7.0 * (*it)[2].length(), w) << (*it)[2];
}

TEST(Svg, DemoTellsEveryPlannerApartWithinTheCanvasUnderATitle) {
  const auto registry = BuiltinRegistry();
  const Scenario s = DemoScenario();
  PlanOptions o;
  o.time_limit_s = 5;
  std::vector<SvgPanel> panels = {{"tree", {}}, {"dubins", {}}, {"linkage", {}}};
  size_t planners = 0;
  for (const auto& e : registry.entries()) {
    PlanResult r = registry.Create(e.name)->Plan(s, o);
    panels[e.name.rfind("dubins-", 0) == 0 ? 1 : e.name.rfind("linkage-", 0) == 0 ? 2 : 0].plans.push_back(r);
    ++planners;
  }
  EXPECT_GE(planners, 18u);
  const std::string svg = RenderSvgPanels(s, panels, "demo title, step 0.2353 rad");
  EXPECT_NE(svg.find(">demo title, step 0.2353 rad</text>"), std::string::npos);
  for (const char* t : {">tree</text>", ">dubins</text>", ">linkage</text>"})
    EXPECT_NE(svg.find(t), std::string::npos) << t;
  ExpectInsideCanvas(svg);
  // Within each panel no two paths share colour and dash pattern.
  const std::regex path(R"re(<polyline fill="none" stroke="([^"]+)" stroke-width="2"( stroke-dasharray="[^"]+")?)re");
  size_t start = 0;
  for (const auto& panel : panels) {
    std::set<std::string> styles;
    const size_t title = svg.find(">" + panel.title + "</text>", start);
    ASSERT_NE(title, std::string::npos);
    const size_t end = svg.find("dotted: footprint", title);
    const std::string part = svg.substr(title, end - title);
    size_t n = 0;
    for (auto it = std::sregex_iterator(part.begin(), part.end(), path); it != std::sregex_iterator(); ++it, ++n)
      EXPECT_TRUE(styles.insert((*it)[1].str() + (*it)[2].str()).second) << panel.title << ": " << (*it)[0];
    EXPECT_EQ(n, panel.plans.size()) << panel.title;
    start = end;
  }
}

TEST(Svg, ElevenPlansInOnePanelStayDistinctAndInside) {
  const auto registry = BuiltinRegistry();
  const Scenario s = DemoScenario();
  std::vector<PlanResult> plans;
  for (int k = 0; k < 11; ++k) {
    PlanResult r = registry.Create("potential-single")->Plan(s);
    r.planner = "a-rather-long-planner-name-" + std::to_string(k);
    plans.push_back(r);
  }
  const std::string svg = RenderSvg(s, plans);
  ExpectInsideCanvas(svg);
  EXPECT_NE(svg.find("stroke=\"#1f77b4\" stroke-width=\"2\" stroke-dasharray=\"9 4\""), std::string::npos)
      << "the eleventh plan reuses the first colour, dashed";
}

}  // namespace
}  // namespace sensepath::experiments
