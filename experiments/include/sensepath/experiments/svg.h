#pragma once
// SVG drawings of plans: world axes with ticks, targets, each path, the footprint at each
// target's first sensing, the sensing point, and the start pose arrow.

#include <string>
#include <vector>

#include "sensepath/core/plan_result.h"
#include "sensepath/core/scenario.h"

namespace sensepath::experiments {

std::string RenderSvg(const Scenario& scenario, const std::vector<PlanResult>& plans);

/// Writes `text` to `path`; throws InputError if the file cannot be written.
void WriteTextFile(const std::string& path, const std::string& text);

}  // namespace sensepath::experiments
