#include "sensepath/search/bracket.h"

#include <algorithm>
#include <cmath>

#include "grid_steps.h"
#include "sensepath/search/grid.h"

namespace sensepath::search {

void Bracket::Options::Declare(OptionSet& set) {
  set.Add("initial_step_deg", &initial_step_deg, "coarse grid step (degrees)", 1e-6, 360.0);
  set.Add("step_factor", &step_factor, "step shrink per refinement; interval = old step either side",
          1e-3, 0.5);
  set.Add("min_step_deg", &min_step_deg, "stop when the step is below this (degrees)", 1e-12, 360.0);
  set.Add("max_iterations", &max_iterations, "refinement cap", 0);
}

bool Bracket::Options::IsValid(std::string* error) const {
  if (!(step_factor > 0.0 && step_factor <= 0.5)) {
    *error = "step_factor must be in (0, 0.5]";
    return false;
  }
  return true;
}

SearchReport Bracket::Run(const Options& o, Evaluator& eval, uint64_t) {
  SearchReport report;
  if (eval.dim() == 0) return GridSearch(eval, 1);
  double step = CoarseGrid(eval, o.initial_step_deg);
  const double min_step = Radians(o.min_step_deg);
  const int half = std::max(1, static_cast<int>(std::lround(1.0 / o.step_factor)));
  while (!eval.stopped() && step / half >= min_step) {
    if (report.iterations >= o.max_iterations) {
      report.status = PlanStatus::kEvaluationLimit;
      report.message = "max_iterations (" + std::to_string(o.max_iterations) +
                       " refinements) reached before the step fell below min_step_deg";
      break;
    }
    const double next = step / half;
    GridAround(eval, eval.best_x(), half, next);  // the interval is the old step either side
    step = next;
    ++report.iterations;
  }
  report.details = {{"final_step", step}, {"refinements", report.iterations}};
  return report;
}

}  // namespace sensepath::search
