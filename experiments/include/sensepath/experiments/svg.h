#pragma once
// SVG drawings of plans: world axes with ticks, targets, each path, the footprint at each
// target's first sensing, the sensing point, and the start pose arrow. Within a panel every plan
// has its own colour (and, past ten plans, dash pattern); the canvas is sized to its legend.

#include <string>
#include <vector>

#include "sensepath/core/plan_result.h"
#include "sensepath/core/scenario.h"

namespace sensepath::experiments {

/// One panel of plans, titled (e.g. a planner family).
struct SvgPanel {
  std::string title;
  std::vector<PlanResult> plans;
};

/// Panels stacked vertically at one scale, under `title` (what was run) when given.
std::string RenderSvgPanels(const Scenario& scenario, const std::vector<SvgPanel>& panels,
                            const std::string& title = "");
/// One panel.
std::string RenderSvg(const Scenario& scenario, const std::vector<PlanResult>& plans,
                      const std::string& title = "");

/// Writes `text` to `path`; throws InputError if the file cannot be written.
void WriteTextFile(const std::string& path, const std::string& text);

}  // namespace sensepath::experiments
