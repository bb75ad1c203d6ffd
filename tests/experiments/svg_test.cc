#include "sensepath/experiments/svg.h"

#include <gtest/gtest.h>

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
  EXPECT_NE(svg.find("x (ft)"), std::string::npos);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
}

}  // namespace
}  // namespace sensepath::experiments
